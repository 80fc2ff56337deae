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

#include "registry.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/eval/area_evaluation.hpp"
#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/eval/real_actions.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/sim/action_scene.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::perception;
using namespace werkbank::eval;

// Prints `who` and the error of a failed result; true when it failed.
template <typename T>
bool failed(const Result<T>& result, const char* who) {
  if (result) return false;
  std::cerr << who << result.error().message << "\n";
  return true;
}

// The trained one-hand trajectory models: --models FILE, or trained now on generated persons.
Result<GestureModelSet> trajectories(const ActionDomain& domain, const std::string& models,
                                     const ActivityTrainingOptions& train, const char* who) {
  if (!models.empty()) {
    auto m = GestureModelSet::load_file(models);
    if (m && !m->trained())
      return Error{models + " is not trained (werkbank actions train --generated --out FILE)"};
    return m;
  }
  auto spec = GestureModelSet::load_file(domain.trajectories_file);
  if (!spec) return spec;
  if (domain.generator == "office") {
    const OfficeTrainingOptions office;
    std::cerr << who << "training " << spec->name << " on " << office.persons
              << " generated office persons x " << office.repetitions
              << " repetitions of each action (give --models to use a trained file)\n";
    return train_office_trajectories(*spec, office);
  }
  std::cerr << who << "training " << spec->name << " on " << train.persons
            << " generated persons x " << train.sequences_per_person
            << " sequences (give --models to use a trained file)\n";
  return train_hand_trajectories(*spec, train);
}

