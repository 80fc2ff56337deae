// The generated symbolic sessions (session_generator.hpp): valid plans whose ground truth
// is their run on the two-hand model, deterministic for a seed.
#include "werkbank/sim/session_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::sim {
namespace {

using reasoning::run_plan;
using reasoning::to_json_line;

TEST(SessionGenerator, MakesValidPlansWhoseTruthIsTheirRun) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    std::mt19937 rng(seed);
    auto s = generate_session(rng, GeneratorOptions{});
    auto run = run_plan(s.plan);
    ASSERT_TRUE(run.ok()) << run.failure;
    ASSERT_EQ(s.truth.size(), s.plan.steps.size());
    EXPECT_EQ(s.plan.steps.back().kind, assembly::StepKind::place);
    EXPECT_FALSE(s.frames.empty());
  }
}

TEST(SessionGenerator, IsDeterministicForASeed) {
  std::mt19937 a(9), b(9);
  auto x = generate_session(a, GeneratorOptions{});
  auto y = generate_session(b, GeneratorOptions{});
  ASSERT_EQ(x.frames.size(), y.frames.size());
  EXPECT_EQ(to_json_line(x.frames.back()), to_json_line(y.frames.back()));
}

TEST(SessionGenerator, ComparesDetectedEventsByKindAndSubjectKind) {
  reasoning::ActionEvent pick;
  pick.kind = reasoning::ActionKind::pick;
  pick.subject = "red-round-bolt#3";
  EXPECT_EQ(comparable(pick).subject, "red-round-bolt");
  pick.subject = "(red-round-bolt#3 wood-bar3#1 yellow-cube#2)";
  EXPECT_EQ(comparable(pick).subject, "assembly");
  reasoning::ActionEvent put;
  put.kind = reasoning::ActionKind::put;
  put.subject = "red-round-bolt#3";
  EXPECT_EQ(comparable(put).subject, "");
  EXPECT_FALSE(comparable(pick) == comparable(put));
}

// The hand is part of the comparable form (issue 28): a pick into the wrong hand is another
// action; a `new` has no hand.
TEST(SessionGenerator, ComparesTheHandToo) {
  reasoning::ActionEvent left, right;
  left.kind = right.kind = reasoning::ActionKind::pick;
  left.subject = right.subject = "red-round-bolt#3";
  left.hand = reasoning::Hand::left;
  right.hand = reasoning::Hand::right;
  EXPECT_EQ(comparable(left).hand, reasoning::Hand::left);
  EXPECT_FALSE(comparable(left) == comparable(right));
  reasoning::ActionEvent added;
  added.kind = reasoning::ActionKind::new_part;
  added.subject = "red-round-bolt#3";
  added.hand = reasoning::Hand::left;  // ignored: nothing holds a new part
  EXPECT_FALSE(comparable(added).hand.has_value());
}

// --- issue 28: symbolic noise with memory ---------------------------------------------------

// Noise of one kind only (every other rate 0, no jitter): `set` turns it on.
template <typename Set>
GeneratedSession with_noise(unsigned seed, Set set) {
  GeneratorOptions o;
  o.noise = NoiseOptions{}.scaled(0);
  set(o.noise);
  std::mt19937 rng(seed);
  return generate_session(rng, o);
}

// The label each position shows without noise (the same seed draws the same plan and table).
std::string truth_at(const GeneratedSession& clean, size_t frame, const reasoning::TableObject& o) {
  for (const auto& c : clean.frames[frame].objects)
    if (std::hypot(c.position.x - o.position.x, c.position.y - o.position.y) < 1e-9)
      return c.colour + "-" + c.type;
  return "";
}

