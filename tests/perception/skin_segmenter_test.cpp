// The adaptive skin segmentation pipeline (thesis Fig. 4.4) on generated frames, its options
// file, and evaluations on the shared real data (SkinEvaluation, skipped when absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace werkbank::perception {
namespace {

namespace fs = std::filesystem;

const cv::Scalar kSkin(120, 150, 205);       // B, G, R: r = 0.432, g = 0.316
const cv::Scalar kBackground(160, 110, 70);  // bluish: outside the locus

SkinOptions test_options() {
  auto o = SkinOptions::load_file(data_file("skin/options.json"));
  EXPECT_TRUE(o) << o.error().message;
  return o ? *o : SkinOptions{};
}

SkinSegmenter make(const SkinOptions& o) {
  auto s = SkinSegmenter::create(o, SkinLocus::thesis());
  EXPECT_TRUE(s) << s.error().message;
  return std::move(s).value();
}

cv::Mat noisy(cv::Mat img, unsigned seed) {
  cv::Mat n(img.size(), CV_16SC3);
  cv::theRNG().state = seed;
  cv::randn(n, cv::Scalar::all(0), cv::Scalar::all(4));
  cv::Mat f;
  img.convertTo(f, CV_16SC3);
  f += n;
  f.convertTo(img, CV_8UC3);
  return img;
}

TEST(SkinOptionsFile, DefaultsAreTheFileAndEveryKeyIsDocumented) {
  const SkinOptions file = test_options();
  const SkinOptions defaults;
  EXPECT_EQ(file.locus_file, defaults.locus_file);
  EXPECT_EQ(file.model.mixture_components, defaults.model.mixture_components);
  EXPECT_DOUBLE_EQ(file.model.classification_fraction, 0.985);
  EXPECT_DOUBLE_EQ(file.model.clamp.sigma_min, defaults.model.clamp.sigma_min);
  EXPECT_DOUBLE_EQ(file.model.clamp.sigma_max, defaults.model.clamp.sigma_max);
  EXPECT_EQ(file.median_size, 5);
  EXPECT_DOUBLE_EQ(file.update_area_factor, 2.0);
  EXPECT_EQ(file.roi_margin, defaults.roi_margin);
  std::ifstream in(data_file("skin/options.json"));
  const auto j = nlohmann::json::parse(in);
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "about" || it.key() == "documentation") continue;
    EXPECT_TRUE(j["documentation"].contains(it.key())) << it.key() << " is not documented";
  }
}

TEST(SkinOptionsFile, ValidateNamesTheViolatedConstraint) {
  auto bad = SkinOptions::from_json_text(R"({"classification_fraction": 1.5})", "o.json");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message,
            "o.json: skin.classification_fraction must be in (0,1], got 1.500000");
  auto even = SkinOptions::from_json_text(R"({"median_size": 4})", "o.json");
  ASSERT_FALSE(even);
  EXPECT_NE(even.error().message.find("median_size must be odd"), std::string::npos);
  auto typo = SkinOptions::from_json_text(R"({"median": 5})", "o.json");
  ASSERT_FALSE(typo);
  EXPECT_NE(typo.error().message.find("unknown option 'median'"), std::string::npos);
  std::mt19937 rng(9);
  std::ifstream in(data_file("skin/options.json"));
  std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (int i = 0; i < 500; ++i) {
    std::string s = good;
    for (int e = 0; e < 4; ++e) {
      const auto pos = rng() % s.size();
      s[pos] = "{}[]\":,0-9e.tf"[rng() % 14];
    }
    (void)SkinOptions::from_json_text(s, "fuzz").ok();
  }
}

// Two narrow components near the skin cluster, S_class 100.
SkinModel narrow_mixture() {
  SkinModel m;
  m.kind = ModelKind::mixture;
  m.components = {{0.6, {0.44, 0.31, 0.0003, 0.00005, 0.0001}},
                  {0.4, {0.40, 0.32, 0.0002, 0.0, 0.0001}}};
  m.s_class = 100.0;
  return m;
}

