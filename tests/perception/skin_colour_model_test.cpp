// Skin colour (thesis Ch. 4): Eq. 4.1-4.15 with concrete values, locus fitting, parsers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "werkbank/perception/skin/skin_locus.hpp"
#include "werkbank/perception/skin/skin_model.hpp"

namespace werkbank::perception {
namespace {

TEST(SkinColour, ChromaticityEq41) {
  const Chromaticity c = chromaticity(200, 150, 50);
  EXPECT_DOUBLE_EQ(c.r, 0.5);
  EXPECT_DOUBLE_EQ(c.g, 0.375);
  const Chromaticity black = chromaticity(0, 0, 0);
  EXPECT_DOUBLE_EQ(black.r, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(black.g, 1.0 / 3.0);
}

TEST(SkinColour, ThesisLocusEq45To47) {
  const SkinLocus l = SkinLocus::thesis();
  // F_u(0.4) = -5.05*0.16 + 3.71*0.4 - 0.32 = 0.356; F_d(0.4) = -0.104 + 0.02 + 0.36 = 0.276.
  EXPECT_NEAR(l.upper()(0.4), 0.356, 1e-12);
  EXPECT_NEAR(l.lower()(0.4), 0.276, 1e-12);
  EXPECT_TRUE(l.in_locus(0.4, 0.30));
  EXPECT_FALSE(l.in_locus(0.4, 0.36));
  EXPECT_FALSE(l.in_locus(0.4, 0.27));
  // The curves meet at r = 0.280 and 0.552 (docs/methods.md).
  const auto x = l.crossings();
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0], 0.2802, 5e-4);
  EXPECT_NEAR(x[1], 0.5517, 5e-4);
  EXPECT_FALSE(l.in_locus(0.25, 0.33));
  EXPECT_FALSE(l.in_locus(0.60, 0.30));
}

TEST(SkinColour, WhitePointExcludedEq48And49) {
  const SkinLocus l = SkinLocus::thesis();
  // The white point lies inside the two curves (F_d(1/3) = 0.3046 < 1/3 < F_u(1/3) = 0.3554)...
  EXPECT_TRUE(l.in_locus(1.0 / 3.0, 1.0 / 3.0));
  EXPECT_TRUE(l.is_white(1.0 / 3.0, 1.0 / 3.0));
  // ...so Eq. 4.9 removes it; just outside the box (r = 0.34) the pixel is skin-like again.
  EXPECT_FALSE(l.contains(1.0 / 3.0, 1.0 / 3.0));
  EXPECT_TRUE(l.contains(0.340, 0.333));
  EXPECT_FALSE(l.is_white(0.327, 0.333));  // the bounds are strict
  EXPECT_FALSE(l.contains(chromaticity(128, 128, 128)));
}

TEST(SkinColour, LocusFileRoundTripAndErrors) {
  const SkinLocus l({-4.0, 3.0, -0.2}, {-0.5, 0.1, 0.3}, WhiteBox{0.32, 0.34, 0.32, 0.34}, "x");
  auto back = SkinLocus::from_json_text(l.to_json_text(), "mem");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_DOUBLE_EQ(back->upper().a, -4.0);
  EXPECT_DOUBLE_EQ(back->lower().c, 0.3);
  EXPECT_DOUBLE_EQ(back->white().r_max, 0.34);
  auto bad =
      SkinLocus::from_json_text(R"({"upper":{"a":1,"b":2},"lower":{"a":1,"b":2,"c":3}})", "f.json");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "f.json: upper: 'c' must be a number");
  auto box =
      SkinLocus::from_json_text(R"({"upper":{"a":1,"b":2,"c":3},"lower":{"a":1,"b":2,"c":3},)"
                                R"("white":{"r_min":0.4,"r_max":0.3,"g_min":0.3,"g_max":0.4}})",
                                "f.json");
  ASSERT_FALSE(box);
  EXPECT_NE(box.error().message.find("r_min < r_max"), std::string::npos);
}

TEST(SkinColour, LocusParserSurvivesHostileInput) {
  std::mt19937 rng(11);
  const std::string good = SkinLocus::thesis().to_json_text();
  for (int i = 0; i < 2000; ++i) {
    std::string s = good;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const auto pos = rng() % (s.size() + 1);
      switch (rng() % 3) {
        case 0:
          s.insert(pos, 1, static_cast<char>(rng() % 256));
          break;
        case 1:
          if (pos < s.size()) s.erase(pos, 1);
          break;
        default:
          if (pos < s.size()) s[pos] = "{}[]\":,0-e."[rng() % 11];
      }
    }
    auto r = SkinLocus::from_json_text(s, "fuzz");
    if (r) {
      EXPECT_TRUE(std::isfinite(r->upper()(0.4)));
    }
    auto m = SkinModel::from_json_text(s, "fuzz");
    (void)m.ok();
  }
}

