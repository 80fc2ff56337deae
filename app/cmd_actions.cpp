// `werkbank actions recognize|train|generate` and `werkbank eval actions`: integrated action
// recognition with object context (thesis Ch. 6.2-6.5).
#include <filesystem>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/action_demos.hpp"
#include "werkbank/eval/action_runs.hpp"
#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/pipeline/action_runs.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::eval;

// One event line per action recognised on hands and objects streams (one file or several,
// `-` for standard input), merged by time.
int run_recognize(const pipeline::ActionRunOptions& a) {
  const char* who = "werkbank actions recognize: ";
  auto trained = domain_trajectory_models(a.domain, a.models, lines_to_stderr(who));
  if (failed(trained, who)) return 1;
  auto counts = pipeline::recognise_actions(a, std::move(trained).value(), lines_to_stderr(""));
  if (failed(counts, who)) return 1;
  std::cerr << who << counts->actions << " actions from " << counts->lines << " lines\n";
  return 0;
}

// The unified context areas per frame (p. 117) as an `areas` stream, one frame's as a picture.
int run_areas(const pipeline::AreaRunOptions& a) {
  const char* who = "werkbank actions areas: ";
  auto trained = domain_trajectory_models(a.domain, a.models, lines_to_stderr(who));
  if (failed(trained, who)) return 1;
  auto drawn = pipeline::draw_action_areas(a, std::move(trained).value(), lines_to_stderr(""));
  if (failed(drawn, who)) return 1;
  std::cerr << who << drawn->frames << " frames";
  if (!a.svg.empty()) std::cerr << "; picture of t = " << drawn->picture_t << " s -> " << a.svg;
  std::cerr << "\n";
  return 0;
}

int run_generate(const ActionGenerationRun& a) {
  const char* who = "werkbank actions generate: ";
  auto truth = write_generated_actions(a, lines_to_stderr(who));
  if (failed(truth, who)) return 1;
  std::cerr << *truth;
  return 0;
}

int demo_actions(DemoContext& context) { return eval::actions_demo(context.out); }

int demo_office(DemoContext& context) {
  // Into the demo's own temporary folder, which it named at its start.
  return eval::office_demo(context.out, context.folder / "office-areas.svg");
}

void add_training_options(CLI::App* cmd, ActivityTrainingOptions& t) {
  cmd->add_option("--train-persons", t.persons, "Training persons (default 5)");
  cmd->add_option("--train-sequences", t.sequences_per_person,
                  "Sequences per training person (default 12)");
}