TEST(SkinLut, AgreesWithTheExactModel) {
  const SkinModel m = narrow_mixture();
  ChromaticityLut lut;
  lut.build(m, 30);
  EXPECT_GT(lut.entries_evaluated(), 0);
  EXPECT_LT(lut.entries_evaluated(), 256 * 256 / 10);  // only near the components
  cv::Mat img(64, 64, CV_8UC3);
  cv::randu(img, cv::Scalar(40, 40, 40), cv::Scalar(255, 255, 255));
  // Bias half of the pixels towards skin so that both labels occur.
  img(cv::Rect(0, 0, 64, 32)) = cv::Scalar(110, 150, 200);
  cv::Mat noise(32, 64, CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(20));
  img(cv::Rect(0, 0, 64, 32)) += noise;
  cv::Mat mask;
  lut.classify(img, mask);
  int agree = 0, skin = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto p = img.at<cv::Vec3b>(y, x);
      const Chromaticity c = chromaticity(p[2], p[1], p[0]);
      const bool exact = m.probability(c.r, c.g) >= m.s_class;
      skin += exact ? 1 : 0;
      agree += (exact == (mask.at<std::uint8_t>(y, x) != 0)) ? 1 : 0;
    }
  EXPECT_GT(skin, 200);
  EXPECT_GE(agree, 0.97 * 64 * 64);  // quantisation to 1/255 only moves the boundary
  cv::Mat dark(2, 2, CV_8UC3, cv::Scalar(5, 7, 12));  // R+G+B = 24 < 30: non-skin
  lut.classify(dark, mask);
  EXPECT_EQ(cv::countNonZero(mask), 0);
}

