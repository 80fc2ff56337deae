// The table-image object recogniser (object_recogniser.hpp) on scenes of sim/'s table camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../../perception/src/objects/contour_elements.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"
#include "werkbank/sim/table_camera.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const char* base = std::getenv("TEST_TMPDIR");
  auto dir = std::filesystem::path(base ? base : "/tmp") / ("werkbank-objects-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i / (a.area() + b.area() - i);
}

// Objects matched at IoU >= 0.5 with type and colour right; the parts not <difficult>.
struct Count {
  int truth = 0, found = 0, right = 0, detections = 0;
};
void count(const sim::TableScene& s, const std::vector<ObjectHypothesis>& hs, Count& c) {
  std::vector<bool> used(hs.size(), false);
  c.detections += static_cast<int>(hs.size());
  for (const auto& p : s.parts) {
    if (p.visible < 0.25) continue;
    ++c.truth;
    for (std::size_t i = 0; i < hs.size(); ++i)
      if (!used[i] && iou(p.box, hs[i].box) >= 0.5) {
        used[i] = true;
        ++c.found;
        c.right += hs[i].type == p.type && hs[i].colour == p.colour;
        break;
      }
  }
}

}  // namespace

// The shipped model (data/objects/baufix/model.yml.gz, trained on rendered scenes of seed 1) on
// four medium scenes of another seed: docs/results.md's medium-level figures (recall 0.956,
// precision 0.992, type 0.996 on 200 test images) on a small subset, at the claim minus a
// margin (here 29 of 32 parts found, all 29 detections right and rightly named).
TEST(ObjectRecogniser, ShippedModelFindsMediumScenePartsOfAnotherSeed) {
  auto model = ObjectRecogniser::load(data_file("objects/baufix/model.yml.gz"));
  ASSERT_TRUE(model) << model.error().message;
  sim::TableCameraOptions o;
  o.seed = 99;
  Count c;
  for (int i = 0; i < 4; ++i) {
    const auto s = sim::render_table_scene(o, i);
    count(s, model->recognise(s.image), c);
  }
  ASSERT_GT(c.truth, 15);
  EXPECT_GE(c.found, 0.90 * c.truth) << c.found << " of " << c.truth;
  EXPECT_GE(c.found, 0.97 * c.detections) << c.found << " of " << c.detections << " detections";
  EXPECT_GE(c.right, 0.97 * c.found) << c.right << " of " << c.found;
}

// Trained from VOC-labelled images, with and without the appearance features (oriented
// gradients of each part's turned and scaled grey patch, in a second forest), the part
// detector (a forest on the patches around focus points) or the contour features (Sobel edge
// elements and closed contours, p. 37, in a forest of their own): the model file keeps which
// (loading with default options gives the same recognition) and even five easy images find most
// parts of a sixth.
TEST(ObjectRecogniser, TrainsFromVocLabelledImagesAndRoundTripsThroughItsFile) {
  const auto dir = temp_dir("train");
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = 3;
  ASSERT_TRUE(sim::write_table_scenes(o, 0, 5, dir));
  auto set = read_labelled_images(dir, dir);
  ASSERT_TRUE(set) << set.error().message;
  ASSERT_EQ(set->size(), 5u);
  const auto s = sim::render_table_scene(o, 7);
  for (const char* cue : {"shape features only", "with the appearance features",
                          "with the part detector", "with the contour features"}) {
    SCOPED_TRACE(cue);
    ObjectRecogniserOptions options;
    options.appearance_features = std::string(cue) == "with the appearance features";
    options.contour_features = std::string(cue) == "with the contour features";
    options.part_detector = std::string(cue) == "with the part detector";
    auto model = ObjectRecogniser::train(*set, options);
    ASSERT_TRUE(model) << model.error().message;
    // The classes are what the labels name: easy scenes of seed 3 hold these colours.
    EXPECT_NE(std::find(model->colours().begin(), model->colours().end(), "wood"),
              model->colours().end());
    ASSERT_TRUE(model->save(dir / "m.yml.gz"));
    auto loaded = ObjectRecogniser::load(dir / "m.yml.gz", ObjectRecogniserOptions{});
    ASSERT_TRUE(loaded) << loaded.error().message;
    EXPECT_EQ(loaded->types(), model->types());
    EXPECT_EQ(loaded->has_part_detector(), options.part_detector);
    const auto a = model->recognise(s.image), b = loaded->recognise(s.image);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].type, b[i].type);
      EXPECT_EQ(a[i].box, b[i].box);
    }
    if (options.contour_features) {  // the flag without its forest is an error
      ASSERT_TRUE(model->save(dir / "c.yml"));
      std::ifstream in(dir / "c.yml");
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const auto at = text.find("contour_forest:");
      ASSERT_NE(at, std::string::npos);
      text.replace(at, 15, "contour_trees:");
      std::ofstream(dir / "c.yml") << text;
      auto broken = ObjectRecogniser::load(dir / "c.yml");
      ASSERT_FALSE(broken);
      EXPECT_NE(broken.error().message.find("contour_features is 1 but the contour forest is "
                                            "missing or does not read 12 features"),
                std::string::npos)
          << broken.error().message;
    }
    Count c;
    count(s, a, c);
    EXPECT_GE(c.found, c.truth - 1);
    EXPECT_GE(c.right, c.found - 1);
  }
}

