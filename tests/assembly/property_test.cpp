// Property tests over many random valid assemblies (seeded): print∘parse is the identity,
// every description has the same canonical form, relabelling identities keeps it, removing
// or swapping one part changes it, and the two isomorphism tests agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "random_assemblies.hpp"
#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

using testing_support::RandomAssemblies;

constexpr int kAssemblies = 300;

TEST(AssemblyProperties, PrintParseIsIdentity) {
  RandomAssemblies random(1);
  for (int i = 0; i < kAssemblies; ++i) {
    const Assembly a = random.complete(3 + i % 14);
    const std::string text = a.notation();
    auto back = parse_assembly(text);
    ASSERT_TRUE(back.ok()) << text << ": " << back.error().message;
    EXPECT_EQ(*back, a) << text;
    EXPECT_EQ(back->notation(), text);
    // The liaison lines parse back to the same graph too.
    const LiaisonGraph g = LiaisonGraph::from_assembly(a);
    auto g2 = LiaisonGraph::parse(g.print("\n"));
    ASSERT_TRUE(g2.ok()) << g.print("; ") << ": " << g2.error().message;
    EXPECT_EQ(*g2, g);
  }
}

TEST(AssemblyProperties, EveryDescriptionHasTheSameCanonicalForm) {
  RandomAssemblies random(2);
  int descriptions = 0;
  for (int i = 0; i < kAssemblies; ++i) {
    const Assembly a = random.complete(3 + i % 10);
    const std::string key = LiaisonGraph::from_assembly(a).canonical_key();
    DescribeOptions options;
    options.max_descriptions = 200;
    auto all = describe(a, options);
    ASSERT_FALSE(all.empty()) << a.notation();
    bool own = false;
    for (const Assembly& d : all) {
      EXPECT_EQ(LiaisonGraph::from_assembly(d).canonical_key(), key)
          << a.notation() << " vs " << d.notation();
      own = own || d == a;
    }
    EXPECT_TRUE(own || all.size() == options.max_descriptions) << a.notation();
    descriptions += static_cast<int>(all.size());
  }
  EXPECT_GT(descriptions, kAssemblies);  // assemblies with several bolts have several
}

TEST(AssemblyProperties, RelabellingIdentitiesKeepsTheCanonicalForm) {
  RandomAssemblies random(3);
  for (int i = 0; i < kAssemblies; ++i) {
    const Assembly a = random.complete(3 + i % 14);
    const LiaisonGraph g = LiaisonGraph::from_assembly(a);
    // New identities: a random permutation of numbers, per part.
    std::vector<int> ids(a.size());
    for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<int>(k) + 100;
    std::shuffle(ids.begin(), ids.end(), random.rng());
    std::size_t next = 0;
    auto b = relabel(a, [&](const Part& p) {
      Part q = p;
      q.id = std::to_string(ids[next++]);
      return q;
    });
    ASSERT_TRUE(b.ok()) << b.error().message;
    const LiaisonGraph h = LiaisonGraph::from_assembly(*b);
    EXPECT_EQ(h.canonical_key(), g.canonical_key()) << a.notation() << " / " << b->notation();
    EXPECT_EQ(h.canonical().print("; "), g.canonical_key());
    EXPECT_TRUE(isomorphic(g, h));
    EXPECT_TRUE(isomorphic_by_boost(g, h));
    // Lines in another order are the same graph as well.
    auto lines = g.line_texts();
    std::shuffle(lines.begin(), lines.end(), random.rng());
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    EXPECT_EQ(LiaisonGraph::parse(text)->canonical_key(), g.canonical_key());
  }
}

