// `werkbank eval symbolic|mistakes|session|hands`: flags only; the evaluations are in eval/
// (symbolic_evaluation.hpp, mistake_evaluation.hpp, session_reports.hpp, hand_evaluation.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/clip_choice.hpp"
#include "werkbank/eval/mistake_evaluation.hpp"
#include "werkbank/eval/session_choices.hpp"
#include "werkbank/eval/session_reports.hpp"
#include "werkbank/eval/symbolic_evaluation.hpp"

namespace werkbank::app {
namespace {

// `werkbank eval symbolic`: precision and recall of the symbolic action detection on
// generated sessions (sim/session_generator.hpp), per noise level, with and without the part
// memory's filtering.
int run_symbolic(const eval::SymbolicRequest& request) {
  auto e = eval::symbolic_options(request);
  if (!e) return fail("eval symbolic", e.error().message, 1);
  if (!request.write_session.empty()) {
    auto written =
        eval::write_generated_session(e->seed, e->generator, request.write_session, std::cout);
    return written ? 0 : fail("eval symbolic", written.error().message, 1);
  }
  auto run = eval::run_symbolic_evaluation(*e, std::cout);
  return run ? 0 : fail("eval symbolic", run.error().message, 2);
}

void setup_symbolic(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "symbolic", "Precision/recall of the symbolic action detection on generated sessions");
  auto flags = std::make_shared<eval::SymbolicRequest>();
  auto& e = flags->evaluation;
  cmd->add_option("--sessions", e.sessions, "Sessions per noise level (default 1000)");
  cmd->add_option("--seed", e.seed, "Seed of the first session (default 1)");
  cmd->add_option("--levels", e.levels,
                  "Noise levels: multiples of the default noise (default 0 0.5 1 2 4)");
  cmd->add_option("--blocks", e.blocks,
                  "Blocks of --sessions sessions (block b starts at seed + b * sessions); more "
                  "than 1: mean and minimum over the blocks (default 1)");
  cmd->add_option(
      "--window", e.window,
      "Images of the majority-filter baseline (default 13, chosen with --majority-t-skip on "
      "seeds 1-1000)");
  cmd->add_option("--majority-t-skip", e.majority_t_skip,
                  "Hysteresis of the majority-filter baseline's detector, seconds (default 0.8)");
  cmd->add_option("--n-rec", flags->n_rec, "N_rec instead of the options file's");
  cmd->add_option("--t-skip", flags->t_skip, "T_skip (s) instead of the options file's");
  cmd->add_option("--options", flags->options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)");
  cmd->add_option("--write-session", flags->write_session,
                  "Write the observation stream of the session of --seed to FILE instead");
  cmd->add_flag("--noise-memory", flags->noise_memory,
                "Noise with memory (misreads for seconds, long occlusions, merged parts)");
  on_run(cmd, invocation, [flags] { return run_symbolic(*flags); });
}

// `werkbank eval mistakes`: how well guided building explains mistakes — one injected mistake
// of each kind per generated plan.
int run_mistakes(const eval::MistakeEvaluationOptions& options) {
  auto written = eval::write_mistake_evaluation(options, std::cout);
  return written ? 0 : fail("eval mistakes", written.error().message, 2);
}

void setup_mistakes(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "mistakes", "Mistake detection and advice of guided building on generated plans");
  auto options = std::make_shared<eval::MistakeEvaluationOptions>();
  cmd->add_option("--sessions", options->sessions, "Generated plans (default 200)");
  cmd->add_option("--seed", options->seed, "Seed of the first plan (default 1)");
  on_run(cmd, invocation, [options] { return run_mistakes(*options); });
}

// `werkbank eval session`: generated two-camera sessions end to end through every stage:
// actions, the final assembly, hand contents, the dialog's hand answers, time per stage.
struct SessionFlags {
  eval::SessionEvaluationOptions options;
  std::string level = "medium", models, action_models, table_recognition = "whole";
  bool json = false, every_table_frame = false;
};

