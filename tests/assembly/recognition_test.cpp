// Syntactic assembly recognition (§2.2.3) on clusters laid out from known assemblies.
#include "werkbank/assembly/recognition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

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
  EXPECT_EQ(parse_cluster("[", "c.json").error().message.substr(0, 24), "c.json: not valid JSON (");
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

}  // namespace
}  // namespace werkbank::assembly

namespace werkbank::assembly {
namespace {

// How often recognition recovers the right liaison graph from clusters laid out from random
// assemblies: intact, with one small part occluded (and then fused with the process, §7.2),
// and with one label wrong. The numbers are quoted in README.md.
TEST(AssemblyRecognitionEvaluation, RecoveryRates) {
  testing_support::RandomAssemblies random(77);
  int drawn = 0, intact_ok = 0;
  int occluded = 0, occluded_as_seen = 0, occluded_fused = 0;
  int relabelled = 0, relabelled_exact = 0, relabelled_structure = 0;
  int undrawable = 0;
  for (int i = 0; i < 300; ++i) {
    const Assembly truth = random.complete(4 + i % 12);
    auto cluster = lay_out(truth);
    if (!cluster) {
      ++undrawable;
      continue;
    }
    ++drawn;
    const LiaisonGraph expected = LiaisonGraph::from_assembly(truth);
    auto r = recognise(*cluster);
    ASSERT_TRUE(r.ok());
    intact_ok += isomorphic(r->graph, expected) && r->unexplained.empty();

    // One small part occluded.
    std::vector<std::size_t> small;
    for (std::size_t k = 0; k < cluster->parts.size(); ++k) {
      if (is_small(cluster->parts[k].part)) small.push_back(k);
    }
    if (!small.empty()) {
      ++occluded;
      Cluster seen = *cluster;
      const std::size_t gone = small[random.rng()() % small.size()];
      seen.parts.erase(seen.parts.begin() + static_cast<long>(gone));
      auto o = recognise(seen);
      ASSERT_TRUE(o.ok());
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
      const bool seen_ok = without && isomorphic(o->graph, *without);
      occluded_as_seen += seen_ok;
      if (!seen_ok && std::getenv("WERKBANK_DEBUG_RECOGNITION")) {
        std::printf("MISS %s\n  without %s\n  got %s\n", truth.notation().c_str(),
                    without ? without->print("; ").c_str() : without.error().message.c_str(),
                    o->graph.print("; ").c_str());
      }
      // The process (every line of the truth) completes it.
      std::string process_text;
      for (const auto& l : expected.line_texts()) {
        std::string e = l;
        process_text += "built: " + e + "\n";
      }
      auto process = parse_process(process_text);
      ASSERT_TRUE(process.ok());
      auto fused = fuse(o->graph, *process);
      occluded_fused += fused && isomorphic(fused->fused, expected);
    }

    // One label wrong: a non-bolt part recognised as another type of the same function.
    Cluster wrong = *cluster;
    std::vector<std::size_t> candidates;
    for (std::size_t k = 0; k < wrong.parts.size(); ++k) {
      if (function_of(wrong.parts[k].part) != PartFunction::bolt) candidates.push_back(k);
    }
    if (!candidates.empty()) {
      ++relabelled;
      const std::size_t k = candidates[random.rng()() % candidates.size()];
      Part& p = wrong.parts[k].part;
      if (function_of(p) == PartFunction::nut) {
        p = p.type == "cube" ? Part{"orange", "rhomb-nut", ""} : Part{"red", "cube", ""};
      } else {
        p = p.type == "ring" ? Part{"ivory", "socket", ""} : Part{"purple", "ring", ""};
      }
      auto w = recognise(wrong);
      ASSERT_TRUE(w.ok());
      relabelled_exact += isomorphic(w->graph, expected);
      // The structure with the wrong label, as drawn.
      std::size_t index = 0;
      auto mislabelled = relabel(truth, [&](const Part& q) {
        Part x = q;
        x.id.clear();
        return index++ == k ? p : x;
      });
      relabelled_structure +=
          mislabelled && isomorphic(w->graph, LiaisonGraph::from_assembly(*mislabelled));
    }
  }
  std::printf(
      "  random assemblies drawn: %d (not drawable without overlaps: %d)\n"
      "  intact clusters, right liaison graph:                 %d/%d\n"
      "  one small part occluded, graph = truth minus the part: %d/%d\n"
      "  ... after fusion with the process (§7.2), = truth:     %d/%d\n"
      "  one label wrong, graph = truth:                        %d/%d\n"
      "  one label wrong, graph = truth with the wrong label:   %d/%d\n",
      drawn, undrawable, intact_ok, drawn, occluded_as_seen, occluded, occluded_fused, occluded,
      relabelled_exact, relabelled, relabelled_structure, relabelled);
  EXPECT_GT(drawn, 150);
  EXPECT_GE(intact_ok, drawn * 9 / 10);
  EXPECT_GE(occluded_fused, occluded * 8 / 10);
}

}  // namespace
}  // namespace werkbank::assembly
