// Measuring skin segmentation (eval/skin_evaluation.hpp): the UCI reader, rates and
// operating points, mask scores, and the evaluations on real data (../shared/data), which
// skip with a message when it is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/skin_evaluation.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/sim/person_camera.hpp"

namespace werkbank::eval {
namespace {

namespace fs = std::filesystem;
using namespace werkbank::perception;

SkinOptions test_options() {
  auto o = SkinOptions::load_file(data_file("skin/options.json"));
  EXPECT_TRUE(o) << o.error().message;
  return o ? *o : SkinOptions{};
}

TEST(SkinPixels, UciParserAndErrors) {
  auto p = parse_uci_pixels("74\t85\t123\t1\r\n10 20 30 2\n\n", "uci");
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_EQ(p->size(), 2u);
  EXPECT_EQ((*p)[0].b, 74);
  EXPECT_EQ((*p)[0].r, 123);
  EXPECT_TRUE((*p)[0].skin);
  EXPECT_FALSE((*p)[1].skin);
  auto bad = parse_uci_pixels("1 2 3 1\n1 2 300 1\n", "uci");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "uci:2: colour values must be in [0,255]");
  auto label = parse_uci_pixels("1 2 3 3\n", "uci");
  ASSERT_FALSE(label);
  EXPECT_EQ(label.error().message, "uci:1: label must be 1 (skin) or 2 (non-skin), got 3");
  EXPECT_FALSE(parse_uci_pixels("1 2 3\n", "uci"));
  EXPECT_FALSE(parse_uci_pixels("1 2 3 1 5\n", "uci"));
  std::mt19937 rng(3);
  for (int i = 0; i < 3000; ++i) {
    std::string s;
    const int n = static_cast<int>(rng() % 40);
    for (int k = 0; k < n; ++k) s += "0123456789 \t\r\n-+x"[rng() % 18];
    (void)parse_uci_pixels(s, "fuzz").ok();
  }
}

TEST(SkinPixels, RatesSplitAndOperatingPoint) {
  std::vector<LabelledPixel> px;
  for (int i = 0; i < 100; ++i) px.push_back({0, 0, static_cast<std::uint8_t>(i), i % 4 == 0});
  auto [a, b] = split_pixels(px, 0.5, 7);
  EXPECT_EQ(a.size(), 50u);
  EXPECT_EQ(b.size(), 50u);
  auto [c, d] = split_pixels(px, 0.5, 7);
  EXPECT_EQ(a[0].r, c[0].r);
  const PixelRates r = rate_pixels(px, [](const LabelledPixel& p) { return p.r >= 50; });
  EXPECT_EQ(r.skin, 25u);
  EXPECT_EQ(r.true_positives, 12u);   // 52, 56, ..., 96
  EXPECT_EQ(r.false_positives, 38u);  // 50 - 12
  // 10 negative scores 1..10, at most 10 % false positives: only the 10 passes.
  std::vector<double> neg{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const double th = threshold_at_false_positive_rate(neg, 0.1);
  EXPECT_GT(th, 9.0);
  EXPECT_LE(th, 10.0);
}

TEST(SkinPixels, TheDistinctSplitKeepsEachColourInOneHalfAndNoRepeats) {
  // Colour 1 three times as skin and once as non-skin, colour 2 twice, colours 3-6 once.
  std::vector<LabelledPixel> px{
      {1, 1, 1, true}, {1, 1, 1, true},  {2, 2, 2, false}, {1, 1, 1, false}, {2, 2, 2, false},
      {3, 3, 3, true}, {4, 4, 4, false}, {5, 5, 5, true},  {6, 6, 6, false}, {1, 1, 1, true}};
  auto [a, b] = split_distinct_pixels(px, 0.5, 7);
  // 7 distinct rows: (1,skin) (1,non-skin) and colours 2-6 once each.
  EXPECT_EQ(a.size() + b.size(), 7u);
  EXPECT_GE(a.size(), 3u);  // whole colours until half of the 7 rows are reached
  auto colours = [](const std::vector<LabelledPixel>& half) {
    std::set<int> out;
    for (const auto& p : half) out.insert(p.r);
    return out;
  };
  const auto ca = colours(a), cb = colours(b);
  for (const int c : ca) EXPECT_EQ(cb.count(c), 0u) << "colour " << c << " in both halves";
  EXPECT_EQ(ca.size() + cb.size(), 6u);
  auto [c, d] = split_distinct_pixels(px, 0.5, 7);
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(c[i].r, a[i].r);
}

TEST(SkinPixels, MaskScore) {
  cv::Mat truth = cv::Mat::zeros(10, 10, CV_8U), pred = cv::Mat::zeros(10, 10, CV_8U);
  truth(cv::Rect(0, 0, 5, 10)).setTo(255);  // 50 skin pixels
  pred(cv::Rect(0, 0, 10, 4)).setTo(255);   // 40 predicted, 20 of them right
  const MaskScore s = score_mask(pred, truth);
  EXPECT_EQ(s.true_positives, 20u);
  EXPECT_EQ(s.false_positives, 20u);
  EXPECT_EQ(s.false_negatives, 30u);
  EXPECT_DOUBLE_EQ(s.precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.recall(), 0.4);
  EXPECT_NEAR(s.f1(), 2 * 0.5 * 0.4 / 0.9, 1e-12);
}

// ---------------------------------------------------------------------------------------
// Real data (../shared/data): evaluations, not run under the sanitizers.

fs::path shared(const std::string& relative) { return shared_data_directory() / relative; }

TEST(SkinEvaluation, UciPixelsWithoutTwins) {
  const fs::path file = shared("skin/uci/Skin_NonSkin.txt");
  if (!fs::exists(file)) GTEST_SKIP() << "UCI skin pixels not found at " << file;
  auto all = load_uci_pixels(file);
  ASSERT_TRUE(all) << all.error().message;
  ASSERT_EQ(all->size(), 245057u);
  // The random split of all rows (the earlier table): the share of test rows with an exact twin
  // in the training half.
  const auto key = [](const LabelledPixel& p) {
    return (int{p.b} << 17) | (int{p.g} << 9) | (int{p.r} << 1) | (p.skin ? 1 : 0);
  };
  {
    auto [random_train, random_test] = split_pixels(*all, 0.5, 7);
    std::set<int> seen;
    for (const auto& p : random_train) seen.insert(key(p));
    std::size_t twins = 0;
    for (const auto& p : random_test) twins += seen.count(key(p));
    std::cout << "random split: " << twins << " of " << random_test.size()
              << " test rows have a twin in training\n";
    EXPECT_EQ(twins, 101240u);  // 82.6 %
  }
  auto [train, test] = split_distinct_pixels(*all, 0.5, 7);
  std::set<int> in_train;
  for (const auto& p : train) in_train.insert(key(p));
  for (const auto& p : test) ASSERT_EQ(in_train.count(key(p)), 0u);
  EXPECT_EQ(train.size() + test.size(), 51444u);
  EXPECT_EQ(train.size(), 25722u);
  std::vector<Chromaticity> skin;
  for (const auto& p : train)
    if (p.skin) skin.push_back(p.chroma());
  EXPECT_EQ(skin.size(), 7449u);
  // docs/results.md "UCI pixels, test half": the thesis's locus 0.6271, the locus fitted on the
  // training half 0.9484 / 0.0902, the mixture 0.9842 / 0.0125.
  const SkinLocus thesis = SkinLocus::thesis();
  const auto t =
      rate_pixels(test, [&](const LabelledPixel& p) { return thesis.contains(p.chroma()); });
  EXPECT_NEAR(t.true_positive_rate(), 0.6271, 0.0005);
  auto fit = fit_skin_locus(skin, LocusFitOptions{});
  ASSERT_TRUE(fit);
  const auto f =
      rate_pixels(test, [&](const LabelledPixel& p) { return fit->locus.contains(p.chroma()); });
  EXPECT_NEAR(f.true_positive_rate(), 0.9484, 0.0005);
  EXPECT_NEAR(f.false_positive_rate(), 0.0902, 0.0005);
  auto m = train_skin_model(skin, ModelTrainOptions{});
  ASSERT_TRUE(m);
  const auto g = rate_pixels(test, [&](const LabelledPixel& p) {
    const auto c = p.chroma();
    return m->probability(c.r, c.g) >= m->s_class;
  });
  EXPECT_NEAR(g.true_positive_rate(), 0.9842, 0.0005);
  EXPECT_NEAR(g.false_positive_rate(), 0.0125, 0.0005);
}

struct Photo {
  cv::Mat image, truth;
};

std::vector<Photo> photos(const std::string& folder, int count, int max_side) {
  const fs::path images = shared("skin/pratheepan/images/" + folder);
  const fs::path masks = shared("skin/pratheepan/masks/masks_" + folder);
  std::vector<fs::path> files;
  if (fs::is_directory(images))
    for (const auto& e : fs::directory_iterator(images)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Photo> out;
  for (const auto& f : files) {
    if (static_cast<int>(out.size()) >= count) break;
    cv::Mat img = cv::imread(f.string());
    cv::Mat mask =
        cv::imread((masks / (f.stem().string() + ".png")).string(), cv::IMREAD_GRAYSCALE);
    if (img.empty() || mask.empty()) continue;
    const double s = std::min(1.0, static_cast<double>(max_side) / std::max(img.cols, img.rows));
    cv::resize(img, img, cv::Size(), s, s, cv::INTER_AREA);
    cv::resize(mask, mask, img.size(), 0, 0, cv::INTER_NEAREST);
    out.push_back({img, mask});
  }
  return out;
}

TEST(SkinEvaluation, FacePhotosAdaptiveBeatsStatic) {
  const auto set = photos("face_photo", 10, 400);
  if (set.empty()) GTEST_SKIP() << "Pratheepan face photos not found under " << shared("skin");
  auto detector = FaceDetector::create();
  if (!detector) GTEST_SKIP() << detector.error().message;
  auto global = SkinModel::load_file(data_file("skin/global-model.json"));
  ASSERT_TRUE(global) << global.error().message;
  SkinOptions o = test_options();
  double adaptive = 0, fixed = 0;
  int faces = 0;
  for (const auto& p : set) {
    auto a = SkinSegmenter::create(o);
    auto s = SkinSegmenter::create(o);
    ASSERT_TRUE(a && s);
    s.value().initialise_model(*global);
    const double fs = score_mask(s.value().process(p.image, 0).mask, p.truth).f1();
    if (!a.value().initialise_face(p.image, *detector)) continue;
    ++faces;
    adaptive += score_mask(a.value().process(p.image, 0).mask, p.truth).f1();
    fixed += fs;
  }
  ASSERT_GE(faces, 6);
  std::cout << faces << " face photos: mean F1 adaptive " << adaptive / faces << ", static "
            << fixed / faces << "\n";
  EXPECT_GT(adaptive / faces, fixed / faces);
}

// docs/results.md's lighting-ramp table on its first three photos at 200 px: the same evaluation
// (evaluate_photos) with the same static model, the UCI global model.
TEST(SkinEvaluation, LightingRampAdaptiveFollowsStaticFalls) {
  const fs::path images = shared("skin/pratheepan/images/face_photo");
  if (!fs::is_directory(images)) GTEST_SKIP() << "Pratheepan face photos not found at " << images;
  if (auto d = FaceDetector::create(); !d) GTEST_SKIP() << d.error().message;
  auto global = SkinModel::load_file(data_file("skin/global-model.json"));
  ASSERT_TRUE(global) << global.error().message;
  PhotoEvaluationOptions o;
  o.images = images;
  o.masks = shared("skin/pratheepan/masks/masks_face_photo");
  o.ramp = 100;
  o.max_images = 3;
  o.max_side = 200;
  o.options = test_options();
  o.global = *global;
  auto adaptive = evaluate_photos(o);
  o.init = "global";
  auto fixed = evaluate_photos(o);
  ASSERT_TRUE(adaptive && fixed);
  ASSERT_EQ(adaptive->rows.size(), 3u);
  const double drop_adaptive = adaptive->mean_f1_first() - adaptive->mean_f1();
  const double drop_static = fixed->mean_f1_first() - fixed->mean_f1();
  std::cout << "3 ramps: F1 drop adaptive " << drop_adaptive << ", static (global model) "
            << drop_static << "\n";
  EXPECT_LT(drop_adaptive, drop_static);
  EXPECT_GT(drop_static, 0.2);
}

TEST(SkinTables, PhotoEvaluationSkipsWithoutMasksAndScoresWithThem) {
  // Two generated photos: one with a mask, one without.
  const fs::path dir = fs::path(::testing::TempDir()) / "werkbank_photo_eval";
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "masks");
  cv::Mat img(60, 80, CV_8UC3, cv::Scalar(160, 110, 70));
  cv::circle(img, {40, 30}, 12, cv::Scalar(120, 150, 205), -1);
  cv::Mat mask = cv::Mat::zeros(60, 80, CV_8U);
  cv::circle(mask, {40, 30}, 12, cv::Scalar(255), -1);
  cv::imwrite((dir / "images" / "a.png").string(), img);
  cv::imwrite((dir / "images" / "b.png").string(), img);
  cv::imwrite((dir / "masks" / "a.png").string(), mask);
  PhotoEvaluationOptions o;
  o.images = dir / "images";
  o.masks = dir / "masks";
  o.init = "global";
  o.options = test_options();
  o.options.locus_file = "skin/locus-uci.json";
  auto global = SkinModel::load_file(data_file("skin/global-model.json"));
  ASSERT_TRUE(global) << global.error().message;
  o.global = *global;
  int calls = 0;
  auto report = evaluate_photos(o, [&](const PhotoRow&, int, int total) {
    ++calls;
    EXPECT_EQ(total, 2);
  });
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(report->rows.size(), 1u);
  ASSERT_EQ(report->skipped.size(), 1u);
  EXPECT_EQ(report->skipped[0].rfind("b.png: no mask in ", 0), 0u) << report->skipped[0];
  EXPECT_GT(report->rows[0].score.f1(), 0.8);
  const std::string summary = format_photo_summary(*report);
  EXPECT_EQ(summary.rfind("images: 1, without a face: 0\nmean precision: ", 0), 0u) << summary;
  o.init = "wave";
  EXPECT_FALSE(evaluate_photos(o));
}

}  // namespace
}  // namespace werkbank::eval
