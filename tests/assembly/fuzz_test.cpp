// Hostile input for every parser of assembly/: random and mutated texts must give a value or
// an error, never a crash; whatever parses prints back to text that parses to the same.
#include <gtest/gtest.h>

#include <random>

#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/recognition.hpp"

namespace werkbank::assembly {
namespace {

const std::vector<std::string> kSeeds = {
    "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))",
    "(bolt#3 misc:(bolt:(bolt#1 rhomb-nut) bar5 nut:(bolt#2 cube#1)) cube#2)",
    "[red-round-bolt wood-bar3 purple-ring]",
    "(bolt misc@bar3#2:(bolt bar3#1 bar3#2 cube) cube)",
    "bolt#1 - rhomb-nut - bar5#x - cube#1\nbolt#2 - cube#1\nbolt#3 - bar5#x - cube#2",
    "ASSEMBLY 4: ASSEMBLY 1 - ASSEMBLY 2\nASSEMBLY 1: bolt#1 - rhomb-nut\nASSEMBLY 2: bolt#2 - "
    "bar5 - cube#1",
    "pick red-round-bolt\npick bar3\nput\npick cube\nscrew\nplace airplane\n",
    "{\"parts\":[{\"type\":\"round-bolt\",\"colour\":\"red\",\"x\":0,\"y\":0,\"axis\":[1,0]},"
    "{\"type\":\"cube\",\"x\":1,\"y\":0}]}",
};

const std::string kAlphabet = "()[]:@#- \n;bolt-misc-nut-cube-bar3-rhomb-red-wood{}\",01234";

std::string mutate(std::string s, std::mt19937& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    const char c = kAlphabet[rng() % kAlphabet.size()];
    switch (rng() % 4) {
      case 0:
        s.insert(s.begin() + static_cast<long>(at), c);
        break;
      case 1:
        if (at < s.size()) s.erase(s.begin() + static_cast<long>(at));
        break;
      case 2:
        if (at < s.size()) s[at] = c;
        break;
      default:
        if (!s.empty()) s = s.substr(0, at) + s.substr(rng() % s.size());
        break;
    }
  }
  return s;
}

std::string random_text(std::mt19937& rng) {
  std::string s;
  const int n = static_cast<int>(rng() % 60);
  for (int i = 0; i < n; ++i)
    s += static_cast<char>(rng() % 3 == 0 ? rng() % 256 : kAlphabet[rng() % kAlphabet.size()]);
  return s;
}

TEST(AssemblyFuzz, ParsersNeverCrashAndRoundTripWhatTheyAccept) {
  std::mt19937 rng(424242);
  int accepted = 0;
  for (int i = 0; i < 6000; ++i) {
    const std::string text =
        i % 3 == 0 ? random_text(rng) : mutate(kSeeds[rng() % kSeeds.size()], rng);
    auto parsed = parse_notation(text);
    if (parsed) {
      ++accepted;
      const std::string printed = parsed.assembly->notation();
      auto again = parse_assembly(printed);
      ASSERT_TRUE(again.ok()) << text << " -> " << printed;
      EXPECT_EQ(again->notation(), printed);
      (void)LiaisonGraph::from_assembly(*parsed.assembly).canonical_key();
    } else {
      EXPECT_GE(parsed.error.column, 1) << text;
      EXPECT_LE(parsed.error.column, static_cast<int>(text.size()) + 1) << text;
    }
    auto g = LiaisonGraph::parse(text, "fuzz");
    if (g) {
      auto again = LiaisonGraph::parse(g->print("\n"));
      ASSERT_TRUE(again.ok()) << text;
      EXPECT_EQ(again->canonical_key(), g->canonical_key());
    }
    auto process = parse_process(text, "fuzz");
    if (process) {
      if (g) (void)fuse(*g, *process);
    }
    auto plan = parse_plan(text, "fuzz");
    if (plan) {
      auto again = parse_plan(print_plan(*plan));
      ASSERT_TRUE(again.ok()) << text;
      EXPECT_EQ(again->steps, plan->steps);
    }
    if (auto cluster = parse_cluster(text, "fuzz")) (void)recognise(*cluster);
  }
  EXPECT_GT(accepted, 20);  // the accepting paths are reached too
}

}  // namespace
}  // namespace werkbank::assembly
