// Labelled example streams (action_examples.hpp): what the reader accepts, the examples a
// stream gives, and a clear file:line error for each kind of bad line.
#include "werkbank/perception/actions/action_examples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "werkbank/core/data_files.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

const ActionDomain& construction() {
  static const ActionDomain domain = [] {
    auto d = ActionDomain::load(data_file("domains/construction/actions.json"));
    EXPECT_TRUE(d) << d.error().message;
    return *d;
  }();
  return domain;
}

std::string hands_line(int frame, double lx, double ly, double rx, double ry) {
  std::ostringstream s;
  s << "{\"t\":" << frame / 25.0
    << ",\"stream\":\"hands\",\"hands\":[{\"hand\":\"left\",\"x\":" << lx << ",\"y\":" << ly
    << "},{\"hand\":\"right\",\"x\":" << rx << ",\"y\":" << ry << "}]}";
  return s.str();
}

// Ten frames: the right hand moves 2 px down per frame in frames 1-4 (a "Hand down"), then
// both hands move towards each other by 1 px per frame (an "Approach" of a Connect, Put).
std::string small_stream() {
  std::string s;
  s += "{\"t\":0.04,\"stream\":\"label\",\"end\":0.2,\"hand\":\"right\",\"child\":\"Pick "
       "down\",\"parent\":\"Pick\",\"object\":\"o3\"}\n";
  s += "{\"t\":0.04,\"stream\":\"label\",\"end\":0.2,\"hand\":\"right\",\"parent\":\"Pick\"}\n";
  s += "{\"t\":0.2,\"stream\":\"label\",\"end\":0.4,\"hand\":\"both\",\"parent\":\"Connect\","
       "\"connect\":\"Put\"}\n";
  s += "{\"t\":0.2,\"stream\":\"label\",\"end\":0.32,\"hand\":\"both\",\"child\":\"Approach\","
       "\"parent\":\"Connect\"}\n";
  for (int f = 0; f < 10; ++f) {
    const double ry = 50 + 2 * std::min(std::max(f, 0), 4);
    const double gap = f <= 4 ? 0 : f - 4;
    s += hands_line(f, 60 + gap, 50, 130 - gap, ry) + "\n";
  }
  return s;
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  auto r = read_labelled_stream(in, "ex.jsonl", construction());
  return r ? "accepted" : r.error().message;
}

}  // namespace

TEST(ActionExamples, ReadsHandsAndLabelLinesIntoSegmentsAndExamples) {
  std::istringstream in(small_stream());
  auto stream = read_labelled_stream(in, "ex.jsonl", construction());
  ASSERT_TRUE(stream) << stream.error().message;
  EXPECT_EQ(stream->t.size(), 10u);
  ASSERT_EQ(stream->children.size(), 2u);
  ASSERT_EQ(stream->parents.size(), 2u);
  EXPECT_EQ(stream->children[0].child, "Pick down");
  EXPECT_EQ(stream->children[0].object, "o3");
  EXPECT_EQ(stream->children[0].line, 1);
  EXPECT_EQ(stream->parents[1].connect, "Put");

  auto spec = GestureModelSet::load_file(construction().trajectories_file);
  ASSERT_TRUE(spec) << spec.error().message;
  auto examples = action_examples(*stream, construction(), *spec);
  ASSERT_TRUE(examples) << examples.error().message;
  // Pick down (right, frames 1-4) trains "Hand down R"; Approach (both, frames 5-7) trains
  // "Approach L" and "Approach R".
  ASSERT_EQ(examples->trajectories.size(), 3u);
  const auto& down = examples->trajectories[0];
  EXPECT_EQ(down.label, "Hand down R");
  ASSERT_EQ(down.frames.size(), 4u);
  EXPECT_DOUBLE_EQ(down.frames[0][0], 0.0);
  EXPECT_DOUBLE_EQ(down.frames[0][1], 2.0);  // vy: 2 px per frame down
  EXPECT_EQ(examples->trajectories[1].label, "Approach L");
  EXPECT_EQ(examples->trajectories[2].label, "Approach R");
  ASSERT_EQ(examples->trajectories[2].frames.size(), 3u);
  EXPECT_DOUBLE_EQ(examples->trajectories[1].frames[0][0], 1.0);   // the left hand to the right
  EXPECT_DOUBLE_EQ(examples->trajectories[2].frames[0][0], -1.0);  // the right hand to the left
  // One Put example, from the end of the Approach (frame 8) to the Connect's end (frame 10).
  ASSERT_EQ(examples->connects.size(), 1u);
  EXPECT_EQ(examples->connects[0].label, "Put");
}

