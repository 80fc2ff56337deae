// `werkbank actions recognize|train|generate` and `werkbank eval actions`: integrated action
// recognition with object context (thesis Ch. 6.2-6.5).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command_failure.hpp"
#include "registry.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/eval/action_demos.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/eval/action_tables.hpp"
#include "werkbank/eval/area_evaluation.hpp"
#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/eval/real_actions.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/sim/action_scene.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::perception;
using namespace werkbank::eval;

// The trained one-hand trajectory models: --models FILE, or trained now on generated persons.
Result<GestureModelSet> trajectories(const ActionDomain& domain, const std::string& models,
                                     const ActivityTrainingOptions& train, const char* who) {
  return trajectory_models(domain, models, train,
                           [who](const std::string& line) { std::cerr << who << line << "\n"; });
}

// Hands and objects streams (one file or several, `-` for standard input), in time order; at
// the same time the objects come first, so a frame's hands see its scene.
Result<std::vector<reasoning::Observation>> read_streams(const std::vector<std::string>& inputs) {
  std::vector<reasoning::Observation> observations;
  for (const auto& input : inputs) {
    auto in = core::Input::open(input);
    if (!in) return in.error();
    auto stream = reasoning::read_observations(in.value().stream(), in.value().name());
    for (const auto& p : stream.problems) std::cerr << p.message << "\n";
    for (auto& o : stream.observations)
      if (o.stream == reasoning::StreamKind::hands || o.stream == reasoning::StreamKind::objects)
        observations.push_back(std::move(o));
  }
  std::stable_sort(observations.begin(), observations.end(), [](const auto& x, const auto& y) {
    if (x.t != y.t) return x.t < y.t;
    return x.stream == reasoning::StreamKind::objects && y.stream != x.stream;
  });
  return observations;
}

struct RecognizeArgs {
  std::string domain = "construction", models, out, trace;
  std::vector<std::string> inputs;
};

// The Workbench with action recognition only (no person camera, no symbolic layer) on the
// trained `models` of `domain`.
Result<pipeline::Workbench> action_workbench(const std::string& domain, GestureModelSet models,
                                             double area_min_weight = -1) {
  pipeline::WorkbenchOptions options;
  options.stages = {std::nullopt, std::nullopt, false, false};
  options.actions.domain = domain;
  options.actions.trained = std::make_shared<const GestureModelSet>(std::move(models));
  options.actions.area_min_weight = area_min_weight;
  return pipeline::Workbench::create(options);
}

// Runs `bench` on the observations in their order; false after a message.
bool run_on(pipeline::Workbench& bench, std::vector<reasoning::Observation> observations,
            const char* who) {
  bench.add_source(pipeline::GeneratorSource::of("hands and objects",
                                                 pipeline::StreamType::observations,
                                                 {observations.begin(), observations.end()}));
  const Status ran = bench.run();
  if (!ran) std::cerr << who << ran.error().message << "\n";
  return ran.ok();
}

// The Workbench's action recognition on hands and objects streams (one file or several, `-`
// for standard input), merged by time: one event line per recognised action.
int run_recognize(const RecognizeArgs& a) {
  const char* who = "werkbank actions recognize: ";
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  auto models = trajectories(*domain, a.models, {}, who);
  if (failed(models, who)) return 1;
  auto bench = action_workbench(a.domain, std::move(models).value());
  if (failed(bench, who)) return 1;
  auto read = read_streams(a.inputs);
  if (failed(read, who)) return 1;
  auto out = core::Output::open(a.out);
  if (failed(out, who)) return 1;
  std::ofstream trace;
  if (!a.trace.empty()) {
    trace.open(a.trace);
    if (!trace) {
      std::cerr << who << "cannot write " << a.trace << "\n";
      return 1;
    }
  }
  int actions = 0;
  std::ostream& o = out.value().stream();
  bench.value().on_action_frame([&](const pipeline::ActionStage& stage, double) {
    for (const auto& line : stage.last_lines()) o << line << "\n";
    actions += static_cast<int>(stage.last_lines().size());
    if (trace.is_open())
      for (const auto& line : stage.trace_lines()) trace << line << "\n";
  });
  const size_t lines = read->size();
  if (!run_on(bench.value(), std::move(read).value(), who)) return 1;
  o.flush();
  std::cerr << who << actions << " actions from " << lines << " lines\n";
  return 0;
}

struct AreasArgs {
  std::string domain = "office", models, out, svg;
  double min_weight = -1;  // < 0: the domain's
  double at = -1;          // the picture's time (s); < 0: the frame with the heaviest areas
  std::vector<std::string> inputs;
};

