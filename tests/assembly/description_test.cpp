// Structural descriptions: Fig. 2.5 and a brute-force check of completeness.
#include "werkbank/assembly/description.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

const char* kFig25a = "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
const char* kFig25b = "(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))";
const char* kFig25c = "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)";

std::set<std::string> described(const std::string& text) {
  auto a = parse_assembly(text);
  EXPECT_TRUE(a.ok()) << text;
  const LiaisonGraph g = LiaisonGraph::from_assembly(*a);
  std::set<std::string> out;
  for (const Assembly& d : describe(*a)) {
    EXPECT_EQ(LiaisonGraph::from_assembly(d), g) << d.notation();
    out.insert(d.notation());
  }
  return out;
}

TEST(Describe, Fig25ListsAllThreeDescriptions) {
  auto all = described(kFig25a);
  EXPECT_TRUE(all.count(kFig25a));
  EXPECT_TRUE(all.count(kFig25b));
  EXPECT_TRUE(all.count(kFig25c));
  // Every description of every description is the same set.
  EXPECT_EQ(described(kFig25b), all);
  EXPECT_EQ(described(kFig25c), all);
  for (const auto& d : all) std::cout << "  " << d << "\n";
}

// Independent brute force: every text the grammar can write over the graph's parts (every
// order, every grouping into subassemblies, every role and function part), kept when it
// parses and has the graph's liaison graph. Only the part functions prune the search.
std::set<std::string> brute_force(const LiaisonGraph& g) {
  const int n = static_cast<int>(g.size());
  struct Text {
    std::string text;
    std::vector<Part> parts;
  };
  std::map<unsigned, std::vector<Text>> memo;  // complete assemblies over a part set
  auto function = [](const Part& p) { return function_of(p); };
  std::function<std::vector<Text>(unsigned, bool)> texts = [&](unsigned set, bool complete) {
    if (complete) {
      if (auto it = memo.find(set); it != memo.end()) return it->second;
    }
    std::vector<Text> out;
    std::function<void(unsigned, std::vector<std::string>)> extend =
        [&](unsigned rest, std::vector<std::string> elements) {
          if (rest == 0) {
            if (elements.size() < 2) return;
            std::string t = complete ? "(" : "[";
            for (std::size_t i = 0; i < elements.size(); ++i) t += (i ? " " : "") + elements[i];
            t += complete ? ")" : "]";
            if (auto a = parse_assembly(t)) out.push_back({t, a->parts()});
            return;
          }
          for (unsigned block = rest; block != 0; block = (block - 1) & rest) {
            if (block == set) continue;  // an assembly has at least two components
            const bool first = elements.empty();
            const bool last = (rest & ~block) == 0;
            const PartFunction wanted = first                ? PartFunction::bolt
                                        : (complete && last) ? PartFunction::nut
                                                             : PartFunction::misc;
            const std::string role = first ? "bolt" : (complete && last) ? "nut" : "misc";
            if (__builtin_popcount(block) == 1) {
              const Part& p = g.parts()[__builtin_ctz(block)];
              if (function(p) != wanted) continue;
              auto e = elements;
              e.push_back(to_string(p));
              extend(rest & ~block, std::move(e));
              continue;
            }
            for (const Text& sub : texts(block, true)) {
              for (std::size_t k = 0; k < sub.parts.size(); ++k) {
                if (function(sub.parts[k]) != wanted) continue;
                auto e = elements;
                e.push_back(role + "@" + std::to_string(k + 1) + ":" + sub.text);
                extend(rest & ~block, std::move(e));
              }
            }
          }
        };
    extend(set, {});
    if (complete) memo[set] = out;
    return out;
  };
  std::set<std::string> out;
  const unsigned all = (1u << n) - 1;
  for (bool complete : {true, false}) {
    for (const Text& t : texts(all, complete)) {
      auto a = parse_assembly(t.text);
      if (a && LiaisonGraph::from_assembly(*a) == g) out.insert(a->notation());
    }
  }
  return out;
}

TEST(Describe, MatchesBruteForceOnSmallAssemblies) {
  for (const char* text :
       {"(bolt#1 bar3#1 cube#1)", "(bolt#1 misc:(bolt#2 bar3#1 cube#2) cube#1)",
        "(bolt#1 misc:(bolt#2 bar3#1 cube#2) nut:(bolt#3 cube#3))",
        "(bolt#3 misc:(bolt:(bolt#1 rhomb-nut#1) bar5#1 nut:(bolt#2 cube#1)) cube#2)",
        "[bolt#1 misc:(bolt#2 bar3#1 cube#1) ring#1]", kFig25a}) {
    auto a = parse_assembly(text);
    ASSERT_TRUE(a.ok()) << text << ": " << a.error().message;
    const LiaisonGraph g = LiaisonGraph::from_assembly(*a);
    std::set<std::string> mine;
    for (const Assembly& d : describe(g)) mine.insert(d.notation());
    EXPECT_EQ(mine, brute_force(g)) << text;
    std::set<std::string> own;
    for (const Assembly& d : describe(*a)) own.insert(d.notation());
    EXPECT_TRUE(own.count(a->notation())) << text;
    EXPECT_EQ(own.size(), mine.size()) << text;
  }
}

}  // namespace
}  // namespace werkbank::assembly
