// The symbolic scene of a generated construction sequence (action_scene.hpp).
#include "werkbank/sim/action_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

namespace werkbank::sim {
namespace {

// The part types of thesis Eq. 6.15 in the catalogue's words.
const char* const kTypes[] = {"round-bolt", "hexagon-bolt", "bar3", "bar5", "bar7",
                              "felly",      "socket",       "ring", "cube", "rhomb-nut"};
const char* const kColours[] = {"red", "yellow", "blue", "green", "orange"};

std::string colour_of(const std::string& type, std::mt19937_64& rng) {
  if (type.rfind("bar", 0) == 0 || type == "felly") return "wood";
  return kColours[std::uniform_int_distribution<int>(0, 4)(rng)];
}

std::mt19937_64 scene_rng(const ActivitySequence& seq, std::uint64_t seed) {
  return std::mt19937_64(seed * 2654435761ULL + static_cast<std::uint64_t>(seq.person) * 97 + 5);
}

// The parts of `actions` (one per activity: a pick's part near the hand's end of reach and
// 1-3 more of its type within reach; clutter of types not in `picked_types`) and what object
// recognition reports of them per frame.
ActionScene lay_out_scene(const ActivitySequence& seq, const std::vector<ActionTruth>& actions,
                          const std::vector<std::string>& picked_types, const SceneNoise& noise,
                          std::mt19937_64& rng) {
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  ActionScene scene;
  struct Part {
    reasoning::SceneObject object;
    int gone = -1;  // first frame it is held (no longer reported)
    int from = 0;   // first frame it lies on the table
  };
  std::vector<Part> parts;
  auto far_enough = [&](double x, double y, double d) {
    for (const auto& p : parts)
      if (std::hypot(p.object.position.x - x, p.object.position.y - y) < d) return false;
    return true;
  };
  std::array<int, 2> cleared{0, 0};  // per hand: the end of its last pick
  for (ActionTruth t : actions) {
    t.object.clear();
    if (t.action != "pick" || !t.hand) {
      scene.truth.push_back(t);
      continue;
    }
    const auto& act = seq.activities[static_cast<size_t>(t.activity)];
    const auto hand = *t.hand;
    const auto h = static_cast<size_t>(hand);
    const auto& down = seq.segments[static_cast<size_t>(act.segments.front())];
    const auto& up = seq.segments[static_cast<size_t>(act.segments.back())];
    const auto& track = hand == reasoning::Hand::left ? seq.left : seq.right;
    const auto end = track[static_cast<size_t>(std::max(0, down.end - 1))];
    const std::string type = t.type;
    // The part taken: near the hand's end of reach; then 1-3 more of its type within reach.
    const double angle = uniform(0, 2 * std::numbers::pi), offset = uniform(0, noise.grasp_offset);
    Part target;
    target.object = {"",
                     type,
                     t.colour.empty() ? colour_of(type, rng) : t.colour,
                     {end[0] + offset * std::cos(angle), end[1] + offset * std::sin(angle)}};
    target.gone = up.start;
    // The generated hands reach the same table spot for every pick of one hand, so the parts
    // of a later pick are laid there once the earlier pick has cleared it.
    target.from = cleared[h];
    cleared[h] = act.end;
    const int same =
        std::uniform_int_distribution<int>(noise.same_type_min - 1, noise.same_type_max - 1)(rng);
    std::vector<Part> added{target};
    for (int k = 0, tries = 0; k < same && tries < 200; ++tries) {
      const double r = uniform(9.0, noise.reach), b = uniform(0, 2 * std::numbers::pi);
      const double x = target.object.position.x + r * std::cos(b);
      const double y = target.object.position.y + r * std::sin(b);
      bool ok = x > 4 && x < 188 && y > 70 && y < 140;
      for (const auto& p : added)
        ok = ok && std::hypot(p.object.position.x - x, p.object.position.y - y) >= 7;
      if (!ok || !far_enough(x, y, 7)) continue;
      added.push_back({{"", type, colour_of(type, rng), {x, y}}, -1, target.from});
      ++k;
    }
    t.type = type;
    t.colour = target.object.colour;
    for (auto& p : added) parts.push_back(p);
    t.object = "#" + std::to_string(parts.size() - added.size());  // resolved to an id below
    scene.truth.push_back(t);
  }
  // Clutter of other types elsewhere on the table.
  for (int k = 0, tries = 0; k < noise.clutter && tries < 500; ++tries) {
    const double x = uniform(10, 182), y = uniform(80, 138);
    if (!far_enough(x, y, 16)) continue;
    std::string type = kTypes[std::uniform_int_distribution<int>(0, 9)(rng)];
    if (std::find(picked_types.begin(), picked_types.end(), type) != picked_types.end()) continue;
    parts.push_back({{"", type, colour_of(type, rng), {x, y}}, -1, 0});
    ++k;
  }
  // Ids in a shuffled order so that an id says nothing about a part's role.
  std::vector<int> order(parts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i) + 1;
  std::shuffle(order.begin(), order.end(), rng);
  for (size_t i = 0; i < parts.size(); ++i) parts[i].object.id = "o" + std::to_string(order[i]);
  for (auto& t : scene.truth)
    if (!t.object.empty()) t.object = parts[std::stoul(t.object.substr(1))].object.id;
  for (const auto& p : parts) scene.parts.push_back(p.object);
  // Per frame: what object recognition reports.
  scene.frames.resize(static_cast<size_t>(seq.frames()));
  for (int f = 0; f < seq.frames(); ++f) {
    auto& frame = scene.frames[static_cast<size_t>(f)];
    for (const auto& p : parts) {
      if (f < p.from || (p.gone >= 0 && f >= p.gone)) continue;
      if (uniform(0, 1) < noise.missed) continue;
      reasoning::SceneObject o = p.object;
      if (uniform(0, 1) < noise.wrong_type) {
        std::string other;
        do {
          other = kTypes[std::uniform_int_distribution<int>(0, 9)(rng)];
        } while (other == o.type);
        o.type = other;
      }
      // Positions to 0.1 px, as an object recogniser would write them.
      o.position.x =
          std::round(10 * (o.position.x + uniform(-noise.position, noise.position))) / 10;
      o.position.y =
          std::round(10 * (o.position.y + uniform(-noise.position, noise.position))) / 10;
      frame.push_back(std::move(o));
    }
  }
  return scene;
}

}  // namespace

ActionScene generate_action_scene(const ActivitySequence& seq, const SceneNoise& noise,
                                  std::uint64_t seed) {
  auto rng = scene_rng(seq, seed);
  // The script of generate_construction_sequence: pick bolt (R), pick bar (L), Put, pick
  // cube / nut (L), Screw, place the assembly (R). A Pick/Place is a pick into an empty hand,
  // a place from a full one; after a Connect the bolt hand holds the assembly.
  const std::vector<std::string> picks = {
      std::uniform_int_distribution<int>(0, 1)(rng) ? "round-bolt" : "hexagon-bolt",
      std::uniform_int_distribution<int>(0, 1)(rng) ? "bar3" : "bar5",
      std::uniform_int_distribution<int>(0, 1)(rng) ? "cube" : "rhomb-nut"};
  std::vector<ActionTruth> actions;
  size_t next_pick = 0;
  std::array<bool, 2> full{false, false};
  std::optional<reasoning::Hand> bolt_hand;
  for (size_t a = 0; a < seq.activities.size(); ++a) {
    const auto& act = seq.activities[a];
    ActionTruth t;
    t.activity = static_cast<int>(a);
    if (act.parent == kConnect) {
      t.action = "connect";
      full = {false, false};
      if (bolt_hand) full[static_cast<size_t>(*bolt_hand)] = true;
      actions.push_back(t);
      continue;
    }
    const auto hand = act.parent == kPickPlaceL ? reasoning::Hand::left : reasoning::Hand::right;
    t.hand = hand;
    const auto h = static_cast<size_t>(hand);
    if (full[h] || next_pick >= picks.size()) {
      t.action = "place";
      full[h] = false;
      actions.push_back(t);
      continue;
    }
    t.action = "pick";
    if (!bolt_hand) bolt_hand = hand;
    full[h] = true;
    t.type = picks[next_pick++];
    actions.push_back(t);
  }
  return lay_out_scene(seq, actions, picks, noise, rng);
}

ActionScene generate_scripted_action_scene(const ActivitySequence& seq,
                                           const std::vector<ActionTruth>& actions,
                                           const SceneNoise& noise, std::uint64_t seed) {
  auto rng = scene_rng(seq, seed);
  std::vector<std::string> picked;
  for (const auto& a : actions)
    if (a.action == "pick") picked.push_back(a.type);
  return lay_out_scene(seq, actions, picked, noise, rng);
}

}  // namespace werkbank::sim