TEST(SessionGenerator, NoiseWithMemoryIsOffByDefault) {
  const NoiseOptions n;
  EXPECT_EQ(n.misread_rate, 0);
  EXPECT_EQ(n.long_occlusion_rate, 0);
  EXPECT_EQ(n.merge_rate, 0);
  const auto m = NoiseOptions::with_memory().scaled(2);
  EXPECT_DOUBLE_EQ(m.misread_rate, 0.04);
  EXPECT_DOUBLE_EQ(m.long_occlusion_rate, 0.02);
  EXPECT_DOUBLE_EQ(m.merge_rate, 0.2);
  EXPECT_DOUBLE_EQ(m.misread_max, 4.0);  // durations stay
}

// A misread lasts seconds with one label (not i.i.d. per image), and some are colour errors.
TEST(SessionGenerator, AMisreadLastsSecondsAndMayBeAColourError) {
  const auto clean = with_noise(4, [](NoiseOptions&) {});
  const auto noisy = with_noise(4, [](NoiseOptions& n) { n.misread_rate = 0.5; });
  ASSERT_EQ(clean.frames.size(), noisy.frames.size());
  std::map<std::pair<double, double>, std::pair<std::string, int>> run;  // position: label, images
  int longest = 0, colour_errors = 0, type_errors = 0;
  for (size_t f = 0; f < noisy.frames.size(); ++f) {
    for (const auto& o : noisy.frames[f].objects) {
      const std::string truth = truth_at(clean, f, o), seen = o.colour + "-" + o.type;
      auto& [label, images] = run[{o.position.x, o.position.y}];
      if (seen == truth) {
        images = 0;
        continue;
      }
      images = label == seen ? images + 1 : 1;
      label = seen;
      longest = std::max(longest, images);
      (truth.substr(truth.find('-')) == seen.substr(seen.find('-')) ? colour_errors
                                                                    : type_errors)++;
    }
  }
  // Seed 4 at 0.5 misreads per part and second: the longest misread lasts 36 images (3.6 s);
  // 21 misread images are of another colour, 151 of another type.
  EXPECT_EQ(longest, 36);
  EXPECT_EQ(colour_errors, 21);
  EXPECT_EQ(type_errors, 151);
}

// A long occlusion hides a part on the table for longer than T_skip (1.2 s: 12 images).
TEST(SessionGenerator, LongOcclusionsOutlastTSkip) {
  const auto clean = with_noise(4, [](NoiseOptions&) {});
  const auto noisy = with_noise(4, [](NoiseOptions& n) { n.long_occlusion_rate = 0.3; });
  ASSERT_EQ(clean.frames.size(), noisy.frames.size());
  std::map<std::pair<double, double>, int> missing;
  int longest = 0;
  for (size_t f = 0; f < clean.frames.size(); ++f)
    for (const auto& c : clean.frames[f].objects) {
      bool seen = false;
      for (const auto& o : noisy.frames[f].objects)
        seen = seen || (o.position.x == c.position.x && o.position.y == c.position.y);
      int& m = missing[{c.position.x, c.position.y}];
      m = seen ? 0 : m + 1;
      longest = std::max(longest, m);
    }
  EXPECT_EQ(longest, 30);  // 3.0 s, against T_skip 1.2 s
}

// Touching parts (a placed assembly's row, 30 mm apart) are reported as one at their middle.
TEST(SessionGenerator, TouchingPartsAreMerged) {
  const auto clean = with_noise(4, [](NoiseOptions&) {});
  const auto noisy = with_noise(4, [](NoiseOptions& n) { n.merge_rate = 2; });
  ASSERT_EQ(clean.frames.size(), noisy.frames.size());
  int merged_images = 0, at_a_middle = 0;
  for (size_t f = 0; f < clean.frames.size(); ++f) {
    const auto& c = clean.frames[f].objects;
    const auto& o = noisy.frames[f].objects;
    if (o.size() < c.size()) ++merged_images;
    for (const auto& x : o)
      if (truth_at(clean, f, x).empty()) ++at_a_middle;
  }
  EXPECT_EQ(merged_images, 36);  // images with fewer detections than parts
  EXPECT_EQ(at_a_middle, 52);    // detections where no part lies: at two parts' middle
}

}  // namespace
}  // namespace werkbank::sim
