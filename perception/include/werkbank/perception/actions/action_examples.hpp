#pragma once
// Labelled example streams: training the integrated recogniser's one-hand trajectory models and
// the Put/Screw references from examples (thesis p. 100), not only from the generator.
//
// A labelled stream is JSON Lines: the `hands` stream of docs/streams.md (every hand of the domain
// on every line, t increasing) plus label lines that mark segments of it. `objects` lines may be in
// the same file (the recogniser reads them; the trajectory training ignores them, the context
// areas are learned from them), so a labelled file is also a stream `werkbank actions
// recognize` takes. A label line is
//
//   {"t":1.04,"stream":"label","end":1.60,"hand":"right","child":"Pick down","parent":"Pick",
//    "object":"o5"}
//   {"t":1.04,"stream":"label","end":3.20,"hand":"right","parent":"Pick","object":"o5"}
//   {"t":5.00,"stream":"label","end":7.40,"hand":"both","parent":"Connect","connect":"Put"}
//
// - with "child": one child model instance (a child segment), the hands frames with
//   t <= frame time < end; "child" is a child model of the action domain and "parent" one of
//   its parents that contains it; "hand" is left, right or both (a child both hands perform,
//   the construction domain's Approach and Move away: one example per hand). The example
//   trains the trajectory model of the child (its "trajectory") with the hand's suffix, "Hand
//   down R" for the right hand's Pick down.
// - without "child": a parent model instance; a Connect parent's "connect" (Put, Screw L,
//   Screw R, Screw LR) makes one Put/Screw example from the end of its first child segment to
//   its own end, as the recogniser classifies a Connect (put_screw.hpp).
// - "object" (optional): the id of the object the action manipulated, for readers.
// Parent labels alone are enough: a parent segment with no child label of its hand inside it
// gets its child segments found at the hand's velocity minima (find_child_segments).
//
// A malformed line, an unknown model or hand, a child outside its parent, or a segment that
// holds no hands frame is an error naming the file and line.
//
//   auto stream = read_labelled_stream("p1-s0.jsonl", domain);
//   auto models = train_from_labelled(spec, domain, {*stream});

#include <array>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/perception/activities/put_screw.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {

// One label line: a child segment (child not empty) or a parent segment.
struct LabelledSegment {
  double start = 0, end = 0;  // s: the hands frames with start <= t < end
  std::string hand;           // left, right or both
  std::string child;          // a child model of the domain; "" for a parent segment
  std::string parent;         // a parent model of the domain
  std::string connect;        // a Connect parent's type (Put, Screw L, Screw R, Screw LR)
  std::string object;         // the manipulated object's id, when known
  int line = 0;               // in its file (0: not read from one)
};

// The label line of `segment` (the format above).
std::string to_label_line(const LabelledSegment& segment);

struct LabelledStream {
  std::string source;                              // the file name, for messages
  std::vector<double> t;                           // per hands frame
  std::vector<std::array<double, 2>> left, right;  // per hands frame (a missing hand: zeros)
  // Per hands frame: the objects of the last objects line at or before it (none before the
  // first), where the labelled objects lay (learned_context.hpp).
  std::vector<std::vector<reasoning::SceneObject>> objects;
  std::vector<LabelledSegment> children, parents;
};

// Reads and checks a labelled stream against `domain`; the first problem is an error
// "SOURCE:LINE: what is wrong".
Result<LabelledStream> read_labelled_stream(std::istream& in, const std::string& source,
                                            const ActionDomain& domain);
Result<LabelledStream> read_labelled_stream(const std::filesystem::path& path,
                                            const ActionDomain& domain);

struct ActionExamples {
  std::vector<FeatureExample> trajectories;  // (vx, vy) per frame, labelled "Hand down R", …
  std::vector<ConnectExample> connects;
};
// The examples of one stream for `spec` (the domain's one-hand trajectory models); an error
// when a child's trajectory has no model in `spec`.
Result<ActionExamples> action_examples(const LabelledStream& stream, const ActionDomain& domain,
                                       const GestureModelSet& spec);

// The child segments of every parent segment of `stream` that has no child label of its hand
// inside it, found at velocity minima: a parent of k children in a chain is cut at the k - 1
// frames where the hand moves slowest (speed in px per frame, averaged over the frame and its
// two neighbours, below `rest_speed` counted as rest; the least sum over the cuts by dynamic
// programming, of equal sums the latest cuts: a child starts where the hand sets off after a
// rest), each child at least `min_frames` frames long. Why velocity minima and not a Viterbi
// alignment over the child models: parent labels alone give no child model to align with, and
// the construction's children meet where the hand is slowest (it turns at the part it grasps
// or puts down, and rests while the hands join the parts). A "both" parent is cut where the
// two hands' summed speed is least, its children "both" as the generator labels them. The
// found segments carry the parent's line, object and hand. An error when a parent without
// child labels branches (the order of its children is not known) or is too short for them.
Result<LabelledStream> find_child_segments(LabelledStream stream, const ActionDomain& domain,
                                           int min_frames = 3, double rest_speed = 0.5);

// p. 100: trains `spec` from the child segments of `streams` (found by find_child_segments
// where only the parent is labelled) and, when they hold Connects with a type, the Put/Screw
// references (reject_factor as train_connect_classifier).
Result<GestureModelSet> train_from_labelled(const GestureModelSet& spec, const ActionDomain& domain,
                                            const std::vector<LabelledStream>& streams,
                                            double reject_factor = 3.0);

}  // namespace werkbank::perception
