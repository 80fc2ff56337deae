// `werkbank gestures import|train|eval|recognize` and `werkbank eval activities`: trajectory
// recognition with the Condensation recogniser (thesis Ch. 5.3-5.4) and the $1 baseline.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/gesture_evaluation.hpp"
#include "werkbank/perception/hand_tracker.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::app {
namespace {

// The `eval` group is shared with other topics (`werkbank eval symbolic`): find it or make it.
CLI::App* eval_group(CLI::App& root) {
  for (auto* s : root.get_subcommands([](CLI::App* a) { return a->get_name() == "eval"; }))
    return s;
  return root.add_subcommand("eval", "Evaluations on data with known ground truth");
}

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

Result<GestureModelSet> load_spec(const std::string& spec) {
  return GestureModelSet::load_file(spec.empty() ? data_file("gestures/construction.json")
                                                 : std::filesystem::path(spec));
}

int run_train(const std::string& examples, const std::string& spec_file, const std::string& out,
              bool generated) {
  auto spec = load_spec(spec_file);
  if (!spec) {
    std::cerr << "werkbank gestures train: " << spec.error().message << "\n";
    return 1;
  }
  Result<GestureModelSet> models = Result<GestureModelSet>::failure("no examples");
  if (generated) {
    models = train_construction_models(*spec, {});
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

struct EvalOptions {
  std::string models, train, test, spec;
  std::string train_subjects, test_subjects, train_split, test_split;
  int samples = 0;
};

std::vector<TrajectoryExample> filter(std::vector<TrajectoryExample> all,
                                      const std::string& subjects, const std::string& split) {
  const auto s = split_list(subjects);
  const std::set<std::string> wanted(s.begin(), s.end());
  std::vector<TrajectoryExample> out;
  for (auto& e : all) {
    if (!wanted.empty() && !wanted.count(e.subject)) continue;
    if (!split.empty() && (!e.extra.count("split") || e.extra.at("split") != split)) continue;
    out.push_back(std::move(e));
  }
  return out;
}

int run_eval(const EvalOptions& o) {
  auto test_all = read_examples(o.test);
  if (!test_all) {
    std::cerr << "werkbank gestures eval: " << test_all.error().message << "\n";
    return 1;
  }
  const auto test = filter(*test_all, o.test_subjects, o.test_split);
  std::vector<TrajectoryExample> train;
  Result<GestureModelSet> models = Result<GestureModelSet>::failure("give --models or --train");
  if (!o.models.empty()) {
    models = GestureModelSet::load_file(o.models);
  } else if (!o.train.empty()) {
    auto train_all = read_examples(o.train);
    if (!train_all) {
      std::cerr << "werkbank gestures eval: " << train_all.error().message << "\n";
      return 1;
    }
    train = filter(*train_all, o.train_subjects, o.train_split);
    auto spec = GestureModelSet::load_file(o.spec.empty() ? data_file("gestures/one_hand.json")
                                                          : std::filesystem::path(o.spec));
    if (!spec) {
      std::cerr << "werkbank gestures eval: " << spec.error().message << "\n";
      return 1;
    }
    models = train_from_examples(*spec, train);
  }
  if (!models) {
    std::cerr << "werkbank gestures eval: " << models.error().message << "\n";
    return 1;
  }
  if (o.samples > 0) models.value().parameters.samples = o.samples;
  std::cout << "train " << train.size() << " examples, test " << test.size() << " examples, "
            << models->parents.size() << " models, N = " << models->parameters.samples << "\n";
  std::optional<ClassificationResult> dollar;
  if (!train.empty()) {
    dollar = evaluate_dollar(train, test);
    std::cout << "\n$1 recogniser (Wobbrock et al. 2007, baseline):\n" << dollar->format();
  }
  const auto ours = evaluate_condensation(*models, test);
  std::cout << "\nCondensation recogniser:\n" << ours.format();
  if (dollar)
    std::cout << "\nside by side: condensation " << std::fixed << std::setprecision(3)
              << ours.accuracy() << "  $1 " << dollar->accuracy()
              << "\naccuracy: " << ours.accuracy() << "\n";
  return 0;
}

// Reads a `hands` observation stream (DESIGN.md) and recognises activities continuously.
int run_recognize(const std::string& models_file, const std::string& input) {
  auto models = GestureModelSet::load_file(models_file);
  if (!models) {
    std::cerr << "werkbank gestures recognize: " << models.error().message << "\n";
    return 1;
  }
  if (models->feature_count() != 5) {
    std::cerr << "werkbank gestures recognize: " << models_file
              << " is not a two-hand model (Eq. 5.2 needs 5 features)\n";
    return 1;
  }
  std::ifstream in(input);
  if (!in) {
    std::cerr << "werkbank gestures recognize: cannot read " << input << "\n";
    return 1;
  }
  ActivityRecogniser rec(*models);
  std::string line;
  int n = 0;
  std::optional<std::array<double, 2>> left, right;
  while (std::getline(in, line)) {
    ++n;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const std::exception&) {
      std::cerr << input << ":" << n << ": not JSON, skipped\n";
      continue;
    }
    if (!j.is_object() || !j.contains("t") || !j["t"].is_number()) {
      std::cerr << input << ":" << n << ": no \"t\", skipped\n";
      continue;
    }
    if (j.value("stream", "") != "hands" || !j.contains("hands") || !j["hands"].is_array())
      continue;
    for (const auto& h : j["hands"]) {
      if (!h.is_object() || !h.contains("x") || !h.contains("y") || !h["x"].is_number() ||
          !h["y"].is_number())
        continue;
      const std::array<double, 2> p{h["x"].get<double>(), h["y"].get<double>()};
      if (h.value("hand", "") == "left") left = p;
      if (h.value("hand", "") == "right") right = p;
    }
    if (!left || !right) continue;
    for (const auto& e : rec.step(*left, *right, j["t"].get<double>())) {
      const auto& r = e.recognition;
      nlohmann::json o{{"t", r.t},
                       {"event", "activity"},
                       {"model", r.name},
                       {"level", r.is_parent ? "parent" : "child"},
                       {"end_probability", r.end_probability},
                       {"alpha", r.alpha},
                       {"rho", r.rho},
                       {"phi", r.phi}};
      if (e.connect_start_frame >= 0) {
        o["connect"] = e.connect_type.empty() ? "rejected" : e.connect_type;
        o["connect_distance"] = e.connect_distance;
      }
      std::cout << o.dump() << "\n";
    }
  }
  return 0;
}

struct ActivityEvalOptions {
  int persons = 6, sequences = 6, train_persons = 5, train_sequences = 12, samples = 0;
  std::string spec;
};

int run_eval_activities(const ActivityEvalOptions& o) {
  auto spec = load_spec(o.spec);
  if (!spec) {
    std::cerr << "werkbank eval activities: " << spec.error().message << "\n";
    return 1;
  }
  ActivityTrainingOptions train;
  train.persons = o.train_persons;
  train.sequences_per_person = o.train_sequences;
  auto models = train_construction_models(*spec, train);
  if (!models) {
    std::cerr << "werkbank eval activities: " << models.error().message << "\n";
    return 1;
  }
  if (o.samples > 0) models.value().parameters.samples = o.samples;
  ActivityEvaluationOptions eval;
  eval.persons = o.persons;
  eval.sequences_per_person = o.sequences;
  std::cout << "trained on " << train.persons << " generated persons x "
            << train.sequences_per_person << " sequences; N = " << models->parameters.samples
            << ", w = " << models->parameters.window
            << ", D_rec = " << models->recognition_threshold() << "\n";
  const auto report = evaluate_activities(*models, eval);
  std::cout << format_report(report);
  std::cout << "parent models recognised: " << std::fixed << std::setprecision(3)
            << report.parent_rate() << "\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* g =
      root.add_subcommand("gestures", "Trajectory recognition: import, train, eval, recognize");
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
  tr->add_option("EXAMPLES", *examples, "Trajectory file (JSON Lines)");
  tr->add_option("--spec", *spec, "Model spec (default data/gestures/construction.json)");
  tr->add_option("--out", *models_out, "Model file to write")->required();
  tr->add_flag("--generated", *generated,
               "Train the construction models on generated persons instead of EXAMPLES");
  on_run(tr, invocation, [examples, spec, models_out, generated] {
    if (examples->empty() && !*generated) {
      std::cerr << "werkbank gestures train: give EXAMPLES or --generated\n";
      return 2;
    }
    return run_train(*examples, *spec, *models_out, *generated);
  });

  auto* ev = g->add_subcommand("eval", "Accuracy on test examples, next to the $1 recogniser");
  auto eo = std::make_shared<EvalOptions>();
  ev->add_option("--models", eo->models, "Trained model file");
  ev->add_option("--train", eo->train, "Train on these examples (with --spec)");
  ev->add_option("--test", eo->test, "Test examples")->required();
  ev->add_option("--spec", eo->spec, "Spec for --train (default data/gestures/one_hand.json)");
  ev->add_option("--train-subjects", eo->train_subjects, "Only these subjects (a,b,…) of --train");
  ev->add_option("--test-subjects", eo->test_subjects, "Only these subjects of --test");
  ev->add_option("--train-split", eo->train_split, "Only examples with this \"split\" value");
  ev->add_option("--test-split", eo->test_split, "Only examples with this \"split\" value");
  ev->add_option("--samples", eo->samples, "Override N");
  on_run(ev, invocation, [eo] { return run_eval(*eo); });

  auto* rc = g->add_subcommand("recognize", "Continuous recognition of a hands stream");
  auto rmodels = std::make_shared<std::string>();
  auto input = std::make_shared<std::string>();
  rc->add_option("--models", *rmodels, "Trained two-hand model file")->required();
  rc->add_option("OBS", *input, "Observation stream (JSON Lines with stream \"hands\")")
      ->required();
  on_run(rc, invocation, [rmodels, input] { return run_recognize(*rmodels, *input); });

  auto* act = eval_group(root)->add_subcommand(
      "activities", "Table 5.1 on generated persons: child/parent models and Put/Screw");
  auto ao = std::make_shared<ActivityEvalOptions>();
  act->add_option("--persons", ao->persons, "Test persons (never used in training)");
  act->add_option("--sequences", ao->sequences, "Sequences per test person");
  act->add_option("--train-persons", ao->train_persons, "Training persons");
  act->add_option("--train-sequences", ao->train_sequences, "Sequences per training person");
  act->add_option("--samples", ao->samples, "Override N");
  act->add_option("--spec", ao->spec, "Model spec (default data/gestures/construction.json)");
  on_run(act, invocation, [ao] { return run_eval_activities(*ao); });
}

TrackerRegion to_tracker(const sim::SimRegion& s) {
  TrackerRegion t;
  t.cx = s.cx;
  t.cy = s.cy;
  t.area = static_cast<double>(s.pixels.size());
  t.x = s.x;
  t.y = s.y;
  t.width = s.width;
  t.height = s.height;
  t.is_face = s.is_face && s.sources == 4;
  t.pixels = s.pixels;
  return t;
}

int demo_gestures(DemoContext& context) {
  auto& out = context.out;
  auto spec = load_spec("");
  if (!spec) {
    out << spec.error().message << "\n";
    return 1;
  }
  auto models = train_construction_models(*spec, {});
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
  ActivityRecogniser rec(*models);
  std::vector<ActivityEvent> events;
  out << "   t/s   left hand (x, y)   right hand (x, y)\n";
  for (int f = 0; f < seq.frames(); ++f) {
    std::vector<TrackerRegion> rs;
    for (const auto& r : regions[f]) rs.push_back(to_tracker(r));
    const auto h = tracker.step(rs);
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
