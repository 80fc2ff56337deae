// Condensation recogniser (thesis Eq. 5.4-5.11, Fig. 5.4) and its model files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/activities/condensation.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"

using namespace werkbank::perception;

namespace {

// One feature, one parent of two children: a ramp up and a ramp down.
GestureModelSet tiny_models(int window = 3) {
  GestureModelSet m;
  m.name = "tiny";
  m.features = {"v"};
  m.parameters.samples = 500;
  m.parameters.window = window;
  m.children.push_back({"up", {{0}, {1}, {2}, {3}}, {1.0}, 1});
  m.children.push_back({"down", {{3}, {2}, {1}, {0}}, {1.0}, 1});
  m.parents.push_back({"updown", {0, 1}, {{0, 1}, {0, 0}}});
  return m;
}

}  // namespace

TEST(GestureModel, ConstructionSpecThresholdIsEq511) {
  auto spec = GestureModelSet::load_file(werkbank::data_file("gestures/construction.json"));
  ASSERT_TRUE(spec) << spec.error().message;
  EXPECT_EQ(spec->children.size(), 6u);
  EXPECT_EQ(spec->parents.size(), 3u);
  // Eq. 5.11 with R = 3 different final child models and S = 6: D_rec = 0.2 * 3 / 6 = 0.1.
  EXPECT_DOUBLE_EQ(spec->recognition_threshold(), 0.1);
  // Eq. 5.5: a_ij = 1 for j = i + 1, else 0.
  EXPECT_EQ(spec->parents[2].transitions, (std::vector<std::vector<double>>{{0, 1}, {0, 0}}));
  EXPECT_EQ(spec->parameters.samples, 3500);
}

TEST(GestureModel, ThresholdCountsSharedFinalChildOnce) {
  auto m = tiny_models();
  m.parents.push_back({"down only", {1}, {{0}}});
  // Two parents, both ending in "down": R = 1, S = 2 -> 0.2 * 1 / 2.
  EXPECT_DOUBLE_EQ(m.recognition_threshold(), 0.1);
}

TEST(GestureModel, RejectsBadFilesWithMessages) {
  EXPECT_FALSE(GestureModelSet::parse("{", "x.json"));
  auto r = GestureModelSet::parse(
      R"({"features":["v"],"children":["a"],"parents":[{"name":"p","children":["b"]}]})", "x.json");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("unknown child 'b'"), std::string::npos);
  auto bad = GestureModelSet::parse(
      R"({"features":["v"],"parameters":{"alpha":[1.2,1.5]},"children":["a"],"parents":[{"name":"p","children":["a"]}]})",
      "x.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("alpha"), std::string::npos);
}

TEST(GestureModel, RoundTripsThroughJson) {
  const auto m = tiny_models();
  auto back = GestureModelSet::parse(m.to_json(), "mem");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->children[1].mean, m.children[1].mean);
  EXPECT_EQ(back->parents[0].transitions, m.parents[0].transitions);
}

TEST(GestureModel, FuzzedFilesDoNotCrash) {
  std::mt19937 rng(5);
  const std::string base = tiny_models().to_json();
  for (int i = 0; i < 300; ++i) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 5);
    for (int e = 0; e < edits; ++e) s[rng() % s.size()] = static_cast<char>(32 + rng() % 95);
    auto r = GestureModelSet::parse(s, "fuzz");
    if (r) {
      EXPECT_TRUE(r->validate());
    }
  }
}

TEST(GestureModel, TrainingGivesMeanAndDeviation) {
  GestureModelSet spec = tiny_models();
  spec.children[0].mean.clear();
  spec.children[1].mean.clear();
  spec.parameters.sigma_min = 0.01;
  std::vector<FeatureExample> ex{{"up", "a", {{0}, {2}}},
                                 {"up", "b", {{2}, {4}}},
                                 {"down", "a", {{4}, {2}, {0}}},
                                 {"down", "b", {{4}, {2}, {0}}}};
  auto t = train_models(spec, ex);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->children[0].mean, (std::vector<std::vector<double>>{{1}, {3}}));
  // Per frame variance (n-1) is 2 at both frames: σ = √2.
  EXPECT_NEAR(t->children[0].sigma[0], std::sqrt(2.0), 1e-12);
  // Identical examples: σ clamped to σ_min.
  EXPECT_DOUBLE_EQ(t->children[1].sigma[0], 0.01);
  EXPECT_EQ(t->children[1].examples, 2);
  ex.pop_back();
  ex.pop_back();
  auto missing = train_models(spec, ex);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("'down'"), std::string::npos);
}