// `werkbank eval …`'s subcommands of this chapter.
void setup_eval(CLI::App& root, Invocation& invocation) {
  auto* ev = eval_group(root)->add_subcommand(
      "actions",
      "Table 6.2 on generated sequences with object context, beside "
      "the Ch. 5 recogniser and a nearest-object baseline");
  auto ea = std::make_shared<ActionTableOptions>();
  ev->add_option("--domain", ea->domain, "Action domain NAME|FILE (default construction)");
  ev->add_option("--models", ea->models, "Trained trajectory models (default: train now)");
  ev->add_option("--persons", ea->evaluation.persons, "Test persons (default 6, from 101)");
  ev->add_option("--sequences", ea->evaluation.sequences_per_person,
                 "Sequences per test person (default 6)");
  ev->add_option("--first-person", ea->evaluation.first_person,
                 "First test person (default 101; 201.. is the validation set the domain's "
                 "context areas were chosen on)");
  ev->add_option("--samples", ea->evaluation.samples, "Override N per hand");
  ev->add_option("--baseline-frames", ea->evaluation.baseline_frames,
                 "Frames at the end of the reach the nearest-object baseline votes over (default "
                 "8, chosen on persons 201-206)")
      ->check(CLI::PositiveNumber);
  ev->add_flag("--sweep", ea->sweep,
               "Sweep F_necessary over 1.00 1.02 1.05 1.10 1.30 2.0 (F_missing mirrored)");
  ev->add_flag("--no-activities", ea->no_activities, "Leave out the Ch. 5 recogniser");
  ev->add_option("--something-else", ea->something_else,
                 "Instead: the real hands and objects of the Something-Else clips in DIR "
                 "(../shared/data/person/something-else): which object, beside the nearest-object "
                 "baseline");
  ev->add_option("--write-streams", ea->write_streams,
                 "With --something-else: write each clip's hands + objects streams to "
                 "DIR/CLIP.jsonl");
  ev->add_flag("--json", ea->json, "With --something-else: one JSON object");
  ev->add_flag("--misses", ea->misses,
               "Office: list every action not recognised with the events in its frames");
  ev->add_option("--repetitions", ea->repetitions,
                 "Office: repetitions of each action per test person (default 10)");
  add_training_options(ev, ea->train);
  on_run(ev, invocation, [ea] {
    const char* who = "werkbank eval actions: ";
    return failed(write_action_table(*ea, std::cout, lines_to_stderr(who)), who) ? 1 : 0;
  });

  auto* ea2 = eval_group(root)->add_subcommand(
      "areas",
      "Unified context areas (thesis 6.7): image share per frame and recall of the "
      "manipulated objects, per min_weight");
  auto ua = std::make_shared<AreaTableOptions>();
  ea2->add_option("--domain", ua->domain, "Action domain NAME|FILE (default office)");
  ea2->add_option("--models", ua->models, "Trained trajectory models (default: train now)");
  ea2->add_option("--first-person", ua->evaluation.first_person,
                  "First person (default 101, test; 201.. validation)");
  ea2->add_option("--persons", ua->evaluation.persons, "Persons (default 6)");
  ea2->add_option("--sequences", ua->evaluation.sequences_per_person,
                  "Construction: sequences per person (default 2)");
  ea2->add_option("--repetitions", ua->evaluation.repetitions,
                  "Office: repetitions of each action (default 10)");
  ea2->add_option("--samples", ua->evaluation.samples, "Override N per hand");
  ea2->add_option("--min-weight", ua->evaluation.min_weights,
                  "min_weight values (default 0 0.001 0.003 0.01 0.03 0.1)");
  ea2->add_flag("--misses", ua->misses,
                "List every object outside its area: the frame and where the samples' weight was");
  on_run(ea2, invocation, [ua] {
    const char* who = "werkbank eval areas: ";
    return failed(write_area_table(*ua, std::cout, lines_to_stderr(who)), who) ? 1 : 0;
  });
}

void setup_recognize(CLI::App* g, Invocation& invocation) {
  auto* rc = g->add_subcommand(
      "recognize",
      "Pick(X)/Place(X)/Connect with the manipulated object from hands + objects streams");
  rc->alias("recognise");
  auto ra = std::make_shared<pipeline::ActionRunOptions>();
  rc->add_option("--domain", ra->domain, "Action domain NAME|FILE (default construction)");
  rc->add_option("--models", ra->models,
                 "Trained trajectory models (werkbank actions train); default: train on "
                 "generated persons first");
  rc->add_option("--out", ra->out, "Write the event lines here (default: standard output)");
  rc->add_option("--trace", ra->trace,
                 "Write one JSON line per frame and hand: GHC, and per child model its samples, "
                 "bound samples, weight share and end probability");
  rc->add_option("STREAM", ra->inputs,
                 "hands and objects streams (JSON Lines; one file with both or several; - for "
                 "standard input)")
      ->required();
  on_run(rc, invocation, [ra] { return run_recognize(*ra); });
}

