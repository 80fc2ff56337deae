// The demo sections of action recognition with object context (action_demos.hpp).
#include "werkbank/eval/action_demos.hpp"

#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/eval/action_tables.hpp"
#include "werkbank/eval/area_evaluation.hpp"
#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

GeneratedActions generate_actions(const ActionSequenceChoice& a) {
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

Result<int> write_training_streams(const ActionDomain& domain, const ActivityTrainingOptions& train,
                                   const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  int files = 0;
  for (const auto& g : generated_training(train)) {
    auto text = labelled_stream_text(g.sequence, g.scene, domain);
    if (!text) return text.error();
    std::ostringstream name;
    name << "p" << g.person << "-s" << g.index << ".jsonl";
    const auto path = dir / name.str();
    std::ofstream file(path);
    if (!file || !(file << *text)) return Error{"cannot write " + path.string()};
    ++files;
  }
  return files;
}

Result<std::string> generated_actions_text(const GeneratedActions& generated,
                                           const ActionDomain* labelled) {
  const auto& [seq, scene] = generated;
  if (labelled) return labelled_stream_text(seq, scene, *labelled);
  std::ostringstream o;
  for (int f = 0; f < seq.frames(); ++f) {
    const double t = f / seq.frame_rate;
    o << reasoning::to_json_line(t, scene.frames[static_cast<size_t>(f)]) << "\n";
    o << reasoning::to_json_line(t,
                                 std::vector<reasoning::HandObservation>{
                                     {Hand::left, {seq.left[f][0], seq.left[f][1]}},
                                     {Hand::right, {seq.right[f][0], seq.right[f][1]}}})
      << "\n";
  }
  return o.str();
}

std::string truth_lines(const GeneratedActions& generated, bool office) {
  std::string lines;
  for (const auto& t : generated.scene.truth) {
    lines += "truth: ";
    if (office)
      lines += generated.sequence.activities[static_cast<size_t>(t.activity)].parent + ": ";
    lines += truth_text(t) + "\n";
  }
  return lines;
}

namespace {

// The recogniser of `domain` on trajectory models trained now (the office's training set for
// the office).
Result<ActionRecogniser> demo_recogniser(const ActionDomain& domain,
                                         const ActivityTrainingOptions& train) {
  auto models = trajectory_models(domain, "", train, [](const std::string&) {});
  if (!models) return models.error();
  return ActionRecogniser::create(domain, *models);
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

}  // namespace

// The demo: a validation person's generated sequence through both hands' recognisers, the
// events with the object probabilities of Eq. 6.9 and the hand contents after each, then the
// truth. Person 202's sequence 1 is the first sequence of the validation persons 201-203 whose
// truth picks a red bolt (chosen on the truth, not on what the recogniser makes of it).
int actions_demo(std::ostream& out) {
  auto domain = load_action_domain("construction");
  if (!domain) {
    out << domain.error().message << "\n";
    return 1;
  }
  const ActivityTrainingOptions train;
  auto created = demo_recogniser(*domain, train);
  if (!created) {
    out << created.error().message << "\n";
    return 1;
  }
  ActionRecogniser recogniser = std::move(created).value();
  ActionSequenceChoice which;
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
int office_demo(std::ostream& out, const std::filesystem::path& picture) {
  auto domain = load_action_domain("office");
  if (!domain) {
    out << domain.error().message << "\n";
    return 1;
  }
  const OfficeTrainingOptions train;  // what trajectory_models trains an office domain on
  auto created = demo_recogniser(*domain, {});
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

}  // namespace werkbank::eval