int run_session(SessionFlags a) {
  const auto level = sim::table_difficulty_option(a.level);
  if (!level) return fail("eval session", level.error().message, 2);
  a.options.level = *level;
  auto modes = eval::parse_table_recognitions(a.table_recognition);
  if (!modes) return fail("eval session", modes.error().message, 2);
  if (auto s = a.options.table_camera.validate(); !s)
    return fail("eval session", s.error().message, 2);
  a.options.gesture_models = a.models;
  a.options.action_models = a.action_models;
  a.options.reuse_identical_table_frames = !a.every_table_frame;
  a.options.progress = eval::session_progress(std::cerr);
  return printed(eval::session_reports(a.options, *modes, a.json, lines_to_stderr("")),
                 "werkbank eval session: ");
}

void setup_session(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "session",
      "Generated two-camera sessions end to end: actions, final assembly, hand contents, "
      "dialog, time per stage");
  auto a = std::make_shared<SessionFlags>();
  cmd->add_option("--sessions", a->options.sessions, "Generated sessions (default 50)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--level", a->level, "Both cameras: easy, medium or hard (default medium)");
  cmd->add_option("--persons", a->options.persons,
                  "Generated persons, in turn (default 301-306: never used in training, 1-5, "
                  "or for a choice, 201-203)");
  cmd->add_option("--seed", a->options.seed, "Seed of the plans, movements and scenes (default 1)");
  cmd->add_option("--models", a->models,
                  "Trained activity models (default: trained on generated persons 1-5 first)");
  cmd->add_option("--action-models", a->action_models,
                  "Trained one-hand trajectory models (werkbank actions train --generated): run "
                  "the integrated recogniser with object context on the tracked hands in the "
                  "session's objects stream");
  cmd->add_flag("--connect-at-once,!--no-connect-at-once", a->options.connect_at_once,
                "A recognised Connect (Put/Screw) connects both hands' contents at once, not "
                "at the table camera's next disappearance (default on: chosen on validation "
                "persons 201-206)");
  cmd->add_flag("--hand-positions,!--no-hand-positions", a->options.hand_positions,
                "The tracked hands choose a pick's hand (hand-to-object association; default on)");
  cmd->add_flag("--table-assemblies,!--no-table-assemblies", a->options.table_camera.assemblies,
                "Objects seen overlapping that the 2.5D mapping explains are one assembly, "
                "fusion's visual structure (default on)");
  cmd->add_flag("!--no-arms", a->options.world.arms, "No arms drawn over the table");
  cmd->add_flag("!--no-stacks", a->options.world.assembled, "Placed assemblies as parts in a row");
  cmd->add_flag("--recognise-every-table-frame", a->every_table_frame,
                "Recognise every table-camera image, also those equal to the one before (the "
                "results are the same; slower)");
  cmd->add_option("--table-recognition", a->table_recognition,
                  "The table stage: whole (every image whole), task-based (thesis §6.7: only "
                  "inside the integrated recogniser's unified context areas, so with "
                  "--action-models), interval (task-based's baseline: the whole image every "
                  "--whole-image-every images, nothing between), changed (only where the image "
                  "changed), a comma-separated list, or "
                  "both (= whole,task-based,interval: the same sessions each way, compared; "
                  "default whole)");
  cmd->add_option("--whole-image-every", a->options.table_camera.whole_image_every,
                  "Task-based: the whole image every N table images (0 = only the first and "
                  "those without areas; default 10)");
  cmd->add_option("--area-margin", a->options.table_camera.area_margin,
                  "Task-based: table-image pixels around each area piece's box (default 40)");
  cmd->add_flag("--json", a->json,
                "One JSON object with the measures and every session (with --table-recognition "
                "both: {\"table_recognition\":[one report per recognition, in the order given]})");
  on_run(cmd, invocation, [a] { return run_session(*a); });
}

// `werkbank eval hands`: the person camera's chain on the real Something-Else clips (skin
// segmentation, moving skin, tracking, hand selection) against the annotated hand boxes,
// beside the largest-skin-region and the global-model tracker baselines in the same run.
struct HandFlags {
  std::string data, clips = "test", motion = "restrict", adapt = "off";
  std::vector<std::string> names;
  std::vector<double> reject;
  bool json = false, quiet = false;
  eval::HandEvaluationOptions options;
};

