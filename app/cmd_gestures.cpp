// `werkbank gestures import|train|eval|recognise` and `werkbank eval activities`: trajectory
// recognition with the Condensation recogniser (thesis Ch. 5.3-5.4) and the $1 and 1-NN
// baselines.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_failure.hpp"
#include "registry.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/eval/gesture_evaluation.hpp"
#include "werkbank/eval/person_camera_demos.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/gesture_training.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::perception;
using namespace werkbank::eval;

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int run_import(const std::string& kind, const std::string& dir, const std::string& out) {
  Result<std::vector<TrajectoryExample>> r =
      kind == "dollar1"
          ? import_dollar1(dir)
          : (kind == "midair" ? import_midair(dir)
                              : Result<std::vector<TrajectoryExample>>::failure(
                                    "unknown set '" + kind + "': expected dollar1 or midair"));
  if (failed(r, "werkbank gestures import: ")) return 1;
  if (out.empty()) {
    for (const auto& e : *r) std::cout << to_json_line(e) << "\n";
  } else if (auto s = write_examples(out, *r); !s) {
    std::cerr << "werkbank gestures import: " << s.error().message << "\n";
    return 1;
  }
  std::cerr << "imported " << r->size() << " examples\n";
  return 0;
}

Result<GestureModelSet> load_spec(const std::string& spec, const Domain& domain) {
  return GestureModelSet::load_file(spec.empty() ? domain.models_file
                                                 : std::filesystem::path(spec));
}

int run_train(const std::string& examples, const std::string& spec_file, const std::string& out,
              bool generated, const std::string& domain_name) {
  auto domain = load_domain(domain_name);
  if (failed(domain, "werkbank gestures train: ")) return 1;
  auto spec = load_spec(spec_file, *domain);
  if (failed(spec, "werkbank gestures train: ")) return 1;
  Result<GestureModelSet> models = Result<GestureModelSet>::failure("no examples");
  if (generated) {
    models = train_construction_models(*spec, *domain, {});
  } else {
    auto ex = read_examples(examples);
    if (failed(ex, "werkbank gestures train: ")) return 1;
    models = train_from_examples(*spec, *ex);
  }
  if (failed(models, "werkbank gestures train: ")) return 1;
  std::ofstream o(out);
  o << models->to_json() << "\n";
  if (!o) {
    std::cerr << "werkbank gestures train: cannot write " << out << "\n";
    return 1;
  }
  std::cerr << "trained " << models->children.size() << " child models, " << models->parents.size()
            << " parent models -> " << out << "\n";
  return 0;
}

int run_eval(const IsolatedGestureOptions& o, bool json) {
  auto report = evaluate_isolated_gestures(o);
  if (failed(report, "werkbank gestures eval: ")) return 1;
  std::cout << (json ? isolated_report_json(*report) + "\n" : format_isolated_report(*report));
  return 0;
}

struct RecogniseArgs {
  std::string models, domain = "construction", input, out;
};

// The Workbench from the hands until the activities: every valid line of a `hands` stream
// passes through (so a later stage still sees the hands), each parent recognition follows as
// an `activities` line with the domain's hand, action and Connect type.
int run_recognise(const RecogniseArgs& a) {
  const char* who = "werkbank gestures recognise: ";
  pipeline::WorkbenchOptions options;
  options.stages = {pipeline::StreamType::hands, pipeline::StreamType::observations, false, false};
  options.person_camera.domain = a.domain;
  options.person_camera.gesture_models = a.models;
  auto bench = pipeline::Workbench::create(options);
  if (failed(bench, who)) return 1;
  std::ostream* o = nullptr;
  bool passed = false;  // the packet just delivered was written as its line
  auto in = pipeline::JsonLinesSource::open(a.input, pipeline::StreamType::hands,
                                            {[&](const std::string& line) {
                                               *o << line << "\n";
                                               passed = true;
                                             },
                                             true, ""});
  auto out = core::Output::open(a.out);
  if (!in || !out) {
    std::cerr << who << (!in ? in.error().message : out.error().message) << "\n";
    return 1;
  }
  o = &out.value().stream();
  bench.value().tap_streams([&](const pipeline::Packet& p) {
    const auto* made = std::get_if<reasoning::Observation>(&p);
    if (!std::exchange(passed, false) && made) *o << reasoning::to_json_line(*made) << "\n";
  });
  bench.value().on_problem([](const std::string& p) { std::cerr << p << "\n"; });
  bench.value().add_source(std::move(in).value());
  const Status ran = bench.value().run();
  o->flush();
  if (failed(ran, who)) return 1;
  return 0;
}

struct ActivityEvalArgs {
  ActivityTableOptions table;
  std::string spec, domain = "construction";
};

int run_eval_activities(const ActivityEvalArgs& a) {
  auto domain = load_domain(a.domain);
  if (failed(domain, "werkbank eval activities: ")) return 1;
  auto spec = load_spec(a.spec, *domain);
  if (failed(spec, "werkbank eval activities: ")) return 1;
  auto table = activity_table(*spec, *domain, a.table);
  if (failed(table, "werkbank eval activities: ")) return 1;
  std::cout << format_activity_table(*table);
  return 0;
}

