// Hands on real frames (eval/hand_evaluation.hpp): the box-hit scoring on hand-made boxes, the
// annotation reader's errors, the fixed validation/test split, moving skin on drawn frames,
// and the whole evaluation on one short real clip (skips when ../shared/data is absent).
#include "werkbank/eval/hand_evaluation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/core/data_files.hpp"

namespace werkbank::eval {
namespace {

namespace fs = std::filesystem;
using Centre = std::optional<std::array<double, 2>>;

TEST(HandEvaluation, ScoresHitsAndCentreErrorsOnHandMadeBoxes) {
  const HandBox box{10, 20, 50, 60};  // centre (30, 40)
  HitScore s;
  s.add(box, Centre{{30, 40}});  // the centre: hit, error 0
  s.add(box, Centre{{50, 60}});  // a corner: the border is inside; error hypot(20, 20)
  s.add(box, Centre{{60, 40}});  // right of the box: miss, error 30
  s.add(box, std::nullopt);      // nothing selected: miss, no error
  EXPECT_EQ(s.frames, 4);
  EXPECT_EQ(s.hits, 2);
  EXPECT_EQ(s.selected, 3);
  EXPECT_DOUBLE_EQ(s.hit_rate(), 0.5);
  EXPECT_DOUBLE_EQ(s.median_error(), std::hypot(20.0, 20.0));
  EXPECT_DOUBLE_EQ(s.mean_error(), (0 + std::hypot(20.0, 20.0) + 30) / 3);
  HitScore total;
  total.add(s);
  total.add(HandBox{0, 0, 1, 1}, Centre{{0.5, 0.5}});
  EXPECT_EQ(total.frames, 5);
  EXPECT_EQ(total.hits, 3);
  EXPECT_DOUBLE_EQ(total.median_error(), (0 + std::hypot(20.0, 20.0)) / 2);  // {0, 0, 28.3, 30}
  EXPECT_DOUBLE_EQ(HitScore{}.median_error(), -1);
  EXPECT_DOUBLE_EQ(HitScore{}.hit_rate(), 0);
}

fs::path clip_folder(const std::string& name, int frames) {
  const fs::path videos = fs::path(testing::TempDir()) / "werkbank_hand_eval" / "videos";
  fs::create_directories(videos / name);
  for (int i = 1; i <= frames; ++i) {
    char file[16];
    std::snprintf(file, sizeof file, "%04d.jpg", i);
    cv::imwrite((videos / name / file).string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30)));
  }
  return videos;
}

TEST(HandEvaluation, ReadsAnnotationsAndNamesWhatIsWrong) {
  const fs::path videos = clip_folder("c1", 3);
  const std::string hand = R"({"category":"hand","box2d":{"x1":1,"y1":2,"x2":5,"y2":6}})";
  const std::string text = R"({"c1":[{"name":"c1/0001.jpg","labels":[)" + hand +
                           R"(,{"category":"cup","box2d":{"x1":0,"y1":0,"x2":1,"y2":1}}]},)"
                           R"({"name":"c1/0003.jpg","labels":[]}]})";
  auto clips = parse_something_else(text, "a.json", videos);
  ASSERT_TRUE(clips) << clips.error().message;
  ASSERT_EQ(clips->size(), 1u);
  const HandClip& c = clips->front();
  EXPECT_EQ(c.name, "c1");
  ASSERT_EQ(c.frames.size(), 3u);
  EXPECT_EQ(c.annotated(), 1);
  ASSERT_TRUE(c.hand[0]);
  EXPECT_DOUBLE_EQ(c.hand[0]->x2, 5);
  EXPECT_FALSE(c.hand[1]);
  // The other boxes of a frame, with their name; the id is the name without "gt_annotation".
  ASSERT_EQ(c.objects.size(), 3u);
  ASSERT_EQ(c.objects[0].size(), 1u);
  EXPECT_EQ(c.objects[0][0].category, "cup");
  EXPECT_EQ(c.objects[0][0].id, "cup");
  EXPECT_DOUBLE_EQ(c.objects[0][0].box.x2, 1);
  EXPECT_TRUE(c.objects[2].empty());

  auto no_box = parse_something_else(
      R"({"c1":[{"name":"c1/0001.jpg","labels":[{"category":"hand"}]}]})", "a.json", videos);
  ASSERT_FALSE(no_box);
  EXPECT_EQ(no_box.error().message, "a.json: clip c1, frame 1: the hand label has no box2d object");
  auto no_image = parse_something_else(R"({"c1":[{"name":"c1/0009.jpg","labels":[)" + hand + "]}]}",
                                       "a.json", videos);
  ASSERT_FALSE(no_image);
  EXPECT_NE(no_image.error().message.find("a.json: clip c1: frame c1/0009.jpg is annotated but "
                                          "has no image"),
            std::string::npos);
  auto bad = parse_something_else("{\"c1\": [", "a.json", videos);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message.rfind("a.json: not valid JSON: line 1, column 9: ", 0), 0u)
      << bad.error().message;
  auto no_folder = parse_something_else(R"({"zz":[]})", "a.json", videos);
  ASSERT_FALSE(no_folder);
  EXPECT_NE(no_folder.error().message.find("clip zz: no frame folder"), std::string::npos);
}