// Skin pixels in a known shell: g = -2 (r - 0.4)^2 + 0.32 + N(0, 0.01), r uniform.
std::vector<Chromaticity> shell(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(0.32, 0.50);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Chromaticity> out;
  for (int i = 0; i < n; ++i) {
    const double x = r(rng);
    out.push_back({x, -2.0 * (x - 0.4) * (x - 0.4) + 0.32 + noise(rng)});
  }
  return out;
}

TEST(SkinColour, FittedLocusEncloses95PercentP78) {
  const auto train = shell(20000, 1);
  auto fit = fit_skin_locus(train, LocusFitOptions{});
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_GE(fit->enclosed, 0.95);
  EXPECT_LT(fit->enclosed, 0.955);
  // Both curves follow the shell: curvature near -2, and they straddle it by ~2 sigma.
  EXPECT_NEAR(fit->locus.upper().a, -2.0, 0.5);
  EXPECT_NEAR(fit->locus.lower().a, -2.0, 0.5);
  EXPECT_NEAR(fit->locus.upper()(0.4) - 0.32, 0.0196, 0.004);
  EXPECT_NEAR(0.32 - fit->locus.lower()(0.4), 0.0196, 0.004);
  // On new pixels from the same distribution it keeps about 95 %.
  const auto test = shell(20000, 2);
  int inside = 0;
  for (const auto& c : test) inside += fit->locus.in_locus(c.r, c.g) ? 1 : 0;
  EXPECT_NEAR(inside / 20000.0, 0.95, 0.01);
  EXPECT_FALSE(fit_skin_locus(shell(10, 3), LocusFitOptions{}));
  EXPECT_FALSE((LocusFitOptions{1.5, 40}.validate()));
}

TEST(SkinModel, GaussianDensityEq42) {
  Gaussian2 g{0.4, 0.3, 0.0004, 0.0, 0.0001};
  // det = 4e-8, peak = 1 / (2 pi 2e-4) = 795.7747
  EXPECT_NEAR(g.peak(), 795.77471546, 1e-6);
  EXPECT_NEAR(g.mahalanobis2(0.42, 0.30), 1.0, 1e-9);
  EXPECT_NEAR(g.density(0.42, 0.30), 795.77471546 * std::exp(-0.5), 1e-6);
  EXPECT_NEAR(g.density(0.40, 0.31), 795.77471546 * std::exp(-0.5), 1e-6);
  Gaussian2 c{0.4, 0.3, 0.0004, 0.0001, 0.0001};  // correlated: det = 3e-8
  EXPECT_NEAR(c.mahalanobis2(0.41, 0.31), 1.0, 1e-9);
  EXPECT_NEAR(c.mahalanobis2(0.41, 0.29), 7.0 / 3.0, 1e-9);
}

TEST(SkinModel, UnimodalMaxEq410AndMixtureSumEq411) {
  SkinModel m;
  m.components = {{0.25, {0.40, 0.30, 0.0004, 0.0, 0.0001}},
                  {0.75, {0.45, 0.30, 0.0004, 0.0, 0.0001}}};
  const double p1 = m.components[0].gaussian.density(0.42, 0.3);
  const double p2 = m.components[1].gaussian.density(0.42, 0.3);
  m.kind = ModelKind::mixture;
  EXPECT_NEAR(m.probability(0.42, 0.3), 0.25 * p1 + 0.75 * p2, 1e-9);
  m.kind = ModelKind::unimodal;
  EXPECT_NEAR(m.probability(0.42, 0.3), std::max(p1, p2), 1e-9);
  // p1: d^2 = 1, p2: d^2 = 0.03^2/0.0004 = 2.25
  EXPECT_NEAR(p1 / p2, std::exp(0.5 * (2.25 - 1.0)), 1e-9);
}

TEST(SkinModel, MeanAndCovarianceEq414And415) {
  const std::vector<Chromaticity> x{{0.40, 0.30}, {0.44, 0.30}, {0.42, 0.32}, {0.42, 0.28}};
  const Gaussian2 g = fit_gaussian(x, VarianceClamp{0.001, 0.1, 0.95});
  EXPECT_NEAR(g.mean_r, 0.42, 1e-12);
  EXPECT_NEAR(g.mean_g, 0.30, 1e-12);
  EXPECT_NEAR(g.var_rr, 0.0002, 1e-12);  // (0.02^2 + 0.02^2) / 4 (1/N)
  EXPECT_NEAR(g.var_gg, 0.0002, 1e-12);
  EXPECT_NEAR(g.var_rg, 0.0, 1e-12);
  const std::vector<Chromaticity> diag{{0.40, 0.30}, {0.42, 0.32}};
  const Gaussian2 d = fit_gaussian(diag, VarianceClamp{0.001, 0.1, 0.95});
  EXPECT_NEAR(d.var_rr, 0.0001, 1e-12);
  EXPECT_NEAR(d.var_rg, 0.95 * 0.0001, 1e-12);  // correlation 1 clamped to 0.95
}