// classify() (eight pixels at once with AVX2 when the CPU has it) gives, for every pixel,
// exactly the label of the bin the documented integer formula computes: r_bin = (R q +
// 2^15) >> 16 with q = round(255 * 2^16 / (R+G+B)), 0 below min_intensity. Every B, G, R
// combination occurs once, in rows of odd width and through an ROI of a wider image.
TEST(SkinLut, ClassifiesEveryColourAsTheIntegerFormulaSays) {
  ChromaticityLut lut;
  lut.build(narrow_mixture(), 30);
  const int width = 4099, count = 256 * 256 * 256, rows = (count + width - 1) / width;
  cv::Mat wide(rows, width + 6, CV_8UC3, cv::Scalar::all(0));
  cv::Mat img = wide(cv::Rect(3, 0, width, rows));
  for (int k = 0; k < count; ++k)
    img.ptr<cv::Vec3b>(k / width)[k % width] = cv::Vec3b(k & 255, (k >> 8) & 255, k >> 16);
  cv::Mat mask;
  lut.classify(img, mask);
  std::vector<std::uint32_t> reciprocal(766);
  for (int sum = 30; sum < 766; ++sum)
    reciprocal[sum] = static_cast<std::uint32_t>(std::lround(255.0 * 65536.0 / sum));
  long wrong = 0, skin = 0;
  for (int k = 0; k < count; ++k) {
    const std::uint32_t b = k & 255, g = (k >> 8) & 255, r = k >> 16, q = reciprocal[b + g + r];
    const std::uint8_t expected = lut.label((r * q + 32768u) >> 16, (g * q + 32768u) >> 16);
    skin += expected != 0;
    wrong += mask.ptr<std::uint8_t>(k / width)[k % width] != expected;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(skin, 10000);
}

// Every bin of the table is p >= S_class of its chromaticity, for a large, a small positive
// and a zero S_class, inside the locus; outside it nothing is skin.
TEST(SkinLut, EveryBinIsTheModelsLabelForAnyPositiveSClass) {
  SkinModel m;
  m.kind = ModelKind::mixture;
  m.components = {{0.5, {0.43, 0.31, 0.004 * 0.004, 0.0, 0.004 * 0.004}},
                  {0.5, {0.47, 0.29, 0.04 * 0.04, 0.0, 0.04 * 0.04}}};
  const SkinLocus locus = SkinLocus::thesis();
  for (const double s_class : {100.0, 1.5, 1e-6, 0.0}) {
    m.s_class = s_class;
    ChromaticityLut lut;
    lut.build(m, 30, &locus);
    int wrong = 0, skin = 0;
    for (int ri = 0; ri < 256; ++ri)
      for (int gi = 0; ri + gi <= 255; ++gi) {
        const double r = ri / 255.0, g = gi / 255.0;
        const bool exact =
            (ri > 0 || gi > 0) && locus.contains(r, g) && m.probability(r, g) >= m.s_class;
        skin += exact ? 1 : 0;
        wrong += exact != (lut.label(ri, gi) != 0) ? 1 : 0;
      }
    EXPECT_EQ(wrong, 0) << "S_class " << s_class;
    EXPECT_GT(skin, 0) << "S_class " << s_class;
  }
}

TEST(SkinRegions, FeaturesOfADiscAndABar) {
  cv::Mat mask = cv::Mat::zeros(120, 160, CV_8U);
  cv::circle(mask, {40, 50}, 20, 255, -1);
  mask(cv::Rect(90, 40, 40, 10)).setTo(255);
  mask.at<std::uint8_t>(110, 150) = 255;  // too small to be a region
  const auto regions = extract_regions(mask, 50);
  ASSERT_EQ(regions.size(), 2u);
  const auto& disc = regions[0].x < regions[1].x ? regions[0] : regions[1];
  const auto& bar = regions[0].x < regions[1].x ? regions[1] : regions[0];
  EXPECT_NEAR(disc.x, 40.0, 0.05);
  EXPECT_NEAR(disc.y, 50.0, 0.05);
  EXPECT_NEAR(disc.area, std::numbers::pi * 400, 40);
  EXPECT_LT(disc.eccentricity, 0.1);
  EXPECT_GT(disc.compactness, 0.85);
  EXPECT_EQ(bar.area, 400);
  EXPECT_EQ(bar.box, cv::Rect(90, 40, 40, 10));
  EXPECT_DOUBLE_EQ(bar.x, 109.5);
  EXPECT_DOUBLE_EQ(bar.y, 44.5);
  // Second moments of a 40x10 block: (40^2-1)/12 and (10^2-1)/12.
  EXPECT_NEAR(bar.eccentricity, std::sqrt(1.0 - 99.0 / 1599.0), 1e-9);
  EXPECT_NEAR(bar.orientation, 0.0, 1e-9);
  EXPECT_LT(bar.compactness, 0.7);
  EXPECT_GE(bar.polygon.size(), 4u);
}

TEST(SkinRegions, UpdateRegionHasTwiceTheAreaP87) {
  const std::vector<cv::Point> square{{100, 100}, {140, 100}, {140, 140}, {100, 140}};
  const auto big = stretch_polygon(square, {120, 120}, 2.0);
  EXPECT_NEAR(cv::contourArea(big), 2.0 * 1600.0, 100.0);  // corners rounded to pixels
  const auto e = face_ellipse(cv::Rect(0, 0, 100, 120), 0.5);
  EXPECT_NEAR(cv::contourArea(e), std::numbers::pi * 50 * 60, 100.0);
}

TEST(SkinRegions, MedianRemovesIsolatedPixelsP85) {
  SkinOptions o = test_options();
  o.adapt = false;
  SkinSegmenter seg = make(o);
  cv::Mat img(100, 100, CV_8UC3, kBackground);
  img(cv::Rect(30, 30, 30, 30)) = kSkin;
  for (int k = 0; k < 40; ++k) img.at<cv::Vec3b>((k * 37) % 100, (k * 53) % 20) = {120, 150, 205};
  img = noisy(img, 8);
  ASSERT_TRUE(seg.initialise_patch(img, cv::Rect(35, 35, 20, 20)));
  const SkinFrame f = seg.process(img, 0.0);
  ASSERT_EQ(f.regions.size(), 1u);
  EXPECT_NEAR(f.regions[0].area, 900, 20);
  EXPECT_EQ(cv::countNonZero(f.mask(cv::Rect(0, 0, 20, 100))), 0);
}

// A hand that moves to the right and changes colour a little every frame (towards bluer
// light, r from 0.432 to 0.347 in 40 frames: inside the thesis's locus all the way).
cv::Mat hand_frame(int k, double colour_drift) {
  cv::Mat img(120, 160, CV_8UC3, kBackground);
  const cv::Scalar c(kSkin[0] + colour_drift * k, kSkin[1], kSkin[2] - colour_drift * k);
  cv::ellipse(img, {40 + 2 * k, 60}, {18, 24}, 0, 0, 360, c, -1);
  // A wooden table edge that stays (skin-like colour, never moves).
  img(cv::Rect(0, 105, 160, 15)) = cv::Scalar(60, 110, 170);
  return noisy(img, 100 + k);
}

TEST(SkinAdaptation, MovingRegionKeepsTheModelOnTheHand) {
  SkinOptions o = test_options();
  SkinSegmenter adaptive = make(o);
  o.adapt = false;
  SkinSegmenter fixed = make(o);
  const cv::Mat first = hand_frame(0, 1.0);
  ASSERT_TRUE(adaptive.initialise_patch(first, cv::Rect(32, 50, 16, 20)));
  ASSERT_TRUE(fixed.initialise_patch(first, cv::Rect(32, 50, 16, 20)));
  int last_adaptive = 0, last_fixed = 0, updates = 0;
  for (int k = 0; k < 40; ++k) {
    const cv::Mat f = hand_frame(k, 1.0);
    const SkinFrame a = adaptive.process(f, k / 25.0);
    const SkinFrame s = fixed.process(f, k / 25.0);
    updates += a.training_pixels > 0 ? 1 : 0;
    const cv::Rect hand(40 + 2 * k - 18, 36, 37, 49);
    last_adaptive = cv::countNonZero(a.mask(hand));
    last_fixed = cv::countNonZero(s.mask(hand));
    // The table is never learned: it does not move (p. 73) and is far from the hand colour.
    EXPECT_LT(cv::countNonZero(a.mask(cv::Rect(0, 108, 160, 10))), 50) << "frame " << k;
  }
  const double hand_area = std::numbers::pi * 18 * 24;
  EXPECT_GE(updates, 35);
  EXPECT_GT(last_adaptive, 0.9 * hand_area);
  EXPECT_LT(last_fixed, 0.2 * hand_area);
}

TEST(SkinAdaptation, TrainingThresholdKeepsWoodOutEq413) {
  SkinOptions o = test_options();
  o.model.kind = ModelKind::unimodal;
  o.face_ellipse_scale = 0.4;  // the ellipse of the face box below reaches into the wood
  SkinSegmenter seg = make(o);
  cv::Mat img(100, 100, CV_8UC3, kBackground);
  img(cv::Rect(20, 20, 40, 40)) = kSkin;
  img = noisy(img, 3);
  ASSERT_TRUE(seg.initialise_patch(img, cv::Rect(25, 25, 30, 30)));
  const Gaussian2 before = seg.model().components[0].gaussian;
  // The face box covers skin and a wooden patch beside it whose colour lies inside the skin
  // locus, so locus filtering keeps it and only S_train (Eq. 4.13) can keep it out.
  const cv::Scalar wood(97, 117, 190);  // B, G, R: r = 0.470, g = 0.290
  const Chromaticity w = chromaticity(190, 117, 97);
  ASSERT_TRUE(SkinLocus::thesis().contains(w.r, w.g));
  ASSERT_GT(seg.model().s_train, 0.0);
  EXPECT_LT(seg.model().probability(w.r, w.g), seg.model().s_train);
  cv::Mat next = img.clone();
  next(cv::Rect(60, 20, 20, 40)) = wood;
  const SkinFrame f = seg.process(next, 0.04, {cv::Rect(20, 10, 60, 60)});
  EXPECT_GT(f.training_pixels, 100);
  const Gaussian2 after = seg.model().components[0].gaussian;
  EXPECT_NEAR(after.mean_r, before.mean_r, 0.005);
  EXPECT_NEAR(after.mean_g, before.mean_g, 0.005);
}

// p. 87: faces are looked for in skin-coloured regions. A "face" on the bluish background is
// not skin under the prior and is dropped; the one on the skin patch is kept; share 0 keeps
// both.
TEST(SkinInitialisation, OnlyFacesThatAreSkinUnderThePriorP87) {
  SkinOptions o = test_options();
  cv::Mat img(100, 200, CV_8UC3, kBackground);
  img(cv::Rect(20, 20, 60, 60)) = kSkin;
  img = noisy(img, 4);
  SkinModel prior;
  prior.kind = ModelKind::mixture;
  prior.components = {{1.0, {0.432, 0.316, 0.0004, 0.0, 0.0004}}};
  prior.s_class = 10.0;
  const std::vector<cv::Rect> faces{cv::Rect(20, 20, 60, 60), cv::Rect(120, 20, 60, 60)};
  const auto kept = make(o).skin_coloured_faces(img, faces, prior);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], faces[0]);
  o.face_skin_share = 0.0;
  EXPECT_EQ(make(o).skin_coloured_faces(img, faces, prior).size(), 2u);
}

