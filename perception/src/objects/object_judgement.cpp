// The judgement of competing interpretations with assemblage knowledge (thesis p. 38;
// object_judgement.hpp).
#include "werkbank/perception/objects/object_judgement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace werkbank::perception {
namespace {

// The smallest vote share a candidate may have (its log stays finite).
constexpr double kTinyShare = 1e-6;

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

bool are_close(const ObjectHypothesis& a, const ObjectHypothesis& b, int gap) {
  if (a.independent_area > 0 && a.independent_area == b.independent_area) return true;
  const cv::Rect grown(a.box.x - gap, a.box.y - gap, a.box.width + 2 * gap, a.box.height + 2 * gap);
  return (grown & b.box).area() > 0;
}

// One member of a group: its competing types, their log vote shares and catalogue entries.
struct Member {
  std::vector<std::string> types;  // the current type first
  std::vector<double> log_share;
  std::vector<const assembly::PartType*> entries;
  double second_share = 0;  // the best alternative's share (0: none)
};

Member candidates_of(const ObjectHypothesis& h, const assembly::Catalogue& catalogue, int count) {
  VoteSums votes = vote_sums(h);
  auto& sums = votes.sums;
  const double total = votes.total;
  // Most votes first; equal votes keep their order of arrival (vote()'s tie rule).
  std::stable_sort(sums.begin(), sums.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  const auto share = [&](const std::string& type) {
    for (const auto& [t, w] : sums)
      if (t == type) return total > 0 ? w / total : 0.0;
    return 0.0;
  };
  Member m;
  const auto add = [&](const std::string& type, double s) {
    m.types.push_back(type);
    m.log_share.push_back(std::log(std::max(kTinyShare, s)));
    m.entries.push_back(catalogue.find_type(type));
  };
  add(h.type, share(h.type));
  for (const auto& [type, w] : sums) {
    if (static_cast<int>(m.types.size()) >= count) break;
    if (type.empty() || type == h.type || w <= 0) continue;  // "" is the classifier's none
    const assembly::PartType* entry = catalogue.find_type(type);
    if (entry == nullptr || !catalogue.offers(h.colour, type)) continue;
    if (m.types.size() == 1) m.second_share = w / total;
    add(type, w / total);
  }
  return m;
}

// What the geometry rules of p. 38 need to know of a group, whatever its types: which members'
// areas contain another member's centre (rule 1), and which members lie in each hole of each
// member (rule 2).
struct GroupGeometry {
  std::vector<bool> contains_other;
  std::vector<std::vector<std::vector<int>>> in_holes;  // [member][hole] -> members
};

GroupGeometry geometry_of(const std::vector<ObjectHypothesis>& hs, const std::vector<int>& group) {
  GroupGeometry g;
  const std::size_t n = group.size();
  g.contains_other.assign(n, false);
  g.in_holes.assign(n, {});
  for (std::size_t a = 0; a < n; ++a) {
    const auto& ha = hs[static_cast<std::size_t>(group[a])];
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && bolt_contains_element(ha, hs[static_cast<std::size_t>(group[b])]))
        g.contains_other[a] = true;
    const double reach = std::max(2.0, 1.5 * ha.hole_radius);
    for (const auto& hole : ha.holes) {
      std::vector<int> near;
      for (std::size_t b = 0; b < n; ++b) {
        const cv::Point2d d = hs[static_cast<std::size_t>(group[b])].centre - hole;
        if (a != b && std::hypot(d.x, d.y) <= reach) near.push_back(static_cast<int>(b));
      }
      g.in_holes[a].push_back(std::move(near));
    }
  }
  return g;
}

bool keeps_geometry_rules(const GroupGeometry& g, const std::vector<const std::string*>& types) {
  for (std::size_t a = 0; a < types.size(); ++a) {
    if (is_bolt_type(*types[a]) && g.contains_other[a]) return false;  // rule 1
    if (!is_bar_type(*types[a])) continue;
    for (const auto& near : g.in_holes[a]) {  // rule 2
      const auto bolts = std::count_if(near.begin(), near.end(), [&](int b) {
        return is_bolt_type(*types[static_cast<std::size_t>(b)]);
      });
      if (bolts > 1) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<std::vector<int>> close_groups(const std::vector<ObjectHypothesis>& hs,
                                           int touching_gap) {
  std::vector<int> parent(hs.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < hs.size(); ++i)
    for (std::size_t j = i + 1; j < hs.size(); ++j)
      if (are_close(hs[i], hs[j], touching_gap) || are_close(hs[j], hs[i], touching_gap))
        parent[static_cast<std::size_t>(find_root(parent, static_cast<int>(j)))] =
            find_root(parent, static_cast<int>(i));
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of_root(hs.size(), -1);
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const auto root = static_cast<std::size_t>(find_root(parent, static_cast<int>(i)));
    if (group_of_root[root] < 0) {
      group_of_root[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(group_of_root[root])].push_back(static_cast<int>(i));
  }
  return groups;
}

int assemblage_fit(const std::vector<const assembly::PartType*>& types, bool hidden_bolts) {
  int bolts = 0, threads = 0;
  double thread_length = 0;
  std::vector<double> nut_thickness, misc_thickness;
  for (const auto* t : types) {
    if (t == nullptr) continue;
    switch (t->function) {
      case assembly::PartFunction::bolt:
        ++bolts;
        thread_length += t->thread_length;
        break;
      case assembly::PartFunction::nut:
        if (t->threads > 0) {
          threads += t->threads;
          nut_thickness.push_back(t->thickness);
        }
        break;
      case assembly::PartFunction::misc:
        if (t->holes > 0) misc_thickness.push_back(t->thickness);
        break;
    }
  }
  const int nuts = static_cast<int>(nut_thickness.size());
  const int miscs = static_cast<int>(misc_thickness.size());
  // Each bolt needs a free thread; each nut part needs a bolt (the thinnest nuts first).
  const int nuts_on_bolts = std::min(nuts, bolts);
  int fit = std::min(bolts, threads) + nuts_on_bolts;
  // The other nuts: a bolt may be hidden under a misc part.
  if (hidden_bolts && miscs > 0) fit += nuts - nuts_on_bolts;
  std::sort(nut_thickness.begin(), nut_thickness.end());
  double capacity = thread_length;
  for (int k = 0; k < nuts_on_bolts; ++k) capacity -= nut_thickness[static_cast<std::size_t>(k)];
  // Misc parts onto the bolts' thread, the thinnest first; the others onto a hidden bolt into a
  // nut part.
  std::sort(misc_thickness.begin(), misc_thickness.end());
  int misc_on_bolts = 0;
  for (const double t : misc_thickness) {
    if (bolts == 0 || t > capacity + 1e-9) break;
    capacity -= t;
    ++misc_on_bolts;
  }
  fit += misc_on_bolts;
  if (hidden_bolts && nuts > 0) fit += miscs - misc_on_bolts;
  return fit;
}

Judgement judge_interpretations(std::vector<ObjectHypothesis>& hs,
                                const assembly::Catalogue& catalogue,
                                const JudgementOptions& options) {
  Judgement out;
  for (const auto& group : close_groups(hs, options.touching_gap)) {
    if (group.size() < 2) continue;  // no surrounding elements
    std::vector<Member> members;
    bool known = true;
    for (const int i : group) {
      members.push_back(candidates_of(hs[static_cast<std::size_t>(i)], catalogue,
                                      std::max(1, options.candidates)));
      known = known && members.back().entries.front() != nullptr;
    }
    if (!known) continue;  // a type the catalogue does not know: no assemblage term
    // Bound the enumeration: the least contested members keep only their current type.
    const auto product = [&] {
      double p = 1;
      for (const auto& m : members) p *= static_cast<double>(m.types.size());
      return p;
    };
    while (product() > options.max_interpretations) {
      Member* least = nullptr;
      for (auto& m : members)
        if (m.types.size() > 1 && (least == nullptr || m.second_share < least->second_share))
          least = &m;
      if (least == nullptr) break;
      least->types.resize(1);
      least->log_share.resize(1);
      least->entries.resize(1);
    }
    const GroupGeometry geometry = geometry_of(hs, group);
    const std::size_t n = members.size();
    std::vector<std::size_t> pick(n, 0), best(n, 0);
    std::vector<const std::string*> types(n);
    std::vector<const assembly::PartType*> entries(n);
    JudgedGroup judged;
    judged.members = group;
    double best_score = 0;
    bool have_best = false;
    for (bool more = true; more;) {
      for (std::size_t k = 0; k < n; ++k) {
        types[k] = &members[k].types[pick[k]];
        entries[k] = members[k].entries[pick[k]];
      }
      const bool current = std::all_of(pick.begin(), pick.end(), [](auto p) { return p == 0; });
      if (current || keeps_geometry_rules(geometry, types)) {
        double score = options.weight * assemblage_fit(entries, options.hidden_bolts);
        for (std::size_t k = 0; k < n; ++k) score += members[k].log_share[pick[k]];
        ++judged.interpretations;
        if (current) judged.current = score;
        // The current interpretation comes first and stays on a tie.
        if (!have_best || score > best_score + 1e-9) {
          best_score = score;
          best = pick;
          have_best = true;
        }
      }
      more = false;  // the next combination (mixed radix, the first member fastest)
      for (std::size_t k = 0; k < n && !more; ++k) {
        if (++pick[k] < members[k].types.size()) {
          more = true;
        } else {
          pick[k] = 0;
        }
      }
    }
    judged.chosen = best_score;
    for (std::size_t k = 0; k < n; ++k) {
      auto& h = hs[static_cast<std::size_t>(group[k])];
      judged.before.push_back(h.type);
      if (best[k] != 0) {
        h.type = members[k].types[best[k]];
        h.confidence = std::exp(members[k].log_share[best[k]]);
        ++out.changed;
      }
      judged.after.push_back(h.type);
    }
    out.groups.push_back(std::move(judged));
  }
  return out;
}

}  // namespace werkbank::perception