TEST(AssemblyProperties, RemovingOrSwappingOnePartChangesTheCanonicalForm) {
  RandomAssemblies random(4);
  int removed = 0, swapped = 0, reordered = 0;
  for (int i = 0; i < kAssemblies; ++i) {
    const Assembly a = random.complete(3 + i % 14);
    const LiaisonGraph g = LiaisonGraph::from_assembly(a);
    const std::string key = g.canonical_key();
    // Remove one part that sits on one line only (not a bolt).
    for (std::size_t l = 0; l < g.lines().size(); ++l) {
      for (std::size_t k = 1; k < g.lines()[l].size(); ++k) {
        const int v = g.lines()[l][k];
        int occurrences = 0;
        for (const auto& line : g.lines()) occurrences += std::count(line.begin(), line.end(), v);
        if (occurrences != 1) continue;
        std::vector<Part> parts = g.parts();
        auto lines = g.lines();
        lines[l].erase(lines[l].begin() + static_cast<long>(k));
        parts.erase(parts.begin() + v);
        for (auto& line : lines) {
          for (int& x : line) x -= x > v ? 1 : 0;
        }
        if (auto h = LiaisonGraph::make(parts, lines); h) {
          EXPECT_NE(h->canonical_key(), key) << g.print("; ");
          EXPECT_FALSE(isomorphic_by_boost(g, *h));
          ++removed;
        }
      }
    }
    // Swap one part for another kind (another colour or type).
    std::size_t target = random.rng()() % a.size();
    std::size_t index = 0;
    auto b = relabel(a, [&](const Part& p) {
      Part q = p;
      if (index++ == target) {
        if (q.type == "bar3") {
          q.type = "bar5";
        } else if (q.type == "bar5") {
          q.type = "bar7";
        } else if (q.colour == "red") {
          q.colour = "blue";
        } else if (q.type == "ring" || q.type == "socket") {
          q.type = q.type == "ring" ? "socket" : "ring";
          q.colour = q.type == "ring" ? "purple" : "ivory";
        } else {
          q.colour = "red";
        }
      }
      return q;
    });
    if (b) {
      const LiaisonGraph h = LiaisonGraph::from_assembly(*b);
      EXPECT_NE(h.canonical_key(), key) << a.notation() << " / " << b->notation();
      EXPECT_FALSE(isomorphic(g, h));
      EXPECT_FALSE(isomorphic_by_boost(g, h));
      ++swapped;
    }
    // Swap two neighbouring parts of different kinds on a line.
    for (std::size_t l = 0; l < g.lines().size(); ++l) {
      const auto& line = g.lines()[l];
      for (std::size_t k = 1; k + 1 < line.size(); ++k) {
        if (g.parts()[line[k]].kind() == g.parts()[line[k + 1]].kind()) continue;
        auto lines = g.lines();
        std::swap(lines[l][k], lines[l][k + 1]);
        if (auto h = LiaisonGraph::make(g.parts(), lines); h) {
          EXPECT_NE(h->canonical_key(), key) << g.print("; ");
          ++reordered;
        }
      }
    }
  }
  EXPECT_GT(removed, kAssemblies);
  EXPECT_GT(swapped, kAssemblies / 2);
  EXPECT_GT(reordered, kAssemblies / 2);
}

// 120 random 6-part assemblies and, for each, a copy parsed from its lines in another order
// (isomorphic by construction): 240 graphs, 28 680 pairs, of which the two tests must agree on
// every one — at least the 120 original/copy pairs are isomorphic, so "never isomorphic"
// cannot pass.
TEST(AssemblyProperties, CanonicalFormAgreesWithBoostOnRandomPairs) {
  RandomAssemblies random(5, /*with_ids=*/false);
  std::vector<LiaisonGraph> graphs;
  for (int i = 0; i < 120; ++i) graphs.push_back(LiaisonGraph::from_assembly(random.complete(6)));
  std::mt19937 shuffle(3);
  for (int i = 0; i < 120; ++i) {
    std::vector<std::string> lines;
    const std::string text = graphs[i].print("; ");
    for (std::size_t a = 0, b; a <= text.size(); a = b + 2) {
      b = std::min(text.find("; ", a), text.size());
      lines.push_back(text.substr(a, b - a));
    }
    std::reverse(lines.begin(), lines.end());
    std::shuffle(lines.begin(), lines.end(), shuffle);
    std::string joined;
    for (const auto& l : lines) joined += (joined.empty() ? "" : "; ") + l;
    auto copy = LiaisonGraph::parse(joined);
    ASSERT_TRUE(copy.ok()) << joined;
    graphs.push_back(*copy);
  }
  int same = 0, copies = 0;
  for (std::size_t i = 0; i < graphs.size(); ++i) {
    for (std::size_t j = i + 1; j < graphs.size(); ++j) {
      const bool mine = isomorphic(graphs[i], graphs[j]);
      ASSERT_EQ(mine, isomorphic_by_boost(graphs[i], graphs[j]))
          << graphs[i].print("; ") << " vs " << graphs[j].print("; ");
      same += mine;
      copies += mine && j == i + 120;
    }
  }
  std::cout << "  isomorphic pairs among 240 graphs (120 random 6-part assemblies and their "
               "copies): "
            << same << "\n";
  EXPECT_EQ(copies, 120);
  // The 4 isomorphic pairs among the originals occur 4 times each (original/copy on both
  // sides), beside the 120 original/copy pairs.
  EXPECT_EQ(same, 120 + 4 * 4);
}

TEST(AssemblyProperties, SymmetricAssemblyHasOneCanonicalForm) {
  // A 7-hole bar with seven identical (bolt cube) subassemblies: many automorphisms.
  std::string lines = "red-round-bolt - wood-bar7#1 - yellow-cube";
  for (int i = 0; i < 6; ++i) lines += "; blue-round-bolt - wood-bar7#1 - red-cube";
  auto big = LiaisonGraph::parse(lines);
  ASSERT_TRUE(big.ok()) << big.error().message;
  std::string shuffled = "blue-round-bolt - wood-bar7#9 - red-cube";
  for (int i = 0; i < 5; ++i) shuffled += "; blue-round-bolt - wood-bar7#9 - red-cube";
  shuffled += "; red-round-bolt - wood-bar7#9 - yellow-cube";
  EXPECT_EQ(big->canonical_key(), LiaisonGraph::parse(shuffled)->canonical_key());
  // Lines come in the order of their bolts' colour classes (kinds sorted: blue before red).
  EXPECT_EQ(big->canonical_key().substr(0, 41), "blue-round-bolt - wood-bar7#1 - red-cube;");
  EXPECT_EQ(big->canonical().lines().size(), 7u);
}

}  // namespace
}  // namespace werkbank::assembly
