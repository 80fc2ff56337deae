// `werkbank eval hands`: the person camera's chain on real frames (the Something-Else clips of
// ../shared/data/person/something-else) — skin segmentation, moving skin, tracking and hand
// selection — scored against the annotated hand boxes, beside the largest-skin-region and the
// global-model tracker baselines in the same run. Flags only: the evaluation is
// eval/hand_evaluation.hpp.
#include <algorithm>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/hand_evaluation.hpp"

namespace werkbank::app {
namespace {

struct HandFlags {
  std::string data;
  std::string clips = "test";
  std::vector<std::string> names;
  std::string motion = "restrict";
  std::string adapt = "off";
  bool json = false;
  bool quiet = false;
  eval::HandEvaluationOptions options;
};

int run_hands(HandFlags f) {
  const auto fail = [](const std::string& message, int code) {
    std::cerr << "werkbank eval hands: " << message << "\n";
    return code;
  };
  auto mode = perception::parse_motion_mode(f.motion);
  if (!mode) return fail(mode.error().message, 2);
  if (f.adapt != "on" && f.adapt != "off") return fail("--adapt must be on or off", 2);
  f.options.chain.motion.mode = *mode;
  f.options.chain.adapt = f.adapt == "on";
  if (auto v = f.options.chain.validate(); !v) return fail(v.error().message, 2);
  auto set = eval::parse_clip_set(f.clips);
  if (!set) return fail(set.error().message, 2);
  const std::filesystem::path dir = f.data.empty()
                                        ? shared_data_directory() / "person/something-else"
                                        : std::filesystem::path(f.data);
  auto all = eval::load_something_else(dir);
  if (!all) return fail(all.error().message, 1);
  std::vector<eval::HandClip> clips;
  std::string set_name = eval::to_string(*set);
  if (f.names.empty()) {
    clips = eval::select_clips(*all, *set);
  } else {
    set_name.clear();
    for (const auto& name : f.names) {
      auto it = std::find_if(all->begin(), all->end(),
                             [&](const eval::HandClip& c) { return c.name == name; });
      if (it == all->end()) return fail("no clip " + name + " in " + dir.string(), 1);
      clips.push_back(*it);
      set_name += (set_name.empty() ? "" : " ") + name;
    }
  }
  if (!f.quiet) f.options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  auto report = eval::evaluate_hands(clips, f.options);
  if (!report) return fail(report.error().message, 1);
  report.value().set = set_name;
  std::cout << (f.json ? eval::hand_report_json(*report) + "\n"
                       : eval::format_hand_report(*report));
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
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
  cmd->add_option("--max-frames", f->options.max_frames, "Frames per clip (default all)");
  cmd->add_option("--dump", f->options.dump,
                  "Write a picture of every annotated frame here (box, centres, skin masks)");
  cmd->add_flag("--json", f->json, "One JSON object instead of the table");
  cmd->add_flag("--quiet", f->quiet, "No progress lines on stderr");
  on_run(cmd, invocation, [f] { return run_hands(*f); });
}

const CommandRegistration registration{37, &setup};

}  // namespace
}  // namespace werkbank::app