// `werkbank eval …`'s subcommands of this chapter.
void setup_eval_activities(CLI::App& root, Invocation& invocation) {
  auto* act = eval_group(root)->add_subcommand(
      "activities", "Table 5.1 on generated persons: child/parent models and Put/Screw");
  auto ao = std::make_shared<ActivityEvalArgs>();
  act->add_option("--persons", ao->table.evaluation.persons,
                  "Test persons (never used in training)");
  act->add_option("--sequences", ao->table.evaluation.sequences_per_person,
                  "Sequences per test person");
  act->add_option("--seed", ao->table.evaluation.seed,
                  "Seed of the test persons and their sequences (default 2; docs/results.md's "
                  "validation set is --first-person 301 --seed 77)");
  act->add_option("--first-person", ao->table.evaluation.first_person,
                  "Id of the first test person (default 101)");
  act->add_flag("!--no-outside", ao->table.outside,
                "Skip the persons outside the training range (ids from 501)");
  act->add_option("--train-persons", ao->table.train.persons, "Training persons");
  act->add_option("--train-sequences", ao->table.train.sequences_per_person,
                  "Sequences per training person");
  act->add_option("--samples", ao->table.samples, "Override N");
  act->add_option("--spec", ao->spec, "Model spec (default: the domain's models file)");
  act->add_option("--domain", ao->domain,
                  "Domain name (data/domains/NAME) or folder/file (default construction)");
  on_run(act, invocation, [ao] { return run_eval_activities(*ao); });
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* g =
      root.add_subcommand("gestures", "Trajectory recognition: import, train, eval, recognise");
  g->require_subcommand(1);

  auto* imp = g->add_subcommand("import", "Convert a shared trajectory set to werkbank's file");
  auto kind = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  imp->add_option("SET", *kind, "dollar1 or midair")->required();
  imp->add_option("DIR", *dir, "The set's folder")->required();
  imp->add_option("--out", *out, "Output file (default: standard output)");
  on_run(imp, invocation, [kind, dir, out] { return run_import(*kind, *dir, *out); });

  auto* tr = g->add_subcommand("train", "Train child models from labelled, segmented examples");
  auto examples = std::make_shared<std::string>();
  auto spec = std::make_shared<std::string>();
  auto models_out = std::make_shared<std::string>();
  auto generated = std::make_shared<bool>(false);
  auto train_domain = std::make_shared<std::string>("construction");
  tr->add_option("EXAMPLES", *examples, "Trajectory file (JSON Lines)");
  tr->add_option("--spec", *spec, "Model spec (default: the domain's models file)");
  tr->add_option("--domain", *train_domain,
                 "Domain name (data/domains/NAME) or folder/file (default construction)");
  tr->add_option("--out", *models_out, "Model file to write")->required();
  tr->add_flag("--generated", *generated,
               "Train the construction models on generated persons instead of EXAMPLES");
  on_run(tr, invocation, [examples, spec, models_out, generated, train_domain] {
    if (examples->empty() && !*generated) {
      std::cerr << "werkbank gestures train: give EXAMPLES or --generated\n";
      return 2;
    }
    return run_train(*examples, *spec, *models_out, *generated, *train_domain);
  });

  auto* ev = g->add_subcommand("eval", "Accuracy on test examples, next to the $1 recogniser");
  auto eo = std::make_shared<IsolatedGestureOptions>();
  auto subjects = std::make_shared<std::array<std::string, 2>>();
  ev->add_option("--models", eo->models, "Trained model file");
  ev->add_option("--train", eo->train, "Train on these examples (with --spec)");
  ev->add_option("--test", eo->test, "Test examples")->required();
  ev->add_option("--spec", eo->spec, "Spec for --train (default data/gestures/one_hand.json)");
  ev->add_option("--train-subjects", (*subjects)[0], "Only these subjects (a,b,…) of --train");
  ev->add_option("--test-subjects", (*subjects)[1], "Only these subjects of --test");
  ev->add_option("--train-split", eo->train_split, "Only examples with this \"split\" value");
  ev->add_option("--test-split", eo->test_split, "Only examples with this \"split\" value");
  ev->add_option("--samples", eo->samples, "Override N");
  auto eval_json = std::make_shared<bool>(false);
  ev->add_flag("--json", *eval_json, "One JSON object: counts and the three accuracies");
  on_run(ev, invocation, [eo, subjects, eval_json] {
    eo->train_subjects = split_list((*subjects)[0]);
    eo->test_subjects = split_list((*subjects)[1]);
    return run_eval(*eo, *eval_json);
  });

  auto* rc = g->add_subcommand("recognise", "Continuous recognition of a hands stream");
  rc->alias("recognize");
  auto ra = std::make_shared<RecogniseArgs>();
  rc->add_option("--models", ra->models,
                 "Trained two-hand model file (default: the domain's models file)");
  rc->add_option("--domain", ra->domain,
                 "Domain name (data/domains/NAME) or folder/file (default construction)");
  rc->add_option("--out", ra->out, "Write the stream here (default: standard output)");
  rc->add_option("OBS", ra->input, "Hands stream (JSON Lines; - for standard input)")->required();
  on_run(rc, invocation, [ra] { return run_recognise(*ra); });

  setup_eval_activities(root, invocation);
}

int demo_gestures(DemoContext& context) { return eval::gestures_demo(context.out); }

const CommandRegistration registration{70, &setup};
const DemoRegistration demo{70, "Hand tracking and activity recognition", &demo_gestures};

}  // namespace
}  // namespace werkbank::app
