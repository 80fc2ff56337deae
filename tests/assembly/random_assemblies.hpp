#pragma once
// Seeded random valid assemblies for the property tests and the benchmark: built through
// put/screw, so every one is valid by construction.
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "werkbank/assembly/assembly.hpp"

namespace werkbank::assembly::testing_support {

class RandomAssemblies {
 public:
  explicit RandomAssemblies(unsigned seed, bool with_ids = true) : rng_(seed), ids_(with_ids) {}

  // A complete assembly of roughly `parts` parts (at least a bolt and a nut).
  Assembly complete(int parts) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      budget_ = parts;
      auto a = build(0);
      if (a && a->is_complete()) return *a;
    }
    return *screw(part("round-bolt", "red"), part("cube", "yellow"));
  }

  // A complete assembly of exactly `parts` parts (>= 2): a random assembly grown by
  // building new bolts around it (as misc or nut part) and joining other random assemblies.
  Assembly grown(int parts) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      Assembly a = complete(std::min(parts, 2 + static_cast<int>(rng_() % 7)));
      while (static_cast<int>(a.size()) < parts) {
        const int left = parts - static_cast<int>(a.size());
        const FreePorts ports = a.free_ports();
        std::vector<std::optional<Assembly>> options;
        if (ports.can_be_nut()) {
          options.push_back(screw(bolt(), a).ok() ? std::optional(*screw(bolt(), a))
                                                  : std::nullopt);
        }
        if (left >= 2 && ports.can_be_misc()) {
          auto p = put(bolt(), a);
          if (p)
            options.push_back(screw(*p, nut()).ok() ? std::optional(*screw(*p, nut()))
                                                    : std::nullopt);
        }
        if (left >= 2 && ports.can_be_nut()) {
          auto p = put(bolt(), misc());
          if (p) options.push_back(screw(*p, a).ok() ? std::optional(*screw(*p, a)) : std::nullopt);
        }
        if (left >= 4 && ports.can_be_nut()) {
          Assembly other = complete(std::min(left - 1, 2 + static_cast<int>(rng_() % 5)));
          if (static_cast<int>(other.size()) + static_cast<int>(a.size()) + 1 <= parts &&
              other.free_ports().can_be_misc()) {
            auto p = put(bolt(), other);
            if (p)
              options.push_back(screw(*p, a).ok() ? std::optional(*screw(*p, a)) : std::nullopt);
          }
        }
        std::vector<Assembly> valid;
        for (auto& o : options) {
          if (o && static_cast<int>(o->size()) <= parts) valid.push_back(*o);
        }
        if (valid.empty()) break;
        a = valid[rng_() % valid.size()];
      }
      if (static_cast<int>(a.size()) == parts) return a;
    }
    return complete(parts);
  }

  std::mt19937& rng() { return rng_; }

 private:
  Assembly part(const std::string& type, const std::string& colour) {
    Part p{colour, type, ids_ && coin(0.7) ? std::to_string(++next_id_) : ""};
    return *Assembly::of(p);
  }
  bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  template <typename T>
  const T& pick(const std::vector<T>& v) {
    return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng_)];
  }

  Assembly bolt() {
    --budget_;
    return part(pick<std::string>({"round-bolt", "hexagon-bolt", "bolt"}),
                pick<std::string>({"red", "yellow", "blue"}));
  }
  Assembly misc() {
    --budget_;
    const std::string type = pick<std::string>({"bar3", "bar5", "bar7", "ring", "socket"});
    return part(type, type == "ring" ? "purple" : type == "socket" ? "ivory" : "wood");
  }
  Assembly nut() {
    --budget_;
    return coin(0.75) ? part("cube", pick<std::string>({"red", "yellow", "green", "blue"}))
                      : part("rhomb-nut", "orange");
  }

  std::optional<Assembly> build(int depth) {
    Assembly a = bolt();
    // A bolt subassembly (a bolt with a rhomb nut that takes more parts), sometimes.
    if (depth < 3 && budget_ > 4 && coin(0.15)) {
      if (auto b = screw(a, part("rhomb-nut", "orange")); b) {
        --budget_;
        a = *b;
      }
    }
    const int miscs = std::uniform_int_distribution<int>(0, 2)(rng_);
    bool any = false;
    for (int i = 0; i < miscs && budget_ > 1; ++i) {
      std::optional<Assembly> m;
      if (depth < 3 && budget_ > 3 && coin(0.45)) {
        auto sub = build(depth + 1);
        if (sub && sub->free_ports().can_be_misc()) m = sub;
      }
      if (!m) m = misc();
      if (auto r = put(a, *m); r) {
        a = *r;
        any = true;
      }
    }
    std::optional<Assembly> n;
    if (depth < 3 && budget_ > 3 && coin(0.4)) {
      auto sub = build(depth + 1);
      if (sub && sub->free_ports().can_be_nut()) n = sub;
    }
    if (!n) n = nut();
    if (auto r = screw(a, *n); r) return *r;
    if (any) return a;
    return std::nullopt;
  }

  std::mt19937 rng_;
  bool ids_;
  int budget_ = 0;
  int next_id_ = 0;
};

}  // namespace werkbank::assembly::testing_support
