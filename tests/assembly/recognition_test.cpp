// Syntactic assembly recognition (§2.2.3) on clusters laid out from known assemblies.
#include "werkbank/assembly/recognition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "random_assemblies.hpp"
#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

const char* kFig25a = "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
const char* kFig73 = "(bolt#3 misc:(bolt:(bolt#1 rhomb-nut) bar5 nut:(bolt#2 cube#1)) cube#2)";

LiaisonGraph graph_of(const char* text) {
  return LiaisonGraph::from_assembly(*parse_assembly(text));
}

TEST(Recognition, RecoversFig25FromItsLayout) {
  auto cluster = lay_out(*parse_assembly(kFig25a));
  ASSERT_TRUE(cluster.ok()) << cluster.error().message;
  auto r = recognise(*cluster);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->unexplained.empty());
  EXPECT_TRUE(isomorphic(r->graph, graph_of(kFig25a))) << r->graph.print("; ");
  ASSERT_TRUE(r->structure.has_value());
  EXPECT_TRUE(isomorphic(LiaisonGraph::from_assembly(*r->structure), graph_of(kFig25a)));
}

TEST(Recognition, OrderOnTheBoltComesFromGeometry) {
  auto cluster = lay_out(*parse_assembly(kFig73));
  ASSERT_TRUE(cluster.ok()) << cluster.error().message;
  auto r = recognise(*cluster);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(isomorphic(r->graph, graph_of(kFig73))) << r->graph.print("; ");
}

TEST(Recognition, OccludedRhombNutIsMissingAndAPartAloneIsUnexplained) {
  auto cluster = lay_out(*parse_assembly(kFig73));
  ASSERT_TRUE(cluster.ok());
  Cluster seen = *cluster;
  for (std::size_t i = 0; i < seen.parts.size(); ++i) {
    if (seen.parts[i].part.type == "rhomb-nut") seen.parts.erase(seen.parts.begin() + i);
  }
  RecognisedPart stray;
  stray.part = Part{"purple", "ring", ""};
  stray.x = 40;
  stray.y = 40;
  seen.parts.push_back(stray);
  auto r = recognise(seen);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->graph.canonical_key(),
            graph_of("(bolt#3 misc:(bolt#1 bar5 nut:(bolt#2 cube#1)) cube#2)").canonical_key());
  ASSERT_EQ(r->unexplained.size(), 1u);
  EXPECT_EQ(r->unexplained[0], static_cast<int>(seen.parts.size()) - 1);
}

TEST(Recognition, ClusterJsonErrorsNameThePart) {
  EXPECT_EQ(parse_cluster("{\"parts\":[{\"type\":\"bar3\",\"x\":1}]}", "c.json").error().message,
            "c.json: parts[0]: y is missing or not a number");
  EXPECT_EQ(parse_cluster("[", "c.json").error().message.substr(0, 24), "c.json: not valid JSON: ");
  EXPECT_EQ(parse_cluster("{\"parts\":[{\"type\":\"sprocket\",\"x\":1,\"y\":2}]}", "c.json")
                .error()
                .message.substr(0, 46),
            "c.json: parts[0]: unknown part type \"sprocket\"");
  auto ok = parse_cluster(
      "{\"parts\":[{\"type\":\"round-bolt\",\"colour\":\"red\",\"x\":0,\"y\":0,\"axis\":[2,0]},"
      "{\"type\":\"cube\",\"colour\":\"yellow\",\"x\":1,\"y\":0.1}]}");
  ASSERT_TRUE(ok.ok());
  auto r = recognise(*ok);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->graph.print(), "red-round-bolt - yellow-cube");
  EXPECT_EQ(r->structure->notation(), "(red-round-bolt yellow-cube)");
}

// 2.5D: a bolt standing in a bar's hole over a cube, all at the same image position; the
// layers order the bar before the cube whatever the cluster's order, and a part further than
// axis_tolerance from the head is not under it.
TEST(Recognition, StandingBoltTakesThePartsUnderItsHeadInLayerOrder) {
  auto c = parse_cluster(R"({"parts":[{"type":"cube","colour":"blue","x":5,"y":5,"layer":1},
      {"type":"hexagon-bolt","colour":"red","x":5,"y":5,"standing":true},
      {"type":"bar3","colour":"wood","x":6,"y":5,"axis":[1,0]},
      {"type":"ring","colour":"purple","x":5.5,"y":5}]})");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_TRUE(c->parts[1].standing);
  EXPECT_EQ(c->parts[0].layer, 1);
  auto r = recognise(*c);
  ASSERT_TRUE(r.ok()) << r.error().message;
  // The bar's middle hole is 1.0 from the head (tolerance 0.3); its left hole lies under it.
  // The ring (layer 0, at 0.5) is too far.
  EXPECT_EQ(r->graph.print(), "red-hexagon-bolt - wood-bar3 - blue-cube");
  EXPECT_EQ(r->unexplained, std::vector<int>{3});
  EXPECT_EQ(
      parse_cluster(R"({"parts":[{"type":"cube","x":1,"y":2,"layer":-1}]})", "c").error().message,
      "c: parts[0]: layer must be an integer >= 0");
  EXPECT_EQ(
      parse_cluster(R"({"parts":[{"type":"cube","x":1,"y":2,"standing":1}]})", "c").error().message,
      "c: parts[0]: standing must be true or false");
}

}  // namespace
}  // namespace werkbank::assembly

