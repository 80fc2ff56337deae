// Voting and the geometry rules of thesis p. 38 (object_rules.hpp).
#include "werkbank/perception/objects/object_rules.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "werkbank/perception/objects/object_recogniser.hpp"

namespace werkbank::perception {

VoteSums vote_sums(const ObjectHypothesis& h, const std::vector<std::string>& forbidden) {
  VoteSums out;
  for (const auto& evidence : h.evidences) {
    const std::string& type = evidence.first;  // not a structured binding: clang-14's lambdas
    const double w = evidence.second;          // cannot capture one
    if (std::find(forbidden.begin(), forbidden.end(), type) != forbidden.end()) continue;
    auto it = std::find_if(out.sums.begin(), out.sums.end(),
                           [&](const auto& s) { return s.first == type; });
    if (it == out.sums.end())
      out.sums.emplace_back(type, w);
    else
      it->second += w;
    out.total += w;
  }
  return out;
}

bool vote(ObjectHypothesis& h, const std::vector<std::string>& forbidden) {
  const auto [sums, total] = vote_sums(h, forbidden);
  const auto best = std::max_element(sums.begin(), sums.end(), [](const auto& a, const auto& b) {
    return a.second < b.second;  // the first of equal maxima stays: a tie goes to the earlier
  });
  if (best == sums.end() || best->second <= 0) return false;
  h.type = best->first;
  h.confidence = total > 0 ? best->second / total : 0;
  return true;
}

void add_expectations(ObjectHypothesis& h, const std::vector<Expectation>& expected,
                      double weight) {
  for (const auto& e : expected)
    if (e.colour == h.colour) h.evidences.emplace_back(e.type, weight);
}

bool is_bolt_type(const std::string& type) {
  return type.size() >= 4 && type.compare(type.size() - 4, 4, "bolt") == 0;
}
bool is_bar_type(const std::string& type) { return type.rfind("bar", 0) == 0; }

bool bolt_contains_element(const ObjectHypothesis& bolt, const ObjectHypothesis& other) {
  if (bolt.hull.size() < 3) return false;
  return cv::pointPolygonTest(bolt.hull, cv::Point2f(other.centre), false) > 0;
}

std::vector<std::vector<int>> bolts_in_holes(const ObjectHypothesis& bar,
                                             const std::vector<ObjectHypothesis>& all) {
  std::vector<std::vector<int>> out(bar.holes.size());
  const double reach = std::max(2.0, 1.5 * bar.hole_radius);
  for (std::size_t h = 0; h < bar.holes.size(); ++h)
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!is_bolt_type(all[i].type) || &all[i] == &bar) continue;
      const cv::Point2d d = all[i].centre - bar.holes[h];
      if (std::hypot(d.x, d.y) <= reach) out[h].push_back(static_cast<int>(i));
    }
  return out;
}

namespace {

std::vector<std::string> bolt_types_of(const ObjectHypothesis& h) {
  std::vector<std::string> out;
  for (const auto& [type, w] : h.evidences)
    if (is_bolt_type(type)) out.push_back(type);
  return out;
}

}  // namespace

int apply_geometry_rules(std::vector<ObjectHypothesis>& hs) {
  int changed = 0;
  std::vector<bool> removed(hs.size(), false);
  for (bool again = true; again;) {
    again = false;
    // Rule 1: a bolt contains no other element.
    for (std::size_t b = 0; b < hs.size(); ++b) {
      if (removed[b] || !is_bolt_type(hs[b].type)) continue;
      for (std::size_t o = 0; o < hs.size(); ++o) {
        if (o == b || removed[o] || !bolt_contains_element(hs[b], hs[o])) continue;
        if (!vote(hs[b], bolt_types_of(hs[b]))) removed[b] = true;
        ++changed;
        again = true;
        break;
      }
    }
    // Rule 2: one hole of a bar holds at most one bolt.
    for (std::size_t w = 0; w < hs.size(); ++w) {
      if (removed[w] || !is_bar_type(hs[w].type)) continue;
      for (auto bolts : bolts_in_holes(hs[w], hs)) {
        bolts.erase(std::remove_if(bolts.begin(), bolts.end(),
                                   [&](int i) { return removed[static_cast<std::size_t>(i)]; }),
                    bolts.end());
        if (bolts.size() < 2) continue;
        std::sort(bolts.begin(), bolts.end(), [&](int a, int b) {
          return hs[static_cast<std::size_t>(a)].confidence >
                 hs[static_cast<std::size_t>(b)].confidence;
        });
        for (std::size_t k = 1; k < bolts.size(); ++k) {
          auto& h = hs[static_cast<std::size_t>(bolts[k])];
          if (!vote(h, bolt_types_of(h))) removed[static_cast<std::size_t>(bolts[k])] = true;
          ++changed;
          again = true;
        }
      }
    }
  }
  std::vector<ObjectHypothesis> kept;
  for (std::size_t i = 0; i < hs.size(); ++i)
    if (!removed[i]) kept.push_back(std::move(hs[i]));
  hs = std::move(kept);
  return changed;
}

}  // namespace werkbank::perception
