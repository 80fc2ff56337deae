// Unified context areas on generated sequences (area_evaluation.hpp).
#include "werkbank/eval/area_evaluation.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

namespace {

// Which child models (and context segments) hold the samples' weight: the heaviest first.
std::string describe_miss(int person, double t, const sim::ActionTruth& truth,
                          std::array<double, 2> at,
                          const std::vector<const HandActionRecogniser*>& hands) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << "person " << person << " t=" << t << " s "
    << truth.type << " " << truth.object << std::setprecision(0) << " at (" << at[0] << "," << at[1]
    << ")";
  for (const auto* hand : hands) {
    if (truth.hand && hand->hand() != *truth.hand) continue;
    const auto position = hand->position();
    o << ", hand (" << position[0] << "," << position[1] << "):";
    std::map<std::string, double> weight;
    const auto& samples = hand->filter().samples();
    const auto& weights = hand->filter().weights();
    for (size_t i = 0; i < samples.size() && i < weights.size(); ++i) {
      const auto& child = hand->domain().children[static_cast<size_t>(samples[i].child)];
      std::string name = child.name;
      if (!child.context.empty()) {
        name += '/';
        name += std::to_string(hand->context_segment(samples[i]));
      }
      weight[name] += weights[i];
    }
    std::vector<std::pair<double, std::string>> order;
    for (const auto& [name, w] : weight) order.push_back({w, name});
    std::sort(order.rbegin(), order.rend());
    for (size_t k = 0; k < order.size() && k < 3; ++k)
      o << " " << order[k].second << " " << std::setprecision(2) << order[k].first;
  }
  return o.str();
}

}  // namespace

std::vector<AreaRow> evaluate_areas(const ActionDomain& domain_in,
                                    const GestureModelSet& trajectories,
                                    const AreaEvaluationOptions& o) {
  ActionDomain domain = domain_in;
  if (o.samples > 0) domain.samples = o.samples;
  std::vector<AreaRow> rows;
  for (double w : o.min_weights) {
    AreaRow row;
    row.min_weight = w;
    rows.push_back(row);
  }
  std::vector<std::vector<double>> shares(rows.size());
  auto created = ActionRecogniser::create(domain, trajectories);
  if (!created) return rows;
  ActionRecogniser recogniser = std::move(created).value();
  std::vector<const HandActionRecogniser*> hands;
  for (Hand h : {Hand::left, Hand::right})
    if (recogniser.has_hand(h)) hands.push_back(&recogniser.hand(h));
  const bool office = domain.generator == "office";
  for (int p = o.first_person; p < o.first_person + o.persons; ++p)
    for (int k = 0; k < (office ? 1 : o.sequences_per_person); ++k) {
      sim::ActivitySequence seq;
      sim::ActionScene scene;
      if (office) {
        auto s = office_sequence(p, k, o.seed, o.repetitions);
        seq = std::move(s.motion);
        scene = std::move(s.scene);
      } else {
        seq = sim::generate_construction_sequence(sim::SimPerson::random(p, o.seed),
                                                  o.seed * 100 + static_cast<std::uint64_t>(k));
        scene = sim::generate_action_scene(seq, {}, o.seed * 100 + static_cast<std::uint64_t>(k));
      }
      // The frame each manipulated object is reached: the end of its action's first child.
      std::vector<std::pair<int, const sim::ActionTruth*>> reached;
      for (const auto& t : scene.truth) {
        if (t.object.empty() || (t.action != "pick" && t.action != "touch")) continue;
        const auto& act = seq.activities[static_cast<size_t>(t.activity)];
        reached.push_back({seq.segments[static_cast<size_t>(act.segments.front())].end - 1, &t});
      }
      recogniser.reset();
      for (int f = 0; f < seq.frames(); ++f) {
        recogniser.step(seq.left[static_cast<size_t>(f)], seq.right[static_cast<size_t>(f)],
                        scene.frames[static_cast<size_t>(f)], f / seq.frame_rate);
        for (size_t r = 0; r < rows.size(); ++r) {
          const auto areas = unify_context_areas(hands, domain.classifiers, rows[r].min_weight);
          shares[r].push_back(image_share(areas.objects, o.width, o.height));
          for (const auto& [frame, truth] : reached) {
            if (frame != f) continue;
            std::array<double, 2> at{0, 0};
            for (const auto& part : scene.parts)
              if (part.id == truth->object) at = {part.position.x, part.position.y};
            if (truth->position) at = *truth->position;
            ++rows[r].manipulated;
            auto& t = rows[r].by_type[truth->type];
            ++t.first;
            if (areas.contains(truth->type, at)) {
              ++rows[r].inside;
              ++t.second;
            } else {
              rows[r].misses.push_back(describe_miss(p, f / seq.frame_rate, *truth, at, hands));
            }
          }
        }
      }
    }
  for (size_t r = 0; r < rows.size(); ++r) {
    auto& s = shares[r];
    rows[r].frames = static_cast<int>(s.size());
    if (s.empty()) continue;
    double sum = 0;
    for (double x : s) sum += x;
    rows[r].mean_share = sum / static_cast<double>(s.size());
    std::sort(s.begin(), s.end());
    rows[r].p95_share = s[std::min(s.size() - 1, static_cast<size_t>(0.95 * s.size()))];
  }
  return rows;
}

std::string format_area_rows(const std::vector<AreaRow>& rows, bool misses) {
  std::ostringstream o;
  o << "min_weight  frames  image share mean %  95th pct %  reached objects  inside %\n";
  for (const auto& r : rows)
    o << std::fixed << std::setprecision(3) << std::setw(10) << r.min_weight << std::setw(8)
      << r.frames << std::setprecision(1) << std::setw(21) << 100 * r.mean_share << std::setw(12)
      << 100 * r.p95_share << std::setw(17) << r.manipulated << std::setw(10) << 100 * r.recall()
      << "\n";
  if (!rows.empty()) {
    o << "inside per type at min_weight " << rows.front().min_weight << ":";
    for (const auto& [type, n] : rows.front().by_type)
      o << " " << type << " " << n.second << "/" << n.first;
    o << "\n";
    if (misses)
      for (const auto& m : rows.front().misses) o << "  outside: " << m << "\n";
  }
  return o.str();
}

}  // namespace werkbank::eval
