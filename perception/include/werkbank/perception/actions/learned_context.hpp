#pragma once
// Context areas learned from labelled recordings (issue 27, "the context is learned";
// CONVENTIONS.md 17): per child model and context step, where the labelled object lay relative
// to the hand over the examples gives the step's area (thesis Fig. 6.2: angles c_α, c_β and
// radius c_r), in place of the hand-set geometry of the domain file, which stays the default
// of a domain taught without objects.
//
// For every frame of a child segment (labelled or found, action_examples.hpp) whose label
// names an `object`, at the context step the frame falls into (the step whose `until` first
// reaches (frame + 0.5) / frames, as the recogniser's context_at): the distance from the hand
// to the object (as last seen in the stream's objects lines) and, with the hand moving (more
// than 1.5 px over the last 3 frames, as the recogniser), the object's angle to the direction
// of motion. An "other-hand" context takes the other hand's position. The area of a step
// holds `coverage` of those frames: its radius is their distance quantile `coverage`, and a
// relative area spans the angles between the quantiles (1 - coverage) / 2 and
// (1 + coverage) / 2, taken about their circular mean (so 145°..215° behind the hand stays one
// span). An absolute area keeps its angles. Irrelevant steps and steps with fewer than
// `min_frames` frames keep the domain's geometry. Whether a step needs its context at all is
// decided from the other objects of the same frames (ContextLearningOptions::distinct).
// `context_section(learned.domain)` (action_model.hpp) saves the result with the models.
//
//   auto learned = learn_context_areas(domain, streams, {});
//   for (const auto& a : learned->areas) std::cout << describe(a) << "\n";
//   // "Pick down step 1: relative -20.0..20.0 deg, radius 55.0 px from 6 frames"

#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/action_model.hpp"

namespace werkbank::perception {

struct ContextLearningOptions {
  double coverage = 0.9;  // the share of the examples' frames an area holds, in (0, 1]
  int min_frames = 5;     // fewer frames at a step: its area stays the domain's; >= 1
  // Which step needs its context: a step on objects keeps its importance when its learned area
  // holds another object of its type in at most distinct x coverage of the frames (the labelled
  // object in `coverage` of them: at least 1 / distinct times as often), else it becomes
  // irrelevant (the object's place relative to the hand is spread like the scene's: the area
  // would bind any object). In [0, 1]; 0.5. A child none of whose steps stays needs no context.
  double distinct = 0.5;
  Status validate() const;
};

// One learned area: child `child`'s context step `step` (0-based, of ActionChildModel::context).
struct LearnedArea {
  std::string child;
  size_t step = 0;
  int frames = 0;  // how many example frames it was learned from
  ContextArea area;
  double others = -1;  // the share of frames whose area holds another object (-1: other-hand)
  bool needed = true;  // whether the step keeps its context (ContextLearningOptions::distinct)
};
// "Pick down step 1: relative -20.0..20.0 deg, radius 55.0 px from 6 frames, another object
// inside in 0 % of them: needs context".
std::string describe(const LearnedArea& area);

struct LearnedContext {
  ActionDomain domain;  // the domain with the learned areas in place
  std::vector<LearnedArea> areas;
};

// The areas of `domain` learned from the child segments of `streams` (with their found child
// segments: find_child_segments); an error names a bad option.
Result<LearnedContext> learn_context_areas(const ActionDomain& domain,
                                           const std::vector<LabelledStream>& streams,
                                           const ContextLearningOptions& options);

}  // namespace werkbank::perception