// "clusters": a gesture drawn in two ways (a circle clockwise and anticlockwise) gets one
// child model per way, both under parents named as the label; a cluster of one example joins
// its nearest; a label with fewer than 4 examples stays one model.
TEST(GestureModel, ClustersGiveOneMeanTrajectoryPerWayOfDrawing) {
  GestureModelSet spec;
  spec.name = "clustered";
  spec.features = {"vx", "vy"};
  spec.from_labels = true;
  spec.clusters = 3;
  std::vector<FeatureExample> ex;
  auto circle = [](double turn, double wobble) {
    std::vector<std::vector<double>> f;
    for (int t = 0; t < 16; ++t) {
      const double a = 2 * std::numbers::pi * t / 16;
      f.push_back({-std::sin(a) * 10 + wobble, turn * std::cos(a) * 10});
    }
    return f;
  };
  for (int k = 0; k < 3; ++k) ex.push_back({"circle", "a", circle(1, 0.1 * k)});
  for (int k = 0; k < 3; ++k) ex.push_back({"circle", "a", circle(-1, 0.1 * k)});
  ex.push_back({"circle", "a", circle(1, 0.5)});  // a fourth of the first way: 4 + 3
  for (int k = 0; k < 3; ++k)
    ex.push_back({"line", "a", std::vector<std::vector<double>>(8, {5, 0})});
  auto t = train_models(spec, ex);
  ASSERT_TRUE(t) << t.error().message;
  // circle: two ways (3 clusters asked; the third would have been one example), line: 3 examples.
  ASSERT_EQ(t->children.size(), 3u);
  EXPECT_EQ(t->children[0].name, "circle~1");
  EXPECT_EQ(t->children[1].name, "circle~2");
  EXPECT_EQ(t->children[2].name, "line");
  EXPECT_EQ(t->children[0].examples + t->children[1].examples, 7);
  EXPECT_EQ(std::min(t->children[0].examples, t->children[1].examples), 3);
  // The two means turn opposite ways: vy at the first frame is +10 and -10.
  EXPECT_NEAR(t->children[0].mean[0][1] * t->children[1].mean[0][1], -100.0, 1e-9);
  ASSERT_EQ(t->parents.size(), 3u);
  EXPECT_EQ(t->parents[0].name, "circle");
  EXPECT_EQ(t->parents[1].name, "circle");
  EXPECT_EQ(t->parents[2].name, "line");
  auto bad = GestureModelSet::parse(
      R"({"features":["vx","vy"],"clusters":0,"children":"labels","parents":[]})", "k0");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "k0: \"clusters\" must be at least 1");
}

TEST(GestureModel, ResamplesFramesLinearly) {
  const auto r = resample_frames({{0}, {10}}, 5);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_DOUBLE_EQ(r[1][0], 2.5);
  EXPECT_DOUBLE_EQ(r[4][0], 10);
}

TEST(Condensation, ObservationDensityIsEq59) {
  CondensationRecogniser rec(tiny_models(3));
  const double z[3] = {0, 1, 2};
  for (int i = 0; i < 3; ++i) (void)rec.step(std::span<const double>(&z[i], 1), i);
  Sample s;
  s.child = 0;
  s.phi = 2;
  s.rho = 1;
  s.alpha = 1;
  // A perfect fit: only the normaliser -log(√(2π) σ) remains.
  EXPECT_NEAR(rec.log_observation_density(s), -std::log(std::sqrt(2 * std::numbers::pi)), 1e-12);
  // α = 2: residuals 2-4, 1-2, 0-0 -> Σ = 5; exponent 5 / (2 σ² (w-1)) = 5/4.
  s.alpha = 2;
  EXPECT_NEAR(rec.log_observation_density(s), -std::log(std::sqrt(2 * std::numbers::pi)) - 1.25,
              1e-12);
  // φ = 1.5 interpolates the model: terms at 1.5 and 0.5 (the third, at -0.5, is before the
  // model's start): residuals 2-1.5, 1-0.5 -> 0.5, n = 2, exponent 0.5 / (2 (2-1)) = 0.25.
  s.alpha = 1;
  s.phi = 1.5;
  EXPECT_NEAR(rec.log_observation_density(s), -std::log(std::sqrt(2 * std::numbers::pi)) - 0.25,
              1e-12);
  EXPECT_DOUBLE_EQ(CondensationRecogniser::interpolate(rec.models().children[1], 0.25, 0), 2.75);
}