// One line per frame and hand (--trace): the GHC and, per child model, its samples, their
// weight share and its end probability (Eq. 5.10), for looking into single sequences.
void write_trace(std::ostream& out, const ActionRecogniser& recogniser, double t) {
  static constexpr const char* kStates[] = {"empty", "holding", "unknown"};
  for (Hand h : {Hand::left, Hand::right}) {
    if (!recogniser.has_hand(h)) continue;  // a one-handed domain (office)
    const auto& hand = recogniser.hand(h);
    const auto& filter = hand.filter();
    const auto& children = filter.models().children;
    std::vector<int> count(children.size(), 0), bound(children.size(), 0);
    std::vector<double> share(children.size(), 0.0);
    for (size_t i = 0; i < filter.samples().size(); ++i) {
      const auto c = static_cast<size_t>(filter.samples()[i].child);
      ++count[c];
      share[c] += filter.weights()[i];
      bound[c] += filter.samples()[i].psi.object != 0;
    }
    nlohmann::ordered_json j;
    j["t"] = std::round(t * 1000) / 1000;
    j["hand"] = std::string(reasoning::to_string(h));
    j["ghc"] = kStates[static_cast<int>(hand.contents().state)];
    j["direction"] = std::round(hand.direction());
    auto& list = j["children"] = nlohmann::ordered_json::array();
    for (size_t c = 0; c < children.size(); ++c)
      list.push_back({{"name", children[c].name},
                      {"n", count[c]},
                      {"bound", bound[c]},
                      {"w", std::round(share[c] * 1000) / 1000},
                      {"end", std::round(filter.child_end_probabilities()[c] * 1000) / 1000}});
    out << j.dump() << "\n";
  }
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

struct Frame {
  double t;
  std::array<double, 2> left, right;
  const std::vector<reasoning::SceneObject>& objects;
};
// Calls `each` for every hands line once both hands were seen (a one-handed domain, office:
// only its hand), with the latest objects.
template <typename Each>
void for_each_frame(const ActionDomain& domain,
                    const std::vector<reasoning::Observation>& observations, Each each) {
  std::vector<reasoning::SceneObject> objects;
  std::optional<std::array<double, 2>> left, right;
  for (const auto& obs : observations) {
    if (obs.stream == reasoning::StreamKind::objects) {
      objects = obs.objects;
      continue;
    }
    for (const auto& h : obs.hands)
      (h.hand == Hand::left ? left : right) = std::array<double, 2>{h.position.x, h.position.y};
    if (!domain.hands[0] && right && !left) left = right;
    if (!domain.hands[1] && left && !right) right = left;
    if (!left || !right) continue;
    each(Frame{obs.t, *left, *right, objects});
  }
}

// What `actions recognize` and `actions areas` start from: the domain, its recogniser and the
// streams; nullopt after an error message on standard error.
struct StreamRun {
  ActionDomain domain;
  std::optional<ActionRecogniser> recogniser;
  std::vector<reasoning::Observation> observations;
  std::optional<core::Output> out;
};
std::optional<StreamRun> open_run(const std::string& domain_name, const std::string& models_file,
                                  const std::vector<std::string>& inputs,
                                  const std::string& out_file, const char* who) {
  auto domain = load_action_domain(domain_name);
  if (!domain) {
    std::cerr << who << domain.error().message << "\n";
    return std::nullopt;
  }
  auto models = trajectories(*domain, models_file, {}, who);
  if (!models) {
    std::cerr << who << models.error().message << "\n";
    return std::nullopt;
  }
  auto created = ActionRecogniser::create(*domain, *models);
  if (!created) {
    std::cerr << who << created.error().message << "\n";
    return std::nullopt;
  }
  auto read = read_streams(inputs);
  if (!read) {
    std::cerr << who << read.error().message << "\n";
    return std::nullopt;
  }
  auto out = core::Output::open(out_file);
  if (!out) {
    std::cerr << who << out.error().message << "\n";
    return std::nullopt;
  }
  StreamRun run{std::move(domain).value(), std::move(created).value(), std::move(read).value(),
                std::move(out).value()};
  return run;
}

struct RecognizeArgs {
  std::string domain = "construction", models, out, trace;
  std::vector<std::string> inputs;
};

// Reads hands and objects streams (one file or several, `-` for standard input), merged by
// time, and writes one event line per recognised action.
int run_recognize(const RecognizeArgs& a) {
  const char* who = "werkbank actions recognize: ";
  auto run = open_run(a.domain, a.models, a.inputs, a.out, who);
  if (!run) return 1;
  const ActionDomain* domain = &run->domain;
  ActionRecogniser& recogniser = *run->recogniser;
  const auto& observations = run->observations;
  std::ostream& o = run->out->stream();
  int actions = 0;
  std::ofstream trace;
  if (!a.trace.empty()) {
    trace.open(a.trace);
    if (!trace) {
      std::cerr << who << "cannot write " << a.trace << "\n";
      return 1;
    }
  }
  for_each_frame(*domain, observations, [&](const Frame& f) {
    for (const auto& e : recogniser.step(f.left, f.right, f.objects, f.t)) {
      o << to_json_line(e) << "\n";
      ++actions;
    }
    if (trace.is_open()) write_trace(trace, recogniser, f.t);
  });
  o.flush();
  std::cerr << who << actions << " actions from " << observations.size() << " lines\n";
  return 0;
}

struct AreasArgs {
  std::string domain = "office", models, out, svg;
  double min_weight = -1;  // < 0: the domain's
  double at = -1;          // the picture's time (s); < 0: the frame with the heaviest areas
  std::vector<std::string> inputs;
};

// The unified context areas per frame (p. 117) as an `areas` stream, and as a picture.
int run_areas(const AreasArgs& a) {
  const char* who = "werkbank actions areas: ";
  auto run = open_run(a.domain, a.models, a.inputs, a.out, who);
  if (!run) return 1;
  const ActionDomain* domain = &run->domain;
  ActionRecogniser& recogniser = *run->recogniser;
  const auto& read = run->observations;
  auto& out = *run->out;
  std::vector<const HandActionRecogniser*> hands;
  for (Hand h : {Hand::left, Hand::right})
    if (recogniser.has_hand(h)) hands.push_back(&recogniser.hand(h));
  const double min_weight = a.min_weight >= 0 ? a.min_weight : domain->area_min_weight;
  struct Picture {
    double t = -1, weight = -1;
    UnifiedAreas areas;
    std::vector<reasoning::SceneObject> objects;
    std::vector<std::array<double, 2>> hands;
  } picture;
  int frames = 0;
  for_each_frame(*domain, read, [&](const Frame& f) {
    recogniser.step(f.left, f.right, f.objects, f.t);
    const auto areas = unify_context_areas(hands, domain->classifiers, min_weight);
    out.stream() << to_json_line(f.t, areas) << "\n";
    ++frames;
    double weight = 0;
    for (const auto& u : areas.objects) weight += u.weight;
    const bool take = a.at >= 0 ? picture.t < 0 && f.t >= a.at - 1e-9 : weight > picture.weight;
    if (take) {
      std::vector<std::array<double, 2>> at;
      for (const auto* h : hands) at.push_back(h->position());
      picture = {f.t, weight, areas, f.objects, at};
    }
  });
  out.stream().flush();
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

// The trajectory models and Put/Screw from labelled example streams (p. 100).
Result<GestureModelSet> train_on_examples(const ActionDomain& domain,
                                          const std::vector<std::string>& files, const char* who) {
  auto spec = GestureModelSet::load_file(domain.trajectories_file);
  if (!spec) return spec;
  std::vector<LabelledStream> streams;
  size_t children = 0, connects = 0;
  for (const auto& file : files) {
    auto in = core::Input::open(file);
    if (!in) return in.error();
    auto stream = read_labelled_stream(in.value().stream(), in.value().name(), domain);
    if (!stream) return stream.error();
    children += stream->children.size();
    for (const auto& p : stream->parents) connects += !p.connect.empty();
    streams.push_back(std::move(stream).value());
  }
  std::cerr << who << "training " << spec->name << " on " << children << " child segments and "
            << connects << " Connects of " << files.size() << " labelled streams\n";
  return train_from_labelled(*spec, domain, streams);
}

int run_train(const TrainArgs& a) {
  const char* who = "werkbank actions train: ";
  if (a.generated == !a.examples.empty()) {
    std::cerr << who << "give either --generated or --examples FILE...\n";
    return 1;
  }
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  auto models = a.generated ? trajectories(*domain, "", a.train, who)
                            : train_on_examples(*domain, a.examples, who);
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

struct GenerateArgs {
  std::string domain = "construction";
  int repetitions = 10;  // office: of each action
  int person = 101;
  std::uint64_t seed = 2;
  int sequence = 0;
  std::string out;
  bool labelled = false;  // also the label lines (perception/action_examples.hpp)
  std::string training;   // write the training set of --generated here, one file per sequence
  ActivityTrainingOptions train;
};

// A generated test sequence and its symbolic scene, seeded as `werkbank eval actions` seeds
// its test sequences.
struct GeneratedActions {
  sim::ActivitySequence sequence;
  sim::ActionScene scene;
};
GeneratedActions generate_actions(const GenerateArgs& a) {
  if (a.domain == "office") {
    auto office = office_sequence(a.person, a.sequence, a.seed, a.repetitions);
    return {std::move(office.motion), std::move(office.scene)};
  }
  const auto person = sim::SimPerson::random(a.person, a.seed);
  const auto seed = a.seed * 100 + static_cast<std::uint64_t>(a.sequence);
  auto seq = sim::generate_construction_sequence(person, seed);
  auto scene = sim::generate_action_scene(seq, {}, seed);
  return {std::move(seq), std::move(scene)};
}

std::string truth_text(const sim::ActionTruth& t) {
  std::string s = t.action;
  if (t.action == "touch" || t.colour.empty()) {
    if (t.hand) (s += " ") += reasoning::to_string(*t.hand);
    if (!t.object.empty()) s += " " + t.object + " (" + t.type + ")";
    return s;
  }
  if (t.hand) (s += " ") += reasoning::to_string(*t.hand);
  if (!t.object.empty()) s += " " + t.object + " (" + t.colour + " " + t.type + ")";
  return s;
}

// The training sequences of `actions train --generated` as labelled streams, DIR/pP-sK.jsonl.
int write_training_set(const GenerateArgs& a) {
  const char* who = "werkbank actions generate: ";
  auto domain = load_action_domain(a.domain);
  if (failed(domain, who)) return 1;
  std::error_code ec;
  std::filesystem::create_directories(a.training, ec);
  int files = 0;
  for (const auto& g : generated_training(a.train)) {
    auto text = labelled_stream_text(g.sequence, g.scene, *domain);
    if (failed(text, who)) return 1;
    const auto path = std::filesystem::path(a.training) /
                      ("p" + std::to_string(g.person) + "-s" + std::to_string(g.index) + ".jsonl");
    std::ofstream file(path);
    if (!file || !(file << *text)) {
      std::cerr << who << "cannot write " << path.string() << "\n";
      return 1;
    }
    ++files;
  }
  std::cerr << who << files << " labelled training streams (persons " << a.train.first_person << "-"
            << a.train.first_person + a.train.persons - 1 << ", seed " << a.train.seed << ") -> "
            << a.training << "\n";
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
  const auto [seq, scene] = generate_actions(a);
  auto out = core::Output::open(a.out);
  if (failed(out, who)) return 1;
  std::ostream& o = out.value().stream();
  if (a.labelled) {
    auto domain = load_action_domain(a.domain);
    if (failed(domain, who)) return 1;
    auto text = labelled_stream_text(seq, scene, *domain);
    if (failed(text, who)) return 1;
    o << *text;
  } else {
    for (int f = 0; f < seq.frames(); ++f) {
      const double t = f / seq.frame_rate;
      o << reasoning::to_json_line(t, scene.frames[static_cast<size_t>(f)]) << "\n";
      o << reasoning::to_json_line(t,
                                   std::vector<reasoning::HandObservation>{
                                       {Hand::left, {seq.left[f][0], seq.left[f][1]}},
                                       {Hand::right, {seq.right[f][0], seq.right[f][1]}}})
        << "\n";
    }
  }
  o.flush();
  for (const auto& t : scene.truth) {
    std::cerr << "truth: ";
    if (a.domain == "office")
      std::cerr << seq.activities[static_cast<size_t>(t.activity)].parent << ": ";
    std::cerr << truth_text(t) << "\n";
  }
  return 0;
}

struct EvalArgs {
  std::string domain = "construction", models;
  ActivityTrainingOptions train;
  ActionEvaluationOptions evaluation;
  bool sweep = false;
  bool no_activities = false;
  int repetitions = 0;         // office: of each action per person (0: 10)
  bool misses = false;         // office: list the actions not recognised
  std::string something_else;  // the real clips' folder: evaluate on them instead
  std::string write_streams;   // with something_else: write each clip's streams here
  bool json = false;
};

// The F factors of `eval actions --sweep` (p. 115: their range must be found empirically):
// F_necessary over these values, F_missing mirrored.
constexpr double kSweptNecessary[] = {1.00, 1.02, 1.05, 1.10, 1.30, 2.0};
ContextFactors swept_factors(ContextFactors factors, double necessary) {
  factors.necessary = necessary;
  factors.missing = 2.0 - necessary > 0.05 ? 2.0 - necessary : 1.0 / necessary;
  return factors;
}

// The recogniser on the real hands and objects of the Something-Else clips (real_actions.hpp).
int run_eval_real(const ActionDomain& domain, const EvalArgs& a) {
  const char* who = "werkbank eval actions: ";
  const std::filesystem::path dir = a.something_else;
  if (!std::filesystem::exists(dir / "annotations.json")) {
    std::cerr << who << "skipped: no Something-Else clips in " << dir.string()
              << " (annotations.json is missing; see ../shared/data/README.md)\n";
    return 0;
  }
  auto clips = load_something_else(dir);
  if (failed(clips, who)) return 1;
  auto models = trajectories(domain, a.models, a.train, who);
  if (failed(models, who)) return 1;
  RealActionOptions options;
  options.samples = a.evaluation.samples;
  options.progress = [who](const std::string& line) { std::cerr << who << line << "\n"; };
  if (!a.write_streams.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.write_streams, ec);
    for (const auto& clip : *clips) {
      auto streams = clip_streams(clip, options);
      if (!streams) continue;
      const auto path = std::filesystem::path(a.write_streams) / (clip.name + ".jsonl");
      std::ofstream file(path);
      if (!file || !(file << to_json_lines(*streams))) {
        std::cerr << who << "cannot write " << path.string() << "\n";
        return 1;
      }
    }
  }
  const auto report = evaluate_real_actions(*clips, domain, *models, options);
  std::cout << (a.json ? real_action_report_json(report) + "\n"
                       : format_real_action_report(report));
  return 0;
}

// Table 6.3: the office domain on generated test persons (the same recogniser as baufix).
int run_eval_office(const ActionDomain& domain, const EvalArgs& a) {
  const char* who = "werkbank eval actions: ";
  auto models = trajectories(domain, a.models, a.train, who);
  if (!models) {
    std::cerr << who << models.error().message << "\n";
    return 1;
  }
  OfficeEvaluationOptions o;
  o.first_person = a.evaluation.first_person;
  o.persons = a.evaluation.persons;
  o.samples = a.evaluation.samples;
  if (a.repetitions > 0) o.repetitions = a.repetitions;
  const OfficeTrainingOptions train;
  std::cout << "trained on " << train.persons << " generated office persons (persons "
            << train.first_person << "-" << train.first_person + train.persons - 1 << ") x "
            << train.repetitions << " repetitions; tested on persons " << o.first_person << "-"
            << o.first_person + o.persons - 1 << "\n";
  if (!a.sweep) {
    const auto report = evaluate_office(domain, *models, o);
    std::cout << format_office_report(report, o.samples > 0 ? o.samples : domain.samples, a.misses);
    return 0;
  }
  std::cout << "F_necessary  F_missing  recognised %  object right  events matching no action\n";
  for (double f : kSweptNecessary) {
    ActionDomain swept = domain;
    swept.factors = swept_factors(domain.factors, f);
    const auto r = evaluate_office(swept, *models, o);
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << std::setw(11) << f << std::setw(11)
         << swept.factors.missing << std::setprecision(1) << std::setw(14)
         << (r.total() ? 100.0 * r.recognised() / r.total() : 0.0) << std::setw(8)
         << r.object_right() << " of " << r.recognised() << std::setw(27) << r.false_events << "\n";
    std::cout << line.str() << std::flush;
  }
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
  if (!domain) {
    std::cerr << who << domain.error().message << "\n";
    return 1;
  }
  auto models = trajectories(*domain, a.models, {}, who);
  if (!models) {
    std::cerr << who << models.error().message << "\n";
    return 1;
  }
  const auto& o = a.options;
  std::cout << "Unified context areas (" << domain->name << ", " << o.width << " x " << o.height
            << " px), persons " << o.first_person << "-" << o.first_person + o.persons - 1
            << "; the domain's area_min_weight is " << domain->area_min_weight << "\n"
            << format_area_rows(evaluate_areas(*domain, *models, o), a.misses);
  return 0;
}

int run_eval(EvalArgs a) {
  const char* who = "werkbank eval actions: ";
  auto domain = load_action_domain(a.domain);
  if (!domain) {
    std::cerr << who << domain.error().message << "\n";
    return 1;
  }
  if (domain->generator == "office") return run_eval_office(*domain, a);
  if (!a.something_else.empty()) return run_eval_real(*domain, a);
  a.evaluation.compare_activities = !a.no_activities && !a.sweep;
  // The Ch. 5 recogniser's domain: the same name (or the folder of the actions file).
  Domain activity_domain;
  if (a.evaluation.compare_activities) {
    auto loaded = load_domain(std::filesystem::is_regular_file(a.domain)
                                  ? std::filesystem::path(a.domain).parent_path().string()
                                  : a.domain);
    if (!loaded) {
      std::cerr << who << loaded.error().message << "\n";
      return 1;
    }
    activity_domain = std::move(loaded).value();
  }
  auto models = trajectories(*domain, a.models, a.train, who);
  if (!models) {
    std::cerr << who << models.error().message << "\n";
    return 1;
  }
  GestureModelSet activity_models;
  if (a.evaluation.compare_activities) {
    auto spec = GestureModelSet::load_file(activity_domain.models_file);
    if (!spec) {
      std::cerr << who << spec.error().message << "\n";
      return 1;
    }
    auto trained = train_construction_models(*spec, activity_domain, a.train);
    if (!trained) {
      std::cerr << who << trained.error().message << "\n";
      return 1;
    }
    activity_models = std::move(trained).value();
  }
  const int samples = a.evaluation.samples > 0 ? a.evaluation.samples : domain->samples;
  std::cout << "trained on " << a.train.persons << " generated persons x "
            << a.train.sequences_per_person << " sequences (persons " << a.train.first_person << "-"
            << a.train.first_person + a.train.persons - 1 << "); tested on persons "
            << a.evaluation.first_person << "-"
            << a.evaluation.first_person + a.evaluation.persons - 1 << "\n";
  if (!a.sweep) {
    const auto report =
        evaluate_actions(*domain, *models, activity_models, activity_domain, a.evaluation);
    std::cout << format_action_report(report, a.evaluation.factors.value_or(domain->factors),
                                      samples);
    return 0;
  }
  std::cout << "F_necessary  F_missing  parents %  Pick/Place %  object %  baseline %  "
               "distinct bound objects\n";
  for (double f : kSweptNecessary) {
    const ContextFactors factors = swept_factors(domain->factors, f);
    a.evaluation.factors = factors;
    const auto r =
        evaluate_actions(*domain, *models, activity_models, activity_domain, a.evaluation);
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << std::setw(11) << f << std::setw(11)
         << factors.missing << std::setprecision(1) << std::setw(11) << 100 * r.parent_rate()
         << std::setw(14) << 100 * r.pick_place_rate() << std::setw(10)
         << (r.picks ? 100.0 * r.picks_object / r.picks : 0.0) << std::setw(12)
         << (r.picks ? 100.0 * r.baseline_object / r.picks : 0.0) << std::setprecision(2)
         << std::setw(24) << r.mean_distinct_objects << "\n";
    std::cout << line.str() << std::flush;
  }
  return 0;
}

std::string hand_contents_text(const HandContents& c) {
  switch (c.state) {
    case HoldingState::empty:
      return "empty";
    case HoldingState::unknown:
      return "unknown";
    case HoldingState::holding:
      return c.object;
  }
  return "?";
}

// The demo: a validation person's generated sequence through both hands' recognisers, the
// events with the object probabilities of Eq. 6.9 and the hand contents after each, then the
// truth. Person 202's sequence 1 is the first sequence of the validation persons 201-203 whose
// truth picks a red bolt (chosen on the truth, not on what the recogniser makes of it).
int demo_actions(DemoContext& context) {
  auto& out = context.out;
  auto domain = load_action_domain("construction");
  if (!domain) {
    out << domain.error().message << "\n";
    return 1;
  }
  const ActivityTrainingOptions train;
  auto spec = GestureModelSet::load_file(domain->trajectories_file);
  if (!spec) {
    out << spec.error().message << "\n";
    return 1;
  }
  auto models = train_hand_trajectories(*spec, train);
  if (!models) {
    out << models.error().message << "\n";
    return 1;
  }
  auto created = ActionRecogniser::create(*domain, *models);
  if (!created) {
    out << created.error().message << "\n";
    return 1;
  }
  ActionRecogniser recogniser = std::move(created).value();
  GenerateArgs which;
  which.person = 202;
  which.sequence = 1;
  const auto [seq, scene] = generate_actions(which);
  std::map<std::string, std::string> colour;
  for (const auto& p : scene.parts) colour[p.id] = p.colour;
  const auto named = [&](const std::string& id, const std::string& type) {
    const auto c = colour.find(id);
    return id + " " + (c == colour.end() || c->second.empty() ? "" : c->second + " ") + type;
  };
  out << "One-hand trajectory models trained on " << train.persons << " generated persons x "
      << train.sequences_per_person
      << " sequences; one recogniser per hand with N = " << domain->samples
      << " samples and F_necessary/optional/missing = " << domain->factors.necessary << "/"
      << domain->factors.optional << "/" << domain->factors.missing << " (Algorithm 1, p. 125).\n"
      << "Validation person " << which.person << ", sequence " << which.sequence << ": "
      << scene.parts.size()
      << " parts on the table, 2-4 of the picked type within reach; per frame 10 % missed, 5 % "
         "wrong type, +-2 px.\n\n"
      << "Recognised (P_O of Eq. 6.9: the summed weights of the samples bound to the object "
         "with phi > 0.9 phi_max, as shares):\n";
  for (int f = 0; f < seq.frames(); ++f) {
    const double t = f / seq.frame_rate;
    for (const auto& e :
         recogniser.step(seq.left[f], seq.right[f], scene.frames[static_cast<size_t>(f)], t)) {
      std::ostringstream line;
      line << "  t = " << std::fixed << std::setprecision(2) << std::setw(5) << e.t << " s  "
           << std::left << std::setw(8) << e.action << std::setw(6)
           << (e.hand ? reasoning::to_string(*e.hand) : "") << std::setw(22)
           << (e.action == "pick" ? named(e.object, e.type) : e.object) << std::right;
      if (e.action == "pick") {
        line << "P_O:";
        for (const auto& c : e.evidence)
          line << " " << c.object << " " << std::setprecision(2) << c.probability;
      }
      if (!e.connect.empty()) line << e.connect;
      std::string first = line.str();
      first.erase(first.find_last_not_of(' ') + 1);
      line.str(first);
      line.seekp(0, std::ios::end);
      line << "\n      hands now: left " << hand_contents_text(recogniser.contents(Hand::left))
           << ", right " << hand_contents_text(recogniser.contents(Hand::right));
      if (!e.reason.empty()) line << "  (" << e.reason << ")";
      out << line.str() << "\n";
    }
  }
  out << "\nTruth: ";
  for (const auto& t : scene.truth) out << truth_text(t) << "; ";
  out << "\n(Table 6.2 over 36 sequences: werkbank eval actions --domain construction.)\n";
  return 0;
}

// The office demo: validation person 201 does each office action once (chosen before the
// run, not by its result); the right hand's recogniser prints each recognised action with its
// object and the unified context areas of that frame, then the truth, and draws the frame
// whose areas weigh most as an SVG picture next to the demo database.
int demo_office(DemoContext& context) {
  auto& out = context.out;
  auto domain = load_action_domain("office");
  if (!domain) {
    out << domain.error().message << "\n";
    return 1;
  }
  auto spec = GestureModelSet::load_file(domain->trajectories_file);
  if (!spec) {
    out << spec.error().message << "\n";
    return 1;
  }
  const OfficeTrainingOptions train;
  auto models = train_office_trajectories(*spec, train);
  if (!models) {
    out << models.error().message << "\n";
    return 1;
  }
  auto created = ActionRecogniser::create(*domain, *models);
  if (!created) {
    out << created.error().message << "\n";
    return 1;
  }
  ActionRecogniser recogniser = std::move(created).value();
  const auto seq = office_sequence(201, 0, 2, 1);
  out << "Right-hand trajectory models trained on " << train.persons
      << " generated office persons x " << train.repetitions
      << " repetitions; N = " << domain->samples
      << ". Validation person 201 does each of the 7 actions once (" << seq.motion.frames()
      << " frames); unified areas without pieces lighter than " << domain->area_min_weight
      << ".\n\n";
  const std::vector<const HandActionRecogniser*> hands{&recogniser.hand(Hand::right)};
  struct Best {
    double t = -1, weight = -1;
    UnifiedAreas areas;
    std::vector<reasoning::SceneObject> objects;
    std::array<double, 2> hand{0, 0};
  } best;
  for (int f = 0; f < seq.motion.frames(); ++f) {
    const double t = f / seq.motion.frame_rate;
    const auto& objects = seq.scene.frames[static_cast<size_t>(f)];
    const auto events = recogniser.step(seq.motion.left[static_cast<size_t>(f)],
                                        seq.motion.right[static_cast<size_t>(f)], objects, t);
    const auto areas = unify_context_areas(hands, domain->classifiers, domain->area_min_weight);
    double weight = 0;
    for (const auto& a : areas.objects) weight += a.weight;
    if (weight > best.weight) best = {t, weight, areas, objects, hands[0]->position()};
    for (const auto& e : events) {
      std::ostringstream line;
      line << "  t = " << std::fixed << std::setprecision(2) << std::setw(5) << e.t << " s  "
           << std::left << std::setw(17) << e.name << std::setw(6) << e.action << std::right
           << (e.object.empty() ? "-" : e.object + " " + e.type) << "  p = " << e.p;
      out << line.str() << "\n";
    }
    if (f % 100 == 50) {
      std::ostringstream line;
      line << "  t = " << std::fixed << std::setprecision(2) << std::setw(5) << t
           << " s  unified areas:";
      for (const auto& a : areas.objects)
        line << " " << a.name << " " << a.weight << " (" << a.pieces.size() << ")";
      if (areas.objects.empty())
        line << " none (no context area holds the minimum weight)";
      else
        line << std::setprecision(1) << ", " << 100 * image_share(areas.objects, 192, 144)
             << " % of the image";
      out << line.str() << "\n";
    }
  }
  out << "\nTruth:";
  for (size_t a = 0; a < seq.scene.truth.size(); ++a)
    out << (a ? "; " : " ") << seq.motion.activities[a].parent << " " << seq.scene.truth[a].object;
  out << "\n";
  // Beside the demo database; without one (an in-memory demo) in the temporary directory.
  const auto picture = (context.database.empty() ? std::filesystem::temp_directory_path()
                                                 : context.database.parent_path()) /
                       "office-areas.svg";
  std::ostringstream title;
  title << "office, t = " << std::fixed << std::setprecision(2) << best.t
        << " s: unified context areas";
  std::ofstream file(picture);
  if (file << areas_svg(best.areas, best.objects, std::span(&best.hand, 1), 192, 144, title.str()))
    out << "Picture of the areas at t = " << std::fixed << std::setprecision(2) << best.t
        << " s: " << picture.string() << "\n";
  out << "(Table 6.3 over 6 test persons: werkbank eval actions --domain office; the areas: "
         "werkbank eval areas --domain office.)\n";
  return 0;
}

void add_training_options(CLI::App* cmd, ActivityTrainingOptions& t) {
  cmd->add_option("--train-persons", t.persons, "Training persons (default 5)");
  cmd->add_option("--train-sequences", t.sequences_per_person,
                  "Sequences per training person (default 12)");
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
  tr->add_option("--examples", ta->examples,
                 "Train from labelled example streams: hands lines plus label lines "
                 "{\"t\":S,\"stream\":\"label\",\"end\":E,\"hand\":\"left|right|both\","
                 "\"child\":C,\"parent\":P} (README; werkbank actions generate --labelled)");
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

  auto* ev = eval_group(root)->add_subcommand(
      "actions",
      "Table 6.2 on generated sequences with object context, beside "
      "the Ch. 5 recogniser and a nearest-object baseline");
  auto ea = std::make_shared<EvalArgs>();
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

const CommandRegistration registration{36, &setup};
const DemoRegistration demo{
    75, "Action recognition with object context (Pick(X), Place(X), Connect)", &demo_actions};
const DemoRegistration office_demo{
    76, "Recognising office actions with object context and unified context areas (thesis 6.6-6.7)",
    &demo_office};

}  // namespace
}  // namespace werkbank::app