// The contour elements of p. 37 on a rendered ring (outer radius 10 mm, its hole 4.5 mm):
// the edges close around the hole, a closed elliptical contour of (4.5/10)^2 = 0.20 of the
// ring's area, round, at its centre; the ring's outline is supported by edges all round.
TEST(ObjectRecogniser, ContourElementsSeeTheClosedEllipseOfARingsHole) {
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = 7;
  const auto scene = sim::render_table_parts(o, {{"ring", "blue", {0, 150}, 0.0}});
  ASSERT_EQ(scene.parts.size(), 1u);
  const auto& part = scene.parts[0];
  const cv::Rect around = (part.box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, 640, 480);
  cv::Mat grey, mask = cv::Mat::zeros(around.size(), CV_8U);
  cv::cvtColor(scene.image(around), grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point> outline;
  for (const auto& q : part.polygon)
    outline.emplace_back(cvRound(q.x) - around.x, cvRound(q.y) - around.y);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255));
  const auto e = contour_elements(grey, mask);
  const auto f = contour_features(e, mask, 0);
  EXPECT_GE(f[0], 0.9);           // the outline has edges all round
  EXPECT_GE(f[7], 1);             // a closed elliptical contour inside
  EXPECT_NEAR(f[8], 0.20, 0.06);  // the hole's share of the ring
  EXPECT_GE(f[9], 0.85);          // round
  EXPECT_LE(f[10], 0.1);          // at the centre
  EXPECT_EQ(f[11], 1);            // one small ellipse: the hole
}

TEST(ObjectRecogniser, ABrokenModelFileIsAnError) {
  const auto dir = temp_dir("broken");
  std::ofstream(dir / "m.yml") << "%YAML:1.0\nformat: something-else\n";
  auto m = ObjectRecogniser::load(dir / "m.yml");
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().message.find("not a werkbank object model"), std::string::npos);
  EXPECT_FALSE(ObjectRecogniser::load(dir / "missing.yml"));
  ObjectRecogniserOptions bad;
  bad.colour_posterior = 1.5;
  EXPECT_EQ(bad.validate().error().message,
            "objects.colour_posterior must be in (0,1], got 1.500000");
  ObjectRecogniserOptions bad_parts;
  bad_parts.part_min_confidence = 0;
  EXPECT_EQ(bad_parts.validate().error().message,
            "objects.part_min_confidence must be in (0,1], got 0.000000");
}