TEST(SkinAdaptation, RegionOfInterestSegmentationP89) {
  SkinOptions o = test_options();
  o.adapt = false;
  o.roi_margin = 10;
  SkinSegmenter roi = make(o);
  o.roi_margin = -1;
  SkinSegmenter full = make(o);
  const cv::Mat f0 = hand_frame(0, 0.0);
  ASSERT_TRUE(roi.initialise_patch(f0, cv::Rect(32, 50, 16, 20)));
  ASSERT_TRUE(full.initialise_patch(f0, cv::Rect(32, 50, 16, 20)));
  (void)roi.process(f0, 0);
  (void)full.process(f0, 0);
  cv::Mat f1 = hand_frame(2, 0.0);           // moved 4 px: still inside the enlarged box
  cv::circle(f1, {140, 20}, 10, kSkin, -1);  // a new object outside every ROI (closed world)
  const SkinFrame a = roi.process(f1, 0.04), b = full.process(f1, 0.04);
  ASSERT_EQ(a.regions.size(), 1u);
  EXPECT_EQ(b.regions.size(), 2u);
  EXPECT_NEAR(a.regions[0].x, 44.0, 1.0);
}

TEST(SkinInitialisation, WavingHandsP83) {
  SkinOptions o = test_options();
  SkinSegmenter seg = make(o);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 10; ++k) {
    cv::Mat img(120, 160, CV_8UC3, kBackground);
    cv::circle(img, {40 + 8 * k, 60}, 15, kSkin, -1);
    frames.push_back(noisy(img, 50 + k));
  }
  ASSERT_TRUE(seg.initialise_wave(frames));
  double r = 0, g = 0;
  for (const auto& c : seg.model().components) {
    r += c.weight * c.gaussian.mean_r;
    g += c.weight * c.gaussian.mean_g;
  }
  EXPECT_NEAR(r, 205.0 / 475.0, 0.01);
  EXPECT_NEAR(g, 150.0 / 475.0, 0.01);
  std::vector<cv::Mat> still(5, frames[0]);
  EXPECT_FALSE(make(o).initialise_wave(still));  // nothing moves: no pixels
}

}  // namespace
}  // namespace werkbank::perception
