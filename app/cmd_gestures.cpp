// `werkbank gestures import|train|eval|recognise` and `werkbank eval activities`: trajectory
// recognition with the Condensation recogniser (thesis Ch. 5.3-5.4) and the $1 and 1-NN
// baselines.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/eval/gesture_evaluation.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/gesture_training.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/scenarios/person_camera.hpp"
#include "werkbank/sim/activity_generator.hpp"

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
  if (!r) {
    std::cerr << "werkbank gestures import: " << r.error().message << "\n";
    return 1;
  }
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
  if (!domain) {
    std::cerr << "werkbank gestures train: " << domain.error().message << "\n";
    return 1;
  }
  auto spec = load_spec(spec_file, *domain);
  if (!spec) {
    std::cerr << "werkbank gestures train: " << spec.error().message << "\n";
    return 1;
  }
  Result<GestureModelSet> models = Result<GestureModelSet>::failure("no examples");
  if (generated) {
    models = train_construction_models(*spec, *domain, {});
  } else {
    auto ex = read_examples(examples);
    if (!ex) {
      std::cerr << "werkbank gestures train: " << ex.error().message << "\n";
      return 1;
    }
    models = train_from_examples(*spec, *ex);
  }
  if (!models) {
    std::cerr << "werkbank gestures train: " << models.error().message << "\n";
    return 1;
  }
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

// One JSON object: the counts and each recogniser's accuracy (correct / total).
std::string isolated_report_json(const IsolatedGestureReport& r) {
  auto result = [](const ClassificationResult& c) {
    return nlohmann::json{{"correct", c.correct}, {"total", c.total}, {"accuracy", c.accuracy()}};
  };
  nlohmann::json j{{"train", r.train},
                   {"test", r.test},
                   {"models", r.models},
                   {"samples", r.samples},
                   {"condensation", result(r.condensation)}};
  if (r.dollar) j["dollar1"] = result(*r.dollar);
  if (r.nearest) j["nearest_neighbour"] = result(*r.nearest);
  return j.dump();
}

int run_eval(const IsolatedGestureOptions& o, bool json) {
  auto report = evaluate_isolated_gestures(o);
  if (!report) {
    std::cerr << "werkbank gestures eval: " << report.error().message << "\n";
    return 1;
  }
  std::cout << (json ? isolated_report_json(*report) + "\n" : format_isolated_report(*report));
  return 0;
}

struct RecogniseArgs {
  std::string models, domain = "construction", input, out;
};

// Reads a `hands` stream (DESIGN.md) and writes it on with the recognised activities: every
// valid line passes through (so a later stage still sees the hands), each parent recognition
// follows as an `activities` line with the domain's hand, action and Connect type.
int run_recognise(const RecogniseArgs& a) {
  const char* who = "werkbank gestures recognise: ";
  auto domain = load_domain(a.domain);
  if (!domain) {
    std::cerr << who << domain.error().message << "\n";
    return 1;
  }
  auto models = GestureModelSet::load_file(a.models.empty() ? domain->models_file
                                                            : std::filesystem::path(a.models));
  if (!models) {
    std::cerr << who << models.error().message << "\n";
    return 1;
  }
  if (models->feature_count() != 5 || !models->trained()) {
    std::cerr << who << (a.models.empty() ? domain->models_file.string() : a.models)
              << " is not a trained two-hand model (Eq. 5.2 needs 5 features; train it with "
                 "`werkbank gestures train --generated --out FILE`)\n";
    return 1;
  }
  if (auto s = domain->check(*models); !s) {
    std::cerr << who << s.error().message << "\n";
    return 1;
  }
  auto in = core::Input::open(a.input);
  auto out = core::Output::open(a.out);
  if (!in || !out) {
    std::cerr << who << (!in ? in.error().message : out.error().message) << "\n";
    return 1;
  }
  std::ostream& o = out.value().stream();
  ActivityRecogniser recogniser(*models, *domain);
  core::JsonLinesReader reader(in.value().stream(), in.value().name());
  std::string line;
  std::optional<std::array<double, 2>> left, right;
  while (reader.next(line)) {
    auto parsed = reasoning::parse_observation_line(line);
    if (!parsed) {
      reader.report(parsed.error().message);
      for (const auto& p : reader.take_new_problems()) std::cerr << p.message() << "\n";
      continue;
    }
    o << line << "\n";
    if (parsed->stream != reasoning::StreamKind::hands) continue;
    for (const auto& h : parsed->hands) {
      const std::array<double, 2> p{h.position.x, h.position.y};
      (h.hand == reasoning::Hand::left ? left : right) = p;
    }
    if (!left || !right) continue;
    for (const auto& e : recogniser.step(*left, *right, parsed->t))
      if (e.recognition.is_parent)
        o << reasoning::to_json_line(e.recognition.t, e.activity) << "\n";
  }
  o.flush();
  for (const auto& p : reader.take_new_problems()) std::cerr << p.message() << "\n";
  if (auto verdict = reader.verdict(); !verdict) {
    std::cerr << who << verdict.error().message << "\n";
    return 1;
  }
  return 0;
}