TEST(Condensation, InitialPhaseIsBiasedToSmallValues) {
  auto m = tiny_models();
  m.children[0].mean.assign(201, {0.0});
  m.children[1].mean.assign(201, {0.0});
  CondensationRecogniser rec(m);
  std::vector<double> phis;
  int first = 0;
  for (int i = 0; i < 20000; ++i) {
    const Sample s = rec.initial_sample();
    phis.push_back(s.phi);
    first += s.child == 0;
    EXPECT_GE(s.alpha, m.parameters.alpha_min);
    EXPECT_LE(s.rho, m.parameters.rho_max);
  }
  std::nth_element(phis.begin(), phis.begin() + 10000, phis.end());
  // φ = (1-√y)/√y with y ~ U[0,1]: median at y = 1/2, φ = √2 - 1 = 0.414.
  EXPECT_NEAR(phis[10000], std::sqrt(2.0) - 1, 0.02);
  EXPECT_NEAR(first / 20000.0, 0.5, 0.02);  // µ uniform
}

TEST(Condensation, ReinitialisesAfterThreeBoundViolations) {
  auto m = tiny_models();
  m.parameters.sigma_alpha = 1e6;  // every new α falls outside [0.7, 1.3]
  CondensationRecogniser rec(m);
  Sample s;
  s.child = 0;
  s.phi = 0;
  EXPECT_TRUE(rec.predict(s));
  EXPECT_EQ(s.violations, 1);
  EXPECT_TRUE(s.alpha == 0.7 || s.alpha == 1.3);  // limited to the interval
  EXPECT_TRUE(rec.predict(s));
  EXPECT_FALSE(rec.predict(s));  // third consecutive violation: initialise anew
}

TEST(Condensation, ChildModelsFollowTransitionsAndEndTheParent) {
  auto m = tiny_models();
  m.parameters.sigma_phi = 0;
  m.parameters.sigma_alpha = 0;
  m.parameters.sigma_rho = 0;
  CondensationRecogniser rec(m);
  Sample s;
  s.child = 0;
  s.stage = 0;
  s.phi = 2.5;
  s.rho = 1.0;
  ASSERT_TRUE(rec.predict(s));  // φ = 3.5 >= φ_max = 3: a_12 = 1 leads to "down"
  EXPECT_EQ(s.stage, 1);
  EXPECT_EQ(s.child, 1);
  EXPECT_DOUBLE_EQ(s.phi, 0.5);
  s.phi = 2.5;
  EXPECT_FALSE(rec.predict(s));  // end of the last child model: a new sample
}

TEST(Condensation, EndProbabilityIsEq510AndRecognisesTheParent) {
  auto m = tiny_models(3);
  m.children[0].mean = {{0}, {1}, {2}, {3}, {4}, {5}, {6}, {7}};
  m.children[1].mean = {{7}, {6}, {5}, {4}, {3}, {2}, {1}, {0}};
  m.children[0].sigma = m.children[1].sigma = {0.5};
  m.parents = {{"up", {0}, {{0}}}, {"down", {1}, {{0}}}};
  m.parameters.samples = 2000;
  CondensationRecogniser rec(m);
  std::vector<Recognition> all;
  for (int t = 0; t < 8; ++t) {
    const double z = t;
    for (auto& r : rec.step(std::span<const double>(&z, 1), t)) all.push_back(r);
    // Eq. 5.10 recomputed from the samples: Σ π over samples of µ with φ > 0.9 φ_max.
    double pe[2] = {0, 0};
    for (size_t i = 0; i < rec.samples().size(); ++i)
      if (rec.samples()[i].phi > 0.9 * 7) pe[rec.samples()[i].child] += rec.weights()[i];
    EXPECT_NEAR(rec.child_end_probabilities()[0], pe[0], 1e-12);
    EXPECT_NEAR(rec.parent_end_probabilities()[1], pe[1], 1e-12);
  }
  EXPECT_GT(rec.parent_end_probabilities()[0], rec.threshold());
  EXPECT_LT(rec.parent_end_probabilities()[1], rec.threshold());
  const auto it = std::find_if(all.begin(), all.end(),
                               [](const Recognition& r) { return r.is_parent && r.name == "up"; });
  ASSERT_NE(it, all.end());
  EXPECT_GT(it->end_probability, rec.threshold());
  EXPECT_NEAR(it->alpha, 1.0, 0.2);
  EXPECT_GT(it->phi, 0.9 * 7);
}