// The Workbench's action recognition on hands and objects streams, with its unified context
// areas per frame (p. 117) as an `areas` stream, and one frame's as a picture.
int run_areas(const AreasArgs& a) {
  const char* who = "werkbank actions areas: ";
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  auto models = trajectories(*domain, a.models, {}, who);
  if (failed(models, who)) return 1;
  auto bench = action_workbench(a.domain, std::move(models).value(), a.min_weight);
  if (failed(bench, who)) return 1;
  auto read = read_streams(a.inputs);
  if (failed(read, who)) return 1;
  auto out = core::Output::open(a.out);
  if (failed(out, who)) return 1;
  const double min_weight = a.min_weight >= 0 ? a.min_weight : domain->area_min_weight;
  struct Picture {
    double t = -1, weight = -1;
    UnifiedAreas areas;
    std::vector<reasoning::SceneObject> objects;
    std::vector<std::array<double, 2>> hands;
  } picture;
  int frames = 0;
  bench.value().on_action_frame([&](const pipeline::ActionStage& stage, double t) {
    const auto& areas = stage.last_areas()->areas;
    out.value().stream() << to_json_line(t, areas) << "\n";
    ++frames;
    double weight = 0;
    for (const auto& u : areas.objects) weight += u.weight;
    const bool take = a.at >= 0 ? picture.t < 0 && t >= a.at - 1e-9 : weight > picture.weight;
    if (take) picture = {t, weight, areas, stage.scene(), stage.hand_positions()};
  });
  if (!run_on(bench.value(), std::move(read).value(), who)) return 1;
  out.value().stream().flush();
  if (!a.svg.empty() && picture.t >= 0) {
    std::ostringstream title;
    title << domain->name << ", t = " << std::fixed << std::setprecision(2) << picture.t
          << " s: unified context areas (min weight " << min_weight << ")";
    std::ofstream file(a.svg);
    if (!file || !(file << areas_svg(picture.areas, picture.objects, picture.hands, 192, 144,
                                     title.str()))) {
      std::cerr << who << "cannot write " << a.svg << "\n";
      return 1;
    }
  }
  std::cerr << who << frames << " frames";
  if (!a.svg.empty()) std::cerr << "; picture of t = " << picture.t << " s -> " << a.svg;
  std::cerr << "\n";
  return 0;
}

struct TrainArgs {
  std::string domain = "construction", out;
  ActivityTrainingOptions train;
  bool generated = false;
  std::vector<std::string> examples;  // labelled example streams
};

int run_train(const TrainArgs& a) {
  const char* who = "werkbank actions train: ";
  if (a.generated == !a.examples.empty()) {
    std::cerr << who << "give either --generated or --examples FILE...\n";
    return 1;
  }
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  auto models =
      a.generated ? trajectories(*domain, "", a.train, who)
                  : train_from_labelled_files(*domain, a.examples, [who](const std::string& line) {
                      std::cerr << who << line << "\n";
                    });
  if (failed(models, who)) return 1;
  std::ofstream file(a.out);
  if (!file || !(file << models->to_json() << "\n")) {
    std::cerr << who << "cannot write " << a.out << "\n";
    return 1;
  }
  std::cerr << who << "trained " << models->children.size() << " trajectory models and "
            << models->connect.references.size() << " Put/Screw references -> " << a.out << "\n";
  return 0;
}

struct GenerateArgs : ActionSequenceChoice {
  std::string out;
  bool labelled = false;  // also the label lines (perception/action_examples.hpp)
  std::string training;   // write the training set of --generated here, one file per sequence
  ActivityTrainingOptions train;
};

// The training sequences of `actions train --generated` as labelled streams, DIR/pP-sK.jsonl.
int write_training_set(const GenerateArgs& a) {
  const char* who = "werkbank actions generate: ";
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  auto files = write_training_streams(*domain, a.train, a.training);
  if (failed(files, who)) return 1;
  std::cerr << who << *files << " labelled training streams (persons " << a.train.first_person
            << "-" << a.train.first_person + a.train.persons - 1 << ", seed " << a.train.seed
            << ") -> " << a.training << "\n";
  return 0;
}

// One generated test sequence as hands + objects lines (with --labelled also the label lines);
// the truth goes to standard error.
int run_generate(const GenerateArgs& a) {
  const char* who = "werkbank actions generate: ";
  if ((a.labelled || !a.training.empty()) && a.domain != "construction") {
    std::cerr << who << "--labelled and --training write construction sequences only\n";
    return 1;
  }
  if (!a.training.empty()) return write_training_set(a);
  const auto generated = generate_actions(a);
  auto out = core::Output::open(a.out);
  if (failed(out, who)) return 1;
  std::optional<ActionDomain> domain;
  if (a.labelled) {
    auto loaded = load_action_domain(a.domain);
    if (failed(loaded, who)) return 1;
    domain = std::move(loaded).value();
  }
  auto text = generated_actions_text(generated, domain ? &*domain : nullptr);
  if (failed(text, who)) return 1;
  out.value().stream() << *text << std::flush;
  std::cerr << truth_lines(generated, a.domain == "office");
  return 0;
}

struct EvalAreasArgs {
  std::string domain = "office", models;
  AreaEvaluationOptions options;
  bool misses = false;
};