struct ActivityEvalArgs {
  ActivityTableOptions table;
  std::string spec, domain = "construction";
};

int run_eval_activities(const ActivityEvalArgs& a) {
  auto domain = load_domain(a.domain);
  if (!domain) {
    std::cerr << "werkbank eval activities: " << domain.error().message << "\n";
    return 1;
  }
  auto spec = load_spec(a.spec, *domain);
  if (!spec) {
    std::cerr << "werkbank eval activities: " << spec.error().message << "\n";
    return 1;
  }
  auto table = activity_table(*spec, *domain, a.table);
  if (!table) {
    std::cerr << "werkbank eval activities: " << table.error().message << "\n";
    return 1;
  }
  std::cout << format_activity_table(*table);
  return 0;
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

  auto* act = eval_group(root)->add_subcommand(
      "activities", "Table 5.1 on generated persons: child/parent models and Put/Screw");
  auto ao = std::make_shared<ActivityEvalArgs>();
  act->add_option("--persons", ao->table.evaluation.persons,
                  "Test persons (never used in training)");
  act->add_option("--sequences", ao->table.evaluation.sequences_per_person,
                  "Sequences per test person");
  act->add_option("--seed", ao->table.evaluation.seed,
                  "Seed of the test persons and their sequences (default 2; the README's "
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

int demo_gestures(DemoContext& context) {
  auto& out = context.out;
  auto domain = load_domain("construction");
  if (!domain) {
    out << domain.error().message << "\n";
    return 1;
  }
  auto spec = load_spec("", *domain);
  if (!spec) {
    out << spec.error().message << "\n";
    return 1;
  }
  auto models = train_construction_models(*spec, *domain, {});
  if (!models) {
    out << models.error().message << "\n";
    return 1;
  }
  out << "Child models trained from labelled segments of 5 generated persons (thesis p. 100);\n"
         "a person never seen in training performs the test sequence (pick bolt, pick bar,\n"
         "put, pick cube, screw, place). Skin regions -> Kalman tracks -> the two hands:\n\n";
  const auto person = sim::SimPerson::random(201, 9);
  const auto seq = sim::generate_construction_sequence(person, 9, "Screw R");
  const auto regions = sim::render_regions(seq, {}, 9);
  HandTracker tracker;
  ActivityRecogniser rec(*models, *domain);
  std::vector<ActivityEvent> events;
  out << "   t/s   left hand (x, y)   right hand (x, y)\n";
  for (int f = 0; f < seq.frames(); ++f) {
    const auto h = tracker.step(scenarios::tracker_regions(regions[f]));
    if (!h.left.valid || !h.right.valid) continue;
    if (f % 25 == 0)
      out << std::fixed << std::setprecision(1) << std::setw(6) << f / 25.0 << "   ("
          << std::setw(5) << h.left.x << ", " << std::setw(5) << h.left.y << ")     ("
          << std::setw(5) << h.right.x << ", " << std::setw(5) << h.right.y << ")\n";
    for (auto& e : rec.step({h.left.x, h.left.y}, {h.right.x, h.right.y}, f / 25.0))
      events.push_back(e);
  }
  out << "\nRecognised (end probability > D_rec = " << models->recognition_threshold()
      << ", Eq. 5.10/5.11):\n";
  for (const auto& e : events) {
    if (!e.recognition.is_parent) continue;
    out << "  t = " << std::fixed << std::setprecision(2) << e.recognition.t << " s  " << std::left
        << std::setw(14) << e.recognition.name << std::right << " P_end = " << std::setprecision(3)
        << e.recognition.end_probability << "  alpha = " << std::setprecision(2)
        << e.recognition.alpha << "  rho = " << e.recognition.rho;
    if (e.connect_start_frame >= 0)
      out << "  -> " << (e.connect_type.empty() ? "rejected" : e.connect_type) << " (FFT)";
    out << "\n";
  }
  out << "\nTruth: ";
  for (const auto& a : seq.activities)
    out << a.parent << (a.connect_type.empty() ? "" : " (" + a.connect_type + ")") << "; ";
  out << "\n";
  return 0;
}

const CommandRegistration registration{70, &setup};
const DemoRegistration demo{70, "Hand tracking and activity recognition", &demo_gestures};

}  // namespace
}  // namespace werkbank::app