namespace werkbank::assembly {
namespace {

// How often recognition recovers the right liaison graph from clusters laid out from random
// assemblies: intact, with position noise, with a loose part lying beside a bolt axis, with
// one small part occluded and with one label wrong. Every drawing lay_out makes counts (also
// those where a part comes to lie near a foreign bolt axis). Fusion with the process the plan
// gives is measured in tests/pipeline (FusionOfRecognisedClusters). The numbers are quoted in
// docs/results.md; the assertions are those numbers with a margin of 2 % of the clusters.
struct RecoveryCounts {
  int near_axis = 0, near_axis_misses = 0;  // drawings with a part near a foreign bolt axis
  int drawn = 0, undrawable = 0, intact = 0, noisy_small = 0, noisy_large = 0, clutter = 0;
  int occluded = 0, occluded_as_seen = 0;
  int relabelled = 0, relabelled_exact = 0, relabelled_structure = 0;
};

// Moves every part by N(0, sigma) in x and y and turns its axis by N(0, degrees).
Cluster with_noise(Cluster c, double sigma, double degrees, std::mt19937& rng) {
  std::normal_distribution<double> pos(0, sigma), turn(0, degrees * 3.14159265358979 / 180);
  for (auto& p : c.parts) {
    p.x += pos(rng);
    p.y += pos(rng);
    const double a = turn(rng), cs = std::cos(a), sn = std::sin(a);
    const double ax = p.axis_x * cs - p.axis_y * sn, ay = p.axis_x * sn + p.axis_y * cs;
    p.axis_x = ax;
    p.axis_y = ay;
  }
  return c;
}

// A loose cube beside a random bolt: 0.5-3 hole pitches along its axis, 0.35-0.7 hole pitches
// (1.2-2.3 x axis_tolerance) to one side of it.
Cluster with_clutter(Cluster c, std::mt19937& rng) {
  std::vector<const RecognisedPart*> bolts;
  for (const auto& p : c.parts)
    if (function_of(p.part) == PartFunction::bolt) bolts.push_back(&p);
  const RecognisedPart b = *bolts[rng() % bolts.size()];
  std::uniform_real_distribution<double> along(0.5, 3.0), off(0.35, 0.7);
  const double s = along(rng), o = (rng() % 2 ? 1 : -1) * off(rng);
  RecognisedPart loose;
  loose.part = Part{"red", "cube", ""};
  loose.x = b.x + s * b.axis_x - o * b.axis_y;
  loose.y = b.y + s * b.axis_y + o * b.axis_x;
  c.parts.push_back(loose);
  return c;
}

// Whether a drawing puts a port of some part within 2 x axis_tolerance of the axis of a bolt
// it is not on (the drawings lay_out used to refuse). lay_out keeps graph order.
bool part_near_foreign_axis(const Cluster& c, const LiaisonGraph& g) {
  const RecognitionOptions o;
  for (const auto& line : g.lines()) {
    const RecognisedPart& b = c.parts[line[0]];
    for (int v = 0; v < static_cast<int>(c.parts.size()); ++v) {
      if (function_of(c.parts[v].part) == PartFunction::bolt) continue;
      if (std::find(line.begin(), line.end(), v) != line.end()) continue;
      const RecognisedPart& p = c.parts[v];
      const PartType* t = type_of(p.part);
      const bool several = t->function == PartFunction::misc && t->holes > 1;
      const int holes = several ? t->holes : 1;
      for (int h = 0; h < holes; ++h) {
        const double s = several ? h - (holes - 1) / 2.0 : 0.0;  // as recognise() sees ports
        const double dx = p.x + s * o.hole_pitch * p.axis_x - b.x;
        const double dy = p.y + s * o.hole_pitch * p.axis_y - b.y;
        const double along = dx * b.axis_x + dy * b.axis_y;
        const double off = std::abs(-dx * b.axis_y + dy * b.axis_x);
        if (off <= 2 * o.axis_tolerance && along > -o.hole_pitch &&
            along <= o.bolt_reach + o.hole_pitch)
          return true;
      }
    }
  }
  return false;
}

RecoveryCounts recovery_counts() {
  testing_support::RandomAssemblies random(77);
  std::mt19937 noise(5);
  RecoveryCounts n;
  for (int i = 0; i < 300; ++i) {
    const Assembly truth = random.complete(4 + i % 12);
    auto cluster = lay_out(truth);
    if (!cluster) {
      ++n.undrawable;
      continue;
    }
    ++n.drawn;
    const LiaisonGraph expected = LiaisonGraph::from_assembly(truth);
    auto right = [&](const Cluster& c, std::size_t extra = 0) {
      auto r = recognise(c);
      return r.ok() && isomorphic(r->graph, expected) && r->unexplained.size() == extra;
    };
    const bool intact = right(*cluster);
    n.intact += intact;
    n.near_axis += part_near_foreign_axis(*cluster, expected);
    n.near_axis_misses += !intact && part_near_foreign_axis(*cluster, expected);
    n.noisy_small += right(with_noise(*cluster, 0.05, 2, noise));
    n.noisy_large += right(with_noise(*cluster, 0.1, 4, noise));
    n.clutter += right(with_clutter(*cluster, noise), 1);

    // One small part occluded.
    std::vector<std::size_t> small;
    for (std::size_t k = 0; k < cluster->parts.size(); ++k) {
      if (is_small(cluster->parts[k].part)) small.push_back(k);
    }
    if (!small.empty()) {
      ++n.occluded;
      Cluster seen = *cluster;
      const std::size_t gone = small[random.rng()() % small.size()];
      seen.parts.erase(seen.parts.begin() + static_cast<long>(gone));
      auto o = recognise(seen);
      // What the camera saw: the truth without that part.
      std::vector<Part> parts = expected.parts();
      auto lines = expected.lines();
      const int v = static_cast<int>(gone);  // lay_out keeps graph order
      for (auto& l : lines) l.erase(std::remove(l.begin(), l.end(), v), l.end());
      parts.erase(parts.begin() + v);
      for (auto& l : lines) {
        for (int& x : l) x -= x > v ? 1 : 0;
      }
      auto without = LiaisonGraph::make(parts, lines);
      n.occluded_as_seen += o.ok() && without && isomorphic(o->graph, *without);
    }

    // One label wrong: a non-bolt part recognised as another type of the same function.
    Cluster wrong = *cluster;
    std::vector<std::size_t> candidates;
    for (std::size_t k = 0; k < wrong.parts.size(); ++k) {
      if (function_of(wrong.parts[k].part) != PartFunction::bolt) candidates.push_back(k);
    }
    if (!candidates.empty()) {
      ++n.relabelled;
      const std::size_t k = candidates[random.rng()() % candidates.size()];
      Part& p = wrong.parts[k].part;
      if (function_of(p) == PartFunction::nut) {
        p = p.type == "cube" ? Part{"orange", "rhomb-nut", ""} : Part{"red", "cube", ""};
      } else {
        p = p.type == "ring" ? Part{"ivory", "socket", ""} : Part{"purple", "ring", ""};
      }
      auto w = recognise(wrong);
      if (!w.ok()) continue;
      n.relabelled_exact += isomorphic(w->graph, expected);
      // The structure with the wrong label, as drawn.
      std::size_t index = 0;
      auto mislabelled = relabel(truth, [&](const Part& q) {
        Part x = q;
        x.id.clear();
        return index++ == k ? p : x;
      });
      n.relabelled_structure +=
          mislabelled && isomorphic(w->graph, LiaisonGraph::from_assembly(*mislabelled));
    }
  }
  return n;
}

TEST(AssemblyRecognitionEvaluation, RecoveryRates) {
  const RecoveryCounts n = recovery_counts();
  std::printf(
      "  random assemblies drawn: %d (not drawable: %d)\n"
      "  intact clusters, right liaison graph:                  %d/%d\n"
      "  drawings with a part near a foreign bolt axis: %d (of the intact misses: %d)\n"
      "  position noise 0.05 pitch, axes 2 deg:                 %d/%d\n"
      "  position noise 0.1 pitch, axes 4 deg:                  %d/%d\n"
      "  a loose cube beside a bolt axis, left unexplained:     %d/%d\n"
      "  one small part occluded, graph = truth minus the part: %d/%d\n"
      "  one label wrong, graph = truth:                        %d/%d\n"
      "  one label wrong, graph = truth with the wrong label:   %d/%d\n",
      n.drawn, n.undrawable, n.intact, n.drawn, n.near_axis, n.near_axis_misses, n.noisy_small,
      n.drawn, n.noisy_large, n.drawn, n.clutter, n.drawn, n.occluded_as_seen, n.occluded,
      n.relabelled_exact, n.relabelled, n.relabelled_structure, n.relabelled);
  EXPECT_EQ(n.drawn, 300);
  // docs/results.md: 269, 258, 184, 263 of 300; 132 of 149; 0 and 183 of 300 (margin: 2 %).
  EXPECT_GE(n.intact, 269 - 6);
  EXPECT_GE(n.noisy_small, 258 - 6);
  EXPECT_GE(n.noisy_large, 184 - 6);
  EXPECT_GE(n.clutter, 263 - 6);
  EXPECT_EQ(n.occluded, 149);
  EXPECT_GE(n.occluded_as_seen, 132 - 3);
  EXPECT_EQ(n.relabelled_exact, 0);  // a wrong label is never corrected
  EXPECT_GE(n.relabelled_structure, 183 - 6);
}

}  // namespace
}  // namespace werkbank::assembly
