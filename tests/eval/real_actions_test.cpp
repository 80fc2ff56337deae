// The Something-Else clips as hands and objects streams for the integrated recogniser
// (eval/real_actions.hpp): scaling, resampling to 25 Hz, ids, and the real clips' conversion.
#include "werkbank/eval/real_actions.hpp"

#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"

using namespace werkbank;
using namespace werkbank::eval;

namespace {

HandClip made_clip() {
  // Three clip frames at 12 fps: the hand box centre at (100, 50) and then (124, 74) in frame
  // 2; no hand box in frame 1; one object "object 0" (cup) centred at (200, 100).
  HandClip c;
  c.name = "c";
  c.frames = {"0001.jpg", "0002.jpg", "0003.jpg"};
  c.hand = {HandBox{90, 40, 110, 60}, std::nullopt, HandBox{114, 64, 134, 84}};
  const ClipObject cup{"object 0", "cup", HandBox{190, 90, 210, 110}};
  c.objects = {{cup}, {cup}, {}};
  return c;
}

}  // namespace

TEST(RealActions, ClipBecomesHandsAndObjectsStreamsAt25HzInPersonCameraPixels) {
  RealActionOptions o;
  o.scale = 0.5;
  auto s = clip_streams(made_clip(), o);
  ASSERT_TRUE(s) << s.error().message;
  // 2 clip frames of 1/12 s = 0.1667 s: frames at 0, 0.04, …, 0.16 s.
  ASSERT_EQ(s->t.size(), 5u);
  EXPECT_DOUBLE_EQ(s->t[4], 0.16);
  // The hand: (50, 25) at 0 s, (62, 37) at 1/6 s, linear between.
  EXPECT_DOUBLE_EQ(s->right[0][0], 50);
  EXPECT_DOUBLE_EQ(s->right[0][1], 25);
  EXPECT_NEAR(s->right[2][0], 50 + 12 * 0.08 * 6, 1e-9);  // 0.08 s of 1/6 s
  EXPECT_NEAR(s->right[4][1], 25 + 12 * 0.16 * 6, 1e-9);
  // The left hand rests; the objects are those of the nearest clip frame.
  EXPECT_DOUBLE_EQ(s->left[3][0], 60);
  EXPECT_DOUBLE_EQ(s->left[3][1], 62);
  ASSERT_EQ(s->objects[0].size(), 1u);
  EXPECT_EQ(s->objects[0][0].id, "o0");
  EXPECT_EQ(s->objects[0][0].type, "cup");
  EXPECT_DOUBLE_EQ(s->objects[0][0].position.x, 100);
  EXPECT_DOUBLE_EQ(s->objects[0][0].position.y, 50);
  EXPECT_EQ(s->objects[1].size(), 1u);  // 0.04 s: clip frame 0
  EXPECT_TRUE(s->objects[4].empty());   // 0.16 s: clip frame 2 (0.1667 s), no object
  const auto lines = to_json_lines(*s);
  EXPECT_EQ(
      lines.substr(0, lines.find('\n')),
      R"({"objects":[{"id":"o0","type":"cup","x":100.0,"y":50.0}],"stream":"objects","t":0.0})");

  HandClip no_hand = made_clip();
  no_hand.hand = {std::nullopt, std::nullopt, std::nullopt};
  auto none = clip_streams(no_hand, o);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().message, "clip c has no hand box");
}

TEST(RealActions, RealClip2003BecomesStreamsOfItsBook) {
  const auto dir = shared_data_directory() / "person/something-else";
  if (!std::filesystem::exists(dir / "annotations.json"))
    GTEST_SKIP() << "no Something-Else clips in " << dir << " (../shared/data/README.md)";
  auto clips = load_something_else(dir);
  ASSERT_TRUE(clips) << clips.error().message;
  const auto it = std::find_if(clips->begin(), clips->end(),
                               [](const HandClip& c) { return c.name == "2003"; });
  ASSERT_NE(it, clips->end());
  auto s = clip_streams(*it, {});
  ASSERT_TRUE(s) << s.error().message;
  // 43 frames at 12 fps = 3.5 s: 88 frames at 25 Hz; one book, "object 0".
  EXPECT_EQ(s->t.size(), 88u);
  ASSERT_EQ(s->objects[0].size(), 1u);
  EXPECT_EQ(s->objects[0][0].id, "o0");
  EXPECT_EQ(s->objects[0][0].type, "book");
  // The book's box centre (188.3, 125.2) of 427 px scaled to 192 px.
  EXPECT_NEAR(s->objects[0][0].position.x, 84.7, 0.1);
}