// Task-based recognition (§6.7): inside a context area only, in the whole image's coordinates.
TEST(ObjectRecogniser, RecognisesOnlyInsideAContextArea) {
  auto model = ObjectRecogniser::load(data_file("objects/baufix/model.yml.gz"));
  ASSERT_TRUE(model) << model.error().message;
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = 11;
  const auto s = sim::render_table_scene(o, 0);
  const auto& p = s.parts.front();
  const cv::Rect area = (p.box + cv::Size(40, 40) - cv::Point(20, 20)) & cv::Rect(0, 0, 640, 480);
  const auto found = model->recognise_in(s.image, area);
  ASSERT_FALSE(found.empty());
  for (const auto& h : found) EXPECT_EQ(h.box & area, h.box);
  EXPECT_GE(iou(found.front().box, p.box), 0.5);
}

// Round against hexagon bolt heads (the head's dark mark at the focus point: a round head's
// slot is long and thin, a hexagon head's socket is as wide as it is long): ten lying bolts,
// both heads in each of the five bolt colours, on the medium level's cloth and light.
TEST(ObjectRecogniser, TellsRoundFromHexagonBoltHeads) {
  auto model = ObjectRecogniser::load(data_file("objects/baufix/model.yml.gz"));
  ASSERT_TRUE(model) << model.error().message;
  sim::TableCameraOptions o;
  o.seed = 7;
  std::vector<sim::TablePartPlacement> parts;
  const char* colours[] = {"red", "yellow", "blue", "green", "orange"};
  for (int c = 0; c < 5; ++c)
    for (int k = 0; k < 2; ++k)
      parts.push_back({k == 0 ? "round-bolt" : "hexagon-bolt",
                       colours[c],
                       {-200.0 + 100 * c, 90.0 + 160 * k},
                       0.3 * c});
  const auto scene = sim::render_table_parts(o, parts);
  Count c;
  count(scene, model->recognise(scene.image), c);
  EXPECT_EQ(c.truth, 10);
  // One of the ten is not found at IoU >= 0.5; every one found has its head's type right.
  EXPECT_EQ(c.found, 9);
  EXPECT_EQ(c.right, 9);
}

// The detector of object parts around focus points (p. 37): a blue cube mostly under a bar5
// (a strip of 7.5 of its 25 mm visible, 0.28 of it) is too little of a cube for the region
// classifier, and the model with the part detector (data/objects/baufix/model-parts.yml.gz)
// finds only the bar with the detector switched off; the patch around the strip's focus point is
// a cube's, and with the detector the cube is found too.
TEST(ObjectRecogniser, PartDetectorFindsACubeMostlyUnderABar) {
  auto with = ObjectRecogniser::load(data_file("objects/baufix/model-parts.yml.gz"));
  ASSERT_TRUE(with) << with.error().message;
  ASSERT_TRUE(with->has_part_detector());
  ObjectRecogniserOptions off;
  off.part_weight = 0;
  off.part_objects = false;
  auto without = ObjectRecogniser::load(data_file("objects/baufix/model-parts.yml.gz"), off);
  ASSERT_TRUE(without) << without.error().message;
  sim::TableCameraOptions o;
  o.seed = 7;
  const auto scene = sim::render_table_parts(
      o, {{"cube", "blue", {0, 150}, 0.0}, {"bar5", "wood", {10, 155}, 0.0}});
  ASSERT_NEAR(scene.parts[0].visible, 0.281, 0.001);
  Count a, b;
  count(scene, without->recognise(scene.image), a);
  const auto found = with->recognise(scene.image);
  count(scene, found, b);
  EXPECT_EQ(a.truth, 2);
  EXPECT_EQ(a.found, 1);
  EXPECT_EQ(a.right, 1);
  EXPECT_EQ(b.found, 2);
  EXPECT_EQ(b.right, 2);
  EXPECT_EQ(b.detections, 2);
  const auto cube = std::find_if(found.begin(), found.end(),
                                 [](const ObjectHypothesis& h) { return h.type == "cube"; });
  ASSERT_NE(cube, found.end());
  EXPECT_EQ(cube->colour, "blue");
  EXPECT_GE(iou(cube->box, scene.parts[0].box), 0.5);
}