TEST(Condensation, SameSeedSameOutputOtherSeedOther) {
  auto m = tiny_models();
  CondensationRecogniser a(m), b(m);
  b.reset(m.parameters.seed);
  for (int t = 0; t < 6; ++t) {
    const double z = t % 4;
    (void)a.step(std::span<const double>(&z, 1), t);
    (void)b.step(std::span<const double>(&z, 1), t);
  }
  EXPECT_EQ(a.weights(), b.weights());
  b.reset(99);
  for (int t = 0; t < 6; ++t) {
    const double z = t % 4;
    (void)b.step(std::span<const double>(&z, 1), t);
  }
  EXPECT_NE(a.weights(), b.weights());
}

TEST(Condensation, ResamplingKeepsTheFreshFraction) {
  auto m = tiny_models();
  m.parameters.sigma_alpha = m.parameters.sigma_rho = m.parameters.sigma_phi = 0;
  m.parameters.alpha_min = m.parameters.alpha_max = 1.0;
  m.parameters.rho_min = m.parameters.rho_max = 1.0;
  CondensationRecogniser rec(m);
  const double z0 = 0, z1 = 1;
  (void)rec.step(std::span<const double>(&z0, 1), 0);
  (void)rec.step(std::span<const double>(&z1, 1), 1);
  // Without noise a propagated sample's φ = φ_prev + 1 is at least 1; a fresh one (10 %) is
  // drawn from the initial distribution, which puts ~59 % of them below 1 (y > 1/4).
  int below = 0;
  for (const auto& s : rec.samples()) below += s.phi < 1.0 && s.child == 0 && s.stage == 0;
  const int fresh = 50;
  EXPECT_GT(below, 0);
  EXPECT_LE(below, fresh);
}

// The update computes Eq. 5.9 four samples at a time when the CPU has AVX2 (5 and 2
// features; other counts one by one): every weight is, to the bit, the one that
// log_observation_density gives sample by sample, for windows cut by the model's start and
// samples at the model's end.
TEST(Condensation, TheWeightsAreEq59SampleBySampleToTheBit) {
  for (const int features : {5, 2, 3}) {
    GestureModelSet m;
    m.name = "random";
    for (int j = 0; j < features; ++j) m.features.push_back("f" + std::to_string(j));
    m.parameters.samples = 403;  // not a multiple of 4
    m.parameters.window = 10;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> value(-3, 3), sigma(0.5, 2);
    for (int c = 0; c < 3; ++c) {
      ChildModel child{"c" + std::to_string(c), {}, {}, 1};
      for (int t = 0; t < 8 + 5 * c; ++t) {
        child.mean.emplace_back();
        for (int j = 0; j < features; ++j) child.mean.back().push_back(value(rng));
      }
      for (int j = 0; j < features; ++j) child.sigma.push_back(sigma(rng));
      m.children.push_back(child);
    }
    m.parents.push_back({"p", {0, 1, 2}, {{0, 1, 0}, {0, 0, 1}, {0, 0, 0}}});
    CondensationRecogniser rec(m);
    long compared = 0;
    for (int step = 0; step < 30; ++step) {
      std::vector<double> z;
      for (int j = 0; j < features; ++j) z.push_back(value(rng));
      rec.step(z, step / 25.0);
      std::vector<double> log_w;
      double best = -INFINITY;
      for (const auto& s : rec.samples()) {
        log_w.push_back(rec.log_observation_density(s));
        best = std::max(best, log_w.back());
      }
      double total = 0;
      for (auto& w : log_w) total += (w = std::exp(w - best));
      ASSERT_EQ(rec.weights().size(), log_w.size());
      for (size_t i = 0; i < log_w.size(); ++i, ++compared)
        ASSERT_EQ(rec.weights()[i], log_w[i] / total)
            << features << " features, step " << step << ", sample " << i;
    }
    EXPECT_EQ(compared, 30 * 403);
  }
}