TEST(SkinModel, VarianceClampsP89) {
  const VarianceClamp clamp{0.004, 0.06, 0.95};
  const std::vector<Chromaticity> same(10, Chromaticity{0.45, 0.31});
  const Gaussian2 narrow = fit_gaussian(same, clamp);
  EXPECT_NEAR(narrow.var_rr, 0.004 * 0.004, 1e-15);
  EXPECT_NEAR(narrow.var_gg, 0.004 * 0.004, 1e-15);
  const std::vector<Chromaticity> wide{{0.1, 0.1}, {0.7, 0.5}, {0.1, 0.5}, {0.7, 0.1}};
  const Gaussian2 broad = fit_gaussian(wide, clamp);
  EXPECT_NEAR(broad.var_rr, 0.06 * 0.06, 1e-15);
  EXPECT_NEAR(broad.var_gg, 0.06 * 0.06, 1e-15);
  EXPECT_FALSE(VarianceClamp({0.1, 0.05, 0.9}).validate());
}

TEST(SkinModel, OnlineKmeansP89) {
  // Centres start at the first two distinct values 0.1 and 0.5; the duplicate 0.1 joins the
  // first cluster; 0.12 -> (0.1*2 + 0.12)/3; 0.52 -> 0.51; 0.3 is closer to 0.10667.
  const std::vector<Chromaticity> x{{0.1, 0.3},  {0.1, 0.3},  {0.5, 0.3},
                                    {0.12, 0.3}, {0.52, 0.3}, {0.3, 0.3}};
  std::vector<Chromaticity> centres;
  const auto a = online_kmeans(x, 2, centres);
  ASSERT_EQ(centres.size(), 2u);
  EXPECT_NEAR(centres[0].r, 0.155, 1e-12);  // (0.1 + 0.1 + 0.12 + 0.3) / 4
  EXPECT_NEAR(centres[1].r, 0.51, 1e-12);
  EXPECT_EQ(a, (std::vector<int>{0, 0, 1, 0, 1, 0}));
  const auto mix = fit_mixture(x, 2, VarianceClamp{0.001, 0.2, 0.95});
  ASSERT_EQ(mix.size(), 2u);
  EXPECT_NEAR(mix[0].weight, 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(mix[0].gaussian.mean_r, 0.155, 1e-12);
  EXPECT_NEAR(mix[1].gaussian.mean_r, 0.51, 1e-12);
}

TEST(SkinModel, ClassificationThresholdEq412AndTrainingThresholdEq413) {
  // 198 pixels with p = 5 and 2 outliers with p = 1 (N = 200, 98.5 % of N = 197).
  std::vector<double> p(198, 5.0);
  p.push_back(1.0);
  p.push_back(1.0);
  // 198 > 197 pixels already lie at or above 5: S_class = 5.
  EXPECT_DOUBLE_EQ(probability_threshold(p, 0.985), 5.0);
  // S_train: every pixel at or above it, the smallest value.
  EXPECT_DOUBLE_EQ(probability_threshold(p, 1.0), 1.0);
  // 197 at the top is not "more than 98.5 %": the sum continues down to the outliers.
  std::vector<double> q(197, 5.0);
  q.insert(q.end(), 3, 1.0);
  EXPECT_DOUBLE_EQ(probability_threshold(q, 0.985), 1.0);
  EXPECT_DOUBLE_EQ(probability_threshold({}, 0.985), 0.0);
  // Distinct values 1..1000: more than 985 of them at or above S -> the 986th largest, 15.
  std::vector<double> ramp;
  for (int i = 1000; i >= 1; --i) ramp.push_back(i);
  EXPECT_DOUBLE_EQ(probability_threshold(ramp, 0.985), 15.0);
  EXPECT_DOUBLE_EQ(probability_threshold(ramp, 1.0), 1.0);
}

// A narrow and a broad component far apart. For samples of a Gaussian, exp(-d^2/2) is uniform
// on (0,1) (d^2 is chi-square with 2 degrees of freedom), so with p ~ c_i peak_i exp(-d^2/2)
// on component i, P(p >= S) = sum_i c_i - S sum_i 1/peak_i, and the 98.5 % quantile is
// S = 0.015 / (1/peak_1 + 1/peak_2) = 1.478 for sigma 0.004 and 0.04 (peaks 9947 and 99.5).
// The former histogram of 1000 equal bins over [0, max p = 4974] put 5 % of the values into
// its lowest bin and returned S_class = 0.
TEST(SkinModel, NarrowMixtureHasItsExact985PercentQuantile) {
  SkinModel m;
  m.kind = ModelKind::mixture;
  m.components = {{0.5, {0.30, 0.30, 0.004 * 0.004, 0.0, 0.004 * 0.004}},
                  {0.5, {0.50, 0.30, 0.04 * 0.04, 0.0, 0.04 * 0.04}}};
  const double expected =
      0.015 / (1.0 / m.components[0].gaussian.peak() + 1.0 / m.components[1].gaussian.peak());
  ASSERT_NEAR(expected, 1.478, 0.001);
  // Stratified "samples": on each component, exp(-d^2/2) takes the values (j + 0.5) / n, so
  // their quantiles are those of the distribution up to 1/n, without sampling error.
  const int n = 20000;
  std::vector<Chromaticity> x;
  for (const auto& c : m.components) {
    for (int j = 0; j < n; ++j) {
      const double d = std::sqrt(-2.0 * std::log((j + 0.5) / n)), angle = 2.399963 * j;
      x.push_back({c.gaussian.mean_r + std::sqrt(c.gaussian.var_rr) * d * std::cos(angle),
                   c.gaussian.mean_g + std::sqrt(c.gaussian.var_gg) * d * std::sin(angle)});
    }
  }
  ModelTrainOptions o;
  set_thresholds(m, x, o);
  EXPECT_NEAR(m.s_class, expected, 0.002 * expected);
  int above = 0;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& c : x) {
    above += m.probability(c.r, c.g) >= m.s_class ? 1 : 0;
    lowest = std::min(lowest, m.probability(c.r, c.g));
  }
  EXPECT_EQ(above, 39401);  // floor(0.985 N) + 1 of N = 40000: the values are distinct
  EXPECT_DOUBLE_EQ(m.s_train, lowest);
  EXPECT_GT(m.s_train, 0.0);
}