int run_hands(HandFlags f) {
  if (auto v = f.options.chain.set_from_words(f.motion, f.adapt, f.reject); !v)
    return fail("eval hands", v.error().message, 2);
  auto set = eval::parse_clip_set(f.clips);
  if (!set) return fail("eval hands", set.error().message, 2);
  auto choice = eval::choose_hand_clips(f.data, *set, f.names);
  if (!choice) return fail("eval hands", choice.error().message, 1);
  if (!f.quiet) f.options.progress = lines_to_stderr("");
  auto report = eval::evaluate_hands(choice->clips, f.options);
  if (!report) return fail("eval hands", report.error().message, 1);
  report.value().set = choice->set;
  std::cout << (f.json ? eval::hand_report_json(*report) + "\n"
                       : eval::format_hand_report(*report));
  return 0;
}

void setup_hands(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "hands", "Hand hit rate and centre error on the real Something-Else clips, with baselines");
  auto f = std::make_shared<HandFlags>();
  auto& c = f->options.chain;
  cmd->add_option("--data", f->data,
                  "The Something-Else folder (default ../shared/data/person/something-else)");
  cmd->add_option("--clips", f->clips,
                  "validation (the first five clips in name order, which chose the options), "
                  "test (the other eight, default) or all");
  cmd->add_option("--clip", f->names, "Only these clips (by name; repeatable)");
  cmd->add_option("--init", c.init,
                  "The chain's skin model: global (default) or moving (from the first moving "
                  "skin region)");
  cmd->add_option("--adapt", f->adapt, "The chain's model update every frame: on, off (default)");
  cmd->add_option("--motion", f->motion,
                  "Moving skin: restrict (skin AND frame difference, default), filter (skin "
                  "regions with moving pixels) or none");
  cmd->add_option("--motion-difference", c.motion.difference,
                  "A pixel moves when |I_t - I_t-1| over B+G+R exceeds this (default 25)");
  cmd->add_option("--motion-dilate", c.motion.dilate,
                  "Dilation of the difference mask, odd pixels (default 9)");
  cmd->add_option("--motion-min-area", c.motion.min_area,
                  "Smallest moving skin region, pixels (default 50)");
  cmd->add_option("--moving-share", c.motion.min_moving_share,
                  "filter: share of a region's pixels that must move (default 0.1)");
  cmd->add_option("--camera-motion", c.motion.max_frame_share,
                  "When more than this share of the frame moves, keep all skin regions "
                  "(default 1 = never)");
  cmd->add_option("--hold", c.hold,
                  "Frames the last hand is kept when no track took a region (default 5)");
  cmd->add_option("--selection", c.selection,
                  "Which track is the hand: area (the track of the largest region, default) or "
                  "travel (lifetime x distance from its start, p. 100)");
  cmd->add_option("--gate", c.gate, "The chain tracker's gate, pixels (default 30)");
  cmd->add_option("--max-misses", c.max_misses,
                  "The chain tracker: frames without a region before a track ends (default 5)");
  cmd->add_option("--reject", f->reject,
                  "Rejection: min area share, compactness, frames (default 0.01,0,1)")
      ->expected(3)
      ->delimiter(',');
  cmd->add_option("--max-frames", f->options.max_frames, "Frames per clip (default all)");
  cmd->add_option("--dump", f->options.dump,
                  "Write a picture of every annotated frame here (box, centres, skin masks)");
  cmd->add_flag("--json", f->json, "One JSON object instead of the table");
  cmd->add_flag("--quiet", f->quiet, "No progress lines on stderr");
  on_run(cmd, invocation, [f] { return run_hands(*f); });
}

const CommandRegistration symbolic{30, &setup_symbolic};
const CommandRegistration mistakes{32, &setup_mistakes};
const CommandRegistration session{33, &setup_session};
const CommandRegistration hands{37, &setup_hands};

}  // namespace
}  // namespace werkbank::app