TEST(ActionExamples, AnObjectsLineWithAnAssemblyIsReadNotAnError) {
  // Issue 27: a labelled stream whose objects lines hold a placed assembly stopped training
  // with 'object 2 has no "type"'.
  const std::string objects =
      R"j({"t":0,"stream":"objects","objects":[{"id":"o3","type":"round-bolt","colour":"red","x":60,"y":58},{"id":"o6","assembly":"(blue-round-bolt green-cube)","x":120,"y":90}]})j";
  std::istringstream in(objects + "\n" + small_stream());
  auto stream = read_labelled_stream(in, "ex.jsonl", construction());
  ASSERT_TRUE(stream) << stream.error().message;
  EXPECT_EQ(stream->t.size(), 10u);
  EXPECT_EQ(stream->children.size(), 2u);
}

TEST(ActionExamples, BadLinesAreErrorsNamingFileAndLine) {
  const std::string hands = hands_line(0, 1, 2, 3, 4) + "\n" + hands_line(1, 1, 2, 3, 4) + "\n";
  EXPECT_EQ(error_of(hands + "{\"t\":0,\"stream\":\"label\"\n"), "ex.jsonl:3: not valid JSON");
  EXPECT_EQ(error_of(hands + "{\"t\":0,\"stream\":\"label\",\"end\":0.04,\"hand\":\"right\","
                             "\"child\":\"Grab\",\"parent\":\"Pick\"}\n"),
            "ex.jsonl:3: unknown child model \"Grab\"; the domain construction has Pick down, "
            "Pick up, Place down, Place up, Approach, Move away");
  EXPECT_EQ(error_of(hands + "{\"t\":0,\"stream\":\"label\",\"end\":0.04,\"hand\":\"right\","
                             "\"child\":\"Place down\",\"parent\":\"Pick\"}\n"),
            "ex.jsonl:3: the child model \"Place down\" is not a child of \"Pick\"");
  EXPECT_EQ(error_of(hands + "{\"t\":0,\"stream\":\"label\",\"end\":0.04,\"hand\":\"middle\","
                             "\"parent\":\"Pick\"}\n"),
            "ex.jsonl:3: the label has hand \"middle\", expected left, right or both");
  EXPECT_EQ(error_of(hands + "{\"t\":0.04,\"stream\":\"label\",\"end\":0.04,\"hand\":\"left\","
                             "\"parent\":\"Pick\"}\n"),
            "ex.jsonl:3: the label ends at 0.040000 s, not after its start 0.040000 s");
  EXPECT_EQ(
      error_of(hands + "{\"t\":0,\"stream\":\"label\",\"hand\":\"left\",\"parent\":\"Pick\"}\n"),
      "ex.jsonl:3: a label line needs a number \"end\"");
  EXPECT_EQ(error_of(hands + "{\"t\":0,\"stream\":\"label\",\"end\":1,\"hand\":\"left\","
                             "\"parent\":\"Pick\",\"connect\":\"Put\"}\n"),
            "ex.jsonl:3: \"connect\" is only for a connect parent, not \"Pick\"");
  EXPECT_EQ(error_of(hands + "{\"t\":5,\"stream\":\"label\",\"end\":6,\"hand\":\"left\","
                             "\"parent\":\"Pick\"}\n"),
            "ex.jsonl:3: the label 5.000000-6.000000 s holds no hands frame");
  EXPECT_EQ(error_of(hands + "{\"t\":0.08,\"stream\":\"hands\",\"hands\":[{\"hand\":\"left\","
                             "\"x\":1,\"y\":2}]}\n"),
            "ex.jsonl:3: a hands line of a labelled stream needs the right hand (every hand of "
            "the domain construction)");
  EXPECT_EQ(error_of(hands + hands_line(1, 1, 2, 3, 4) + "\n"),
            "ex.jsonl:3: the hands line's t 0.040000 s is not after the previous one's 0.040000 s");
  EXPECT_EQ(error_of(""), "ex.jsonl: no hands line");
}
