// The canonical form under hostile input (issue 33): symmetric and disconnected graphs
// within a time bound, the same keys as the search before for connected graphs, and the
// components of a disconnected graph canonised separately.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "random_assemblies.hpp"
#include "symmetric_graphs.hpp"
#include "werkbank/assembly/canonical_form.hpp"

namespace werkbank::assembly {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

LiaisonGraph parsed(const std::string& text) {
  auto g = LiaisonGraph::parse(text);
  EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
  return g.ok() ? g.value() : LiaisonGraph{};
}

std::string shuffled_text(const LiaisonGraph& g, std::mt19937& rng) {
  auto lines = g.line_texts();
  std::shuffle(lines.begin(), lines.end(), rng);
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

// The stored keys (databases, golden files, the thesis figures' tests) must not change:
// for connected graphs the key is the one the complete search gave before.
TEST(CanonicalLimits, ConnectedKeysAreTheKeysOfTheSearchBefore) {
  testing_support::RandomAssemblies random(33, false);
  std::mt19937 rng(33);
  int compared = 0;
  for (int i = 0; i < 600; ++i) {
    const LiaisonGraph g = LiaisonGraph::from_assembly(random.grown(2 + i % 40));
    ASSERT_EQ(component_count(g), 1u);
    const auto before = canonical_key_by_complete_search(g, 100000);
    if (!before) continue;
    ++compared;
    const std::string key = g.canonical_key();
    EXPECT_EQ(key, *before) << g.print("; ");
    EXPECT_EQ(g.canonical().print("; "), key);
    EXPECT_EQ(parsed(shuffled_text(g, rng)).canonical_key(), key);
  }
  EXPECT_GE(compared, 590);
}

TEST(CanonicalLimits, TheKeyOfTheFigure25AssemblyIsUnchanged) {
  const auto g = parse_structure("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))");
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->canonical_key(), *canonical_key_by_complete_search(*g, 1000));
}

TEST(CanonicalLimits, ComponentsAreCountedByTheirLines) {
  EXPECT_EQ(component_count(LiaisonGraph{}), 0u);
  EXPECT_EQ(component_count(
                parsed("red-round-bolt - wood-bar3#1; red-round-bolt - wood-bar3#1 - yellow-cube")),
            1u);
  EXPECT_EQ(component_count(parsed(symmetric_graphs::separate_bars(10, 7))), 10u);
}

// A disconnected graph: its components sorted by their own keys, the shared parts of each
// kind numbered on from one component to the next; the key reads back as the same graph.
TEST(CanonicalLimits, DisconnectedGraphsAreCanonisedComponentByComponent) {
  const auto g = parsed(
      "red-round-bolt - wood-bar3#7 - yellow-cube\n"
      "red-round-bolt - wood-bar3#7\n"
      "blue-round-bolt - wood-bar3#2 - yellow-cube\n"
      "blue-round-bolt - wood-bar3#2\n");
  EXPECT_EQ(g.canonical_key(),
            "blue-round-bolt - wood-bar3#1; blue-round-bolt - wood-bar3#1 - yellow-cube; "
            "red-round-bolt - wood-bar3#2; red-round-bolt - wood-bar3#2 - yellow-cube");
  testing_support::RandomAssemblies random(34, false);
  std::mt19937 rng(34);
  for (int i = 0; i < 100; ++i) {
    std::string text;
    for (int k = 0; k < 3; ++k) {
      // Identities made distinct per component (bar3#1 -> bar3#k01).
      for (std::string line :
           LiaisonGraph::from_assembly(random.grown(2 + (i + k) % 12)).line_texts()) {
        for (std::size_t at = line.find('#'); at != std::string::npos; at = line.find('#', at + 3))
          line.insert(at + 1, std::to_string(k) + "0");
        text += line + "\n";
      }
    }
    const auto graph = parsed(text);
    const std::string key = graph.canonical_key();
    EXPECT_EQ(parsed(shuffled_text(graph, rng)).canonical_key(), key) << text;
    const auto back = parsed(key);
    EXPECT_TRUE(isomorphic_by_boost(back, graph)) << key;
    EXPECT_EQ(back.canonical_key(), key);
    EXPECT_EQ(graph.canonical().print("; "), key);
  }
}

// The probe's graphs ran for 30 s to over a minute; the bound leaves room for a loaded
// machine and the sanitizer build (each takes milliseconds in a release build:
// bench/assembly_canonical.cpp).
struct SymmetricCase {
  const char* name;
  std::string text;
  std::size_t components;
};

TEST(CanonicalLimits, SymmetricGraphsOfTwoHundredBarsTakeLessThanTwoSeconds) {
  const std::vector<SymmetricCase> cases = {
      {"200 separate bar7 with 7 bolts each", symmetric_graphs::separate_bars(200, 7), 200},
      {"20 separate bar7 with 7 bolts each", symmetric_graphs::separate_bars(20, 7), 20},
      {"a chain of 200 bar7, 5 free bolts on each", symmetric_graphs::bar_chain(200, 5), 1},
      {"a ring of 200 bar3 with a middle bolt each", symmetric_graphs::bar_ring(200), 1}};
  for (const auto& c : cases) {
    const auto g = parsed(c.text);
    EXPECT_EQ(component_count(g), c.components) << c.name;
    const auto start = Clock::now();
    const std::string key = g.canonical_key();
    const double ms = milliseconds_since(start);
    EXPECT_LT(ms, 2000.0) << c.name;
    EXPECT_EQ(parsed(key).canonical_key(), key) << c.name;
  }
}

TEST(CanonicalLimits, ASymmetricChainHasTheKeyOfTheSearchBefore) {
  // Small enough for the search before (a few thousand nodes), symmetric all the same.
  const auto g = parsed(symmetric_graphs::bar_chain(6, 2));
  const auto before = canonical_key_by_complete_search(g, 2000000);
  ASSERT_TRUE(before.has_value());
  EXPECT_EQ(g.canonical_key(), *before);
  const auto ring = parsed(symmetric_graphs::bar_ring(40));
  const auto ring_before = canonical_key_by_complete_search(ring, 2000000);
  ASSERT_TRUE(ring_before.has_value());
  EXPECT_EQ(ring.canonical_key(), *ring_before);
}

}  // namespace
}  // namespace werkbank::assembly