void setup_areas(CLI::App* g, Invocation& invocation) {
  auto* ar = g->add_subcommand(
      "areas",
      "Unified context areas per frame (thesis 6.7) as an areas stream and as an SVG picture");
  auto aa = std::make_shared<pipeline::AreaRunOptions>();
  ar->add_option("--domain", aa->domain, "Action domain NAME|FILE (default office)");
  ar->add_option("--models", aa->models, "Trained trajectory models (default: train now)");
  ar->add_option("--min-weight", aa->min_weight,
                 "Leave out pieces lighter than this (default: the domain's area_min_weight)");
  ar->add_option("--out", aa->out, "Write the areas lines here (default: standard output)");
  ar->add_option("--svg", aa->svg, "Also draw one frame's areas over its objects (SVG)");
  ar->add_option("--at", aa->at,
                 "The picture's time in s (default: the frame whose areas weigh most)");
  ar->add_option("STREAM", aa->inputs, "hands and objects streams (JSON Lines; - for stdin)")
      ->required();
  on_run(ar, invocation, [aa] { return run_areas(*aa); });
}

void setup_train(CLI::App* g, Invocation& invocation) {
  auto* tr = g->add_subcommand(
      "train",
      "Train the one-hand trajectory models and Put/Screw, on generated persons or from "
      "labelled example streams (p. 100)");
  auto ta = std::make_shared<ActionTrainingRun>();
  tr->add_option("--domain", ta->domain, "Action domain NAME|FILE (default construction)");
  tr->add_option("--out", ta->out, "Model file to write")->required();
  tr->add_flag("--generated", ta->generated, "Train on generated persons");
  tr->add_option(
      "--examples", ta->examples,
      "Train from labelled example streams: hands lines plus label lines "
      "{\"t\":S,\"stream\":\"label\",\"end\":E,\"hand\":\"left|right|both\","
      "\"child\":C,\"parent\":P} (docs/streams.md; werkbank actions generate --labelled)");
  add_training_options(tr, ta->train);
  on_run(tr, invocation, [ta] {
    const char* who = "werkbank actions train: ";
    return failed(train_action_models(*ta, lines_to_stderr(who)), who) ? 1 : 0;
  });
}

void setup_generate(CLI::App* g, Invocation& invocation) {
  auto* gen = g->add_subcommand(
      "generate", "One generated test sequence as hands + objects lines (truth on stderr)");
  auto ga = std::make_shared<ActionGenerationRun>();
  gen->add_option("--domain", ga->domain, "Action domain NAME|FILE (default construction)");
  gen->add_option("--repetitions", ga->repetitions,
                  "Office: repetitions of each action (default 10, as eval actions)");
  gen->add_option("--person", ga->person, "Generated person (default 101, a test person)");
  gen->add_option("--sequence", ga->sequence, "Sequence of that person (default 0)");
  gen->add_option("--seed", ga->seed, "Seed (default 2, as eval actions)");
  gen->add_option("--out", ga->out, "Write here (default: standard output)");
  gen->add_flag("--labelled", ga->labelled,
                "Also write label lines: each child and parent model instance with its hand "
                "(the input of actions train --examples)");
  gen->add_option("--training", ga->training,
                  "Instead: write the training set of actions train --generated (persons 1-5 x "
                  "12 sequences, seed 1) as labelled streams DIR/pP-sK.jsonl");
  add_training_options(gen, ga->train);
  on_run(gen, invocation, [ga] { return run_generate(*ga); });
}

void setup(CLI::App& root, Invocation& invocation) {
  command_group(root, "actions",
                "Action recognition with object context (thesis Ch. 6): recognize, train, generate",
                invocation, {&setup_recognize, &setup_areas, &setup_train, &setup_generate});
  setup_eval(root, invocation);
}

const CommandRegistration registration{36, &setup};
const DemoRegistration demo{
    75, "Action recognition with object context (Pick(X), Place(X), Connect)", &demo_actions};
const DemoRegistration office_demo{
    76, "Recognising office actions with object context and unified context areas (thesis 6.6-6.7)",
    &demo_office};

}  // namespace
}  // namespace werkbank::app