TEST(SkinModel, TrainedModelClassifies985PercentOfItsPixels) {
  // Skin-like pixels with a narrow cluster (a face under even light) beside a broad one.
  std::mt19937 rng(5);
  std::normal_distribution<double> r(0.45, 0.02), g(0.31, 0.01), nr(0.40, 0.004), ng(0.33, 0.004);
  std::vector<Chromaticity> x;
  for (int i = 0; i < 5000; ++i)
    x.push_back(i % 3 == 0 ? Chromaticity{nr(rng), ng(rng)} : Chromaticity{r(rng), g(rng)});
  for (const auto kind : {ModelKind::unimodal, ModelKind::mixture}) {
    ModelTrainOptions o;
    o.kind = kind;
    auto m = train_skin_model(x, o);
    ASSERT_TRUE(m);
    int above = 0, above_train = 0;
    for (const auto& c : x) {
      above += m->probability(c.r, c.g) >= m->s_class ? 1 : 0;
      above_train += m->probability(c.r, c.g) >= m->s_train ? 1 : 0;
    }
    EXPECT_GT(m->s_class, 0.0) << to_string(kind);
    EXPECT_EQ(above, 4926) << to_string(kind);  // floor(0.985 * 5000) + 1
    EXPECT_EQ(above_train, 5000) << to_string(kind);
    EXPECT_EQ(m->components.size(), kind == ModelKind::mixture ? 3u : 1u);
  }
}

TEST(SkinModel, ModelFileRoundTripAndErrors) {
  SkinModel m;
  m.components = {{1.0, {0.45, 0.31, 0.0004, 0.0001, 0.0002}}};
  m.s_class = 12.5;
  m.s_train = 0.5;
  m.kind = ModelKind::unimodal;
  auto back = SkinModel::from_json_text(m.to_json_text(), "mem");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->kind, ModelKind::unimodal);
  EXPECT_DOUBLE_EQ(back->components[0].gaussian.var_rg, 0.0001);
  EXPECT_DOUBLE_EQ(back->s_class, 12.5);
  auto bad = SkinModel::from_json_text(
      R"({"kind":"mixture","s_class":1,"s_train":0,"components":[{"weight":1,"mean":[0.4,0.3],)"
      R"("covariance":[0.0001,0.001,0.0001]}]})",
      "m.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("m.json: components[0]: covariance must be positive"),
            std::string::npos)
      << bad.error().message;
  EXPECT_FALSE(SkinModel::from_json_text(R"({"kind":"histogram"})", "m"));
}

}  // namespace
}  // namespace werkbank::perception