int run_eval_areas(const EvalAreasArgs& a) {
  const char* who = "werkbank eval areas: ";
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  auto models = trajectories(*domain, a.models, {}, who);
  if (failed(models, who)) return 1;
  const auto& o = a.options;
  std::cout << "Unified context areas (" << domain->name << ", " << o.width << " x " << o.height
            << " px), persons " << o.first_person << "-" << o.first_person + o.persons - 1
            << "; the domain's area_min_weight is " << domain->area_min_weight << "\n"
            << format_area_rows(evaluate_areas(*domain, *models, o), a.misses);
  return 0;
}

int run_eval(const ActionTableOptions& a) {
  const char* who = "werkbank eval actions: ";
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  const Status written = write_action_table(
      *domain, a, std::cout, [who](const std::string& line) { std::cerr << who << line << "\n"; });
  if (failed(written, who)) return 1;
  return 0;
}

int demo_actions(DemoContext& context) { return eval::actions_demo(context.out); }

int demo_office(DemoContext& context) {
  // Beside the demo database; without one (an in-memory demo) in the temporary directory.
  const auto dir = context.database.empty() ? std::filesystem::temp_directory_path()
                                            : context.database.parent_path();
  return eval::office_demo(context.out, dir / "office-areas.svg");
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
  ev->add_option("--domain", ea->domain, "Domain name (default construction)");
  ev->add_option("--models", ea->models, "Trained trajectory models (default: train now)");
  ev->add_option("--persons", ea->evaluation.persons, "Test persons (default 6, from 101)");
  ev->add_option("--sequences", ea->evaluation.sequences_per_person,
                 "Sequences per test person (default 6)");
  ev->add_option("--first-person", ea->evaluation.first_person,
                 "First test person (default 101; 201.. is the validation set the domain's "
                 "context areas were chosen on)");
  ev->add_option("--samples", ea->evaluation.samples, "Override N per hand");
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
  on_run(ev, invocation, [ea] { return run_eval(*ea); });

  auto* ea2 = eval_group(root)->add_subcommand(
      "areas",
      "Unified context areas (thesis 6.7): image share per frame and recall of the "
      "manipulated objects, per min_weight");
  auto ua = std::make_shared<EvalAreasArgs>();
  ea2->add_option("--domain", ua->domain, "office or construction (default office)");
  ea2->add_option("--models", ua->models, "Trained trajectory models (default: train now)");
  ea2->add_option("--first-person", ua->options.first_person,
                  "First person (default 101, test; 201.. validation)");
  ea2->add_option("--persons", ua->options.persons, "Persons (default 6)");
  ea2->add_option("--sequences", ua->options.sequences_per_person,
                  "Construction: sequences per person (default 2)");
  ea2->add_option("--repetitions", ua->options.repetitions,
                  "Office: repetitions of each action (default 10)");
  ea2->add_option("--samples", ua->options.samples, "Override N per hand");
  ea2->add_option("--min-weight", ua->options.min_weights,
                  "min_weight values (default 0 0.001 0.003 0.01 0.03 0.1)");
  ea2->add_flag("--misses", ua->misses,
                "List every object outside its area: the frame and where the samples' weight was");
  on_run(ea2, invocation, [ua] { return run_eval_areas(*ua); });
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* g = root.add_subcommand(
      "actions",
      "Action recognition with object context (thesis Ch. 6): recognize, train, generate");
  g->require_subcommand(1);

  auto* rc = g->add_subcommand(
      "recognize",
      "Pick(X)/Place(X)/Connect with the manipulated object from hands + objects streams");
  rc->alias("recognise");
  auto ra = std::make_shared<RecognizeArgs>();
  rc->add_option("--domain", ra->domain,
                 "Action domain (data/domains/NAME/actions.json) or file (default construction)");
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

  auto* ar = g->add_subcommand(
      "areas",
      "Unified context areas per frame (thesis 6.7) as an areas stream and as an SVG picture");
  auto aa = std::make_shared<AreasArgs>();
  ar->add_option("--domain", aa->domain, "Action domain (default office)");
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

  auto* tr = g->add_subcommand(
      "train",
      "Train the one-hand trajectory models and Put/Screw, on generated persons or from "
      "labelled example streams (p. 100)");
  auto ta = std::make_shared<TrainArgs>();
  tr->add_option("--domain", ta->domain, "Action domain (default construction)");
  tr->add_option("--out", ta->out, "Model file to write")->required();
  tr->add_flag("--generated", ta->generated, "Train on generated persons");
  tr->add_option(
      "--examples", ta->examples,
      "Train from labelled example streams: hands lines plus label lines "
      "{\"t\":S,\"stream\":\"label\",\"end\":E,\"hand\":\"left|right|both\","
      "\"child\":C,\"parent\":P} (docs/streams.md; werkbank actions generate --labelled)");
  add_training_options(tr, ta->train);
  on_run(tr, invocation, [ta] { return run_train(*ta); });

  auto* gen = g->add_subcommand(
      "generate", "One generated test sequence as hands + objects lines (truth on stderr)");
  auto ga = std::make_shared<GenerateArgs>();
  gen->add_option("--domain", ga->domain, "construction or office (default construction)");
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