TEST(HandEvaluation, ValidationIsTheFirstFiveClipsInNameOrder) {
  std::vector<HandClip> clips;
  for (const char* n : {"9", "10", "2", "300", "41", "5", "6"}) clips.push_back({n, {}, {}, {}});
  std::vector<std::string> v, t;
  for (const auto& c : select_clips(clips, ClipSet::validation)) v.push_back(c.name);
  for (const auto& c : select_clips(clips, ClipSet::test)) t.push_back(c.name);
  EXPECT_EQ(v, (std::vector<std::string>{"10", "2", "300", "41", "5"}));
  EXPECT_EQ(t, (std::vector<std::string>{"6", "9"}));
  EXPECT_EQ(select_clips(clips, ClipSet::all).size(), 7u);
  EXPECT_FALSE(parse_clip_set("train"));
}

TEST(MovingSkin, KeepsTheMovingPartOfASkinRegionAndNotTheStaticOne) {
  // A static skin-coloured strip (the table) and a disc moving along it, touching it.
  const auto frame = [](int x) {
    cv::Mat f(120, 160, CV_8UC3, cv::Scalar(0, 0, 0));
    cv::Mat skin(120, 160, CV_8U, cv::Scalar(0));
    cv::rectangle(skin, cv::Rect(0, 80, 160, 40), 255, -1);
    cv::circle(skin, {x, 70}, 12, 255, -1);
    f.setTo(cv::Scalar(90, 120, 180), skin);
    cv::circle(f, {x, 70}, 12, cv::Scalar(60, 90, 200), -1);  // the hand: another shade
    return std::pair{f, skin};
  };
  perception::MovingSkin motion;  // restrict, difference 25, dilate 9
  auto [f0, s0] = frame(40);
  EXPECT_TRUE(motion.regions(f0, s0).empty());  // the first frame: nothing moved yet
  auto [f1, s1] = frame(52);
  auto moving = motion.regions(f1, s1);
  ASSERT_EQ(moving.size(), 1u);
  // Between the old and the new disc, not the strip's centre (80, 100).
  EXPECT_NEAR(moving[0].x, 46, 4);
  EXPECT_LT(moving[0].y, 84);
  perception::MotionOptions whole;
  whole.mode = perception::MotionMode::filter;
  whole.min_moving_share = 0.05;  // the disc's move covers about a tenth of strip and disc
  perception::MovingSkin filter(whole);
  filter.regions(f0, s0);
  auto kept = filter.regions(f1, s1);
  ASSERT_EQ(kept.size(), 1u);  // the strip and disc are one region; it moves: kept whole
  EXPECT_GT(kept[0].area, 160 * 40);
}

TEST(HandEvaluation, OneRealClipGivesItsNumbers) {
  const fs::path dir = shared_data_directory() / "person/something-else";
  if (!fs::exists(dir / "annotations.json"))
    GTEST_SKIP() << "Something-Else clips not found at " << dir;
  auto clips = load_something_else(dir);
  ASSERT_TRUE(clips) << clips.error().message;
  ASSERT_EQ(clips->size(), 13u);
  int annotated = 0;
  for (const auto& c : *clips) annotated += c.annotated();
  EXPECT_EQ(annotated, 338);
  std::vector<HandClip> one;
  for (const auto& c : *clips)
    if (c.name == "6981") one.push_back(c);
  ASSERT_EQ(one.size(), 1u);
  HandEvaluationOptions options;  // the chain as chosen on the validation clips
  auto report = evaluate_hands(one, options);
  ASSERT_TRUE(report) << report.error().message;
  ASSERT_EQ(report->clips.size(), 1u);
  EXPECT_EQ(report->clips[0].frames, 23);
  EXPECT_EQ(report->total[0].frames, 10);
  // The global model's largest skin region misses the hand in 8 of the 10 frames; the chain
  // selects a hand in 9 and each lies in the box (docs/results.md, "Real frames: something-else").
  EXPECT_EQ(report->total[0].hits, 2);
  EXPECT_EQ(report->total[1].hits, 1);
  EXPECT_EQ(report->total[2].hits, 9);
  EXPECT_EQ(report->total[3].hits, 9);
  EXPECT_EQ(report->total[3].selected, 9);
  EXPECT_NEAR(report->total[0].median_error(), 132.4, 0.1);
  EXPECT_NEAR(report->total[3].median_error(), 44.7, 0.1);
  // The cues alone and combined, on the same frames: frame difference alone finds the moving
  // object, not the hand; rejecting regions under 1 % of the image leaves the global model's
  // wrong ones; the combination selects a hand in 7 frames, each in the box.
  EXPECT_EQ(report->total[4].hits, 0);
  EXPECT_EQ(report->total[4].selected, 9);
  EXPECT_EQ(report->total[5].hits, 2);
  EXPECT_EQ(report->total[5].selected, 9);
  EXPECT_EQ(report->total[6].hits, 7);
  EXPECT_EQ(report->total[6].selected, 7);
  EXPECT_NEAR(report->total[6].median_error(), 44.5, 0.1);
}

}  // namespace
}  // namespace werkbank::eval
