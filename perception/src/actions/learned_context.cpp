// Context areas learned from labelled recordings (learned_context.hpp).
#include "werkbank/perception/actions/learned_context.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "motion_direction.hpp"

namespace werkbank::perception {
namespace {

using motion::kDegrees;
using motion::kDirectionFrames;
using motion::kDirectionMinimum;

// An angle in degrees to (-180, 180].
double wrapped(double degrees) {
  while (degrees > 180.0) degrees -= 360.0;
  while (degrees <= -180.0) degrees += 360.0;
  return degrees;
}

// The quantile q of `values` (linear between the sorted values).
double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<size_t>(std::floor(at));
  const size_t above = std::min(values.size() - 1, below + 1);
  return values[below] + (at - static_cast<double>(below)) * (values[above] - values[below]);
}

// What the examples say of one context step: distances, and angles to the direction of motion;
// per frame the hand, its direction and the other objects the step's type matches.
struct SceneFrame {
  std::array<double, 2> hand{};
  std::optional<double> direction;  // degrees; none while the hand rests
  std::vector<std::pair<std::array<double, 2>, std::string>> others;  // position, type
};
struct StepSamples {
  std::vector<double> distances, angles;
  std::vector<SceneFrame> frames;
  std::set<std::string> types;  // of the labelled objects
};
using Samples = std::map<std::pair<size_t, size_t>, StepSamples>;  // by (child, step)

// The frames of one child segment, for one hand, into `samples`.
void collect(const LabelledStream& stream, const LabelledSegment& segment, bool left, size_t child,
             const ActionChildModel& model, Samples& samples) {
  const auto& hand = left ? stream.left : stream.right;
  const auto& other = left ? stream.right : stream.left;
  const auto first = static_cast<size_t>(
      std::lower_bound(stream.t.begin(), stream.t.end(), segment.start - 1e-6) - stream.t.begin());
  const auto last = static_cast<size_t>(
      std::lower_bound(stream.t.begin(), stream.t.end(), segment.end - 1e-6) - stream.t.begin());
  for (size_t f = first; f < last; ++f) {
    const double u = (static_cast<double>(f - first) + 0.5) / static_cast<double>(last - first);
    size_t step = 0;
    while (step + 1 < model.context.size() && model.context[step].until < u) ++step;
    const auto& c = model.context[step];
    if (c.importance == ContextImportance::irrelevant) continue;
    std::array<double, 2> object{};
    SceneFrame scene{hand[f], std::nullopt, {}};
    if (c.type.kind == ContextTypeKind::other_hand) {
      object = other[f];
    } else {
      const auto& seen = stream.objects[f];
      const auto it = std::find_if(seen.begin(), seen.end(),
                                   [&](const auto& o) { return o.id == segment.object; });
      if (segment.object.empty() || it == seen.end()) continue;
      object = {it->position.x, it->position.y};
      samples[{child, step}].types.insert(it->type);
      for (const auto& o : seen)
        if (o.id != segment.object) scene.others.push_back({{o.position.x, o.position.y}, o.type});
    }
    auto& s = samples[{child, step}];
    const double dx = object[0] - hand[f][0], dy = object[1] - hand[f][1];
    s.distances.push_back(std::hypot(dx, dy));
    const auto& from = hand[f >= kDirectionFrames ? f - kDirectionFrames : 0];
    const double mx = hand[f][0] - from[0], my = hand[f][1] - from[1];
    if (std::hypot(mx, my) > kDirectionMinimum) {
      scene.direction = std::atan2(my, mx) * kDegrees;
      if (std::hypot(dx, dy) > 0)
        s.angles.push_back(wrapped((std::atan2(dy, dx) - std::atan2(my, mx)) * kDegrees));
    }
    s.frames.push_back(std::move(scene));
  }
}

// The area of `samples` for a step whose domain area is `area`.
ContextArea learned_area(const StepSamples& samples, ContextArea area, double coverage) {
  area.radius = quantile(samples.distances, coverage);
  if (area.orientation != ContextOrientation::relative || samples.angles.empty()) return area;
  double sx = 0, sy = 0;
  for (double a : samples.angles) sx += std::cos(a / kDegrees), sy += std::sin(a / kDegrees);
  const double mean = std::atan2(sy, sx) * kDegrees;
  std::vector<double> about;
  for (double a : samples.angles) about.push_back(wrapped(a - mean));
  area.alpha = mean + quantile(about, (1.0 - coverage) / 2.0);
  area.beta = mean + quantile(about, (1.0 + coverage) / 2.0);
  return area;
}

// The share of `frames` whose `area` holds another object of `type` (a relative area of a
// resting hand: any within its radius).
double others_inside(const std::vector<SceneFrame>& frames, const ContextArea& area,
                     const ContextType& type) {
  if (frames.empty()) return 0.0;
  ContextArea round = area;
  round.alpha = -180.0, round.beta = 180.0;
  int inside = 0;
  for (const auto& f : frames) {
    const auto& a = f.direction || area.orientation == ContextOrientation::absolute ? area : round;
    inside += std::any_of(f.others.begin(), f.others.end(), [&](const auto& o) {
      return type.matches_object(o.second) &&
             a.contains(f.hand, f.direction.value_or(0.0), o.first);
    });
  }
  return static_cast<double>(inside) / static_cast<double>(frames.size());
}

// A minimal domain's candidate context of a child (learn_context_steps): ahead of the moving
// hand over the first half, around it over the second, on any object until learned.
std::vector<ContextStep> candidate_steps() {
  ContextStep ahead, around;
  ahead.until = 0.5;
  ahead.importance = around.importance = ContextImportance::necessary;
  ahead.area.orientation = ContextOrientation::relative;
  around.area.orientation = ContextOrientation::absolute;
  ahead.area.radius = around.area.radius = 1.0;  // learned
  ahead.type.kind = around.type.kind = ContextTypeKind::any_object;
  return {ahead, around};
}

// The samples of every child segment of `streams` by (child, step).
Result<Samples> collect_all(const ActionDomain& domain,
                            const std::vector<LabelledStream>& streams) {
  Samples samples;
  for (const auto& labelled : streams) {
    auto stream = find_child_segments(labelled, domain);
    if (!stream) return stream.error();
    for (const auto& segment : stream->children) {
      const int child = domain.child_index(segment.child);
      const auto& model = domain.children[static_cast<size_t>(child)];
      if (model.context.empty()) continue;
      for (int h = 0; h < 2; ++h)
        if ((segment.hand == "both" && domain.hands[static_cast<size_t>(h)]) ||
            segment.hand == (h == 0 ? "left" : "right"))
          collect(*stream, segment, h == 0, static_cast<size_t>(child), model, samples);
    }
  }
  return samples;
}

}  // namespace

Status ContextLearningOptions::validate() const {
  if (!(coverage > 0.0 && coverage <= 1.0))
    return Error{"context learning coverage must be in (0, 1], got " + std::to_string(coverage)};
  if (min_frames < 1)
    return Error{"context learning min_frames must be at least 1, got " +
                 std::to_string(min_frames)};
  if (!(distinct >= 0.0 && distinct <= 1.0))
    return Error{"context learning distinct must be in [0, 1], got " + std::to_string(distinct)};
  return ok_status();
}

std::string describe(const LearnedArea& a) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << a.child << " step " << a.step << ": "
    << (a.area.orientation == ContextOrientation::relative ? "relative " : "absolute ")
    << a.area.alpha << ".." << a.area.beta << " deg, radius " << a.area.radius << " px from "
    << a.frames << " frames";
  if (a.others >= 0) {
    s.precision(0);
    s << ", another object inside in " << 100.0 * a.others << " % of them: "
      << (a.needed ? "needs context" : "no context (the area does not single the object out)");
  }
  return s.str();
}

Result<LearnedContext> learn_context_areas(const ActionDomain& domain,
                                           const std::vector<LabelledStream>& streams,
                                           const ContextLearningOptions& options) {
  if (auto valid = options.validate(); !valid) return valid.error();
  ActionDomain working = domain;
  std::vector<bool> candidate(domain.children.size(), false);
  if (domain.learn_context_steps)
    for (size_t c = 0; c < working.children.size(); ++c)
      if (working.children[c].context.empty()) {
        working.children[c].context = candidate_steps();
        candidate[c] = true;
      }
  auto collected = collect_all(working, streams);
  if (!collected) return collected.error();
  const Samples& samples = *collected;
  LearnedContext out{working, {}};
  // A candidate step without examples enough stays irrelevant; one whose labelled objects were
  // all of one type expects that type.
  for (size_t c = 0; c < candidate.size(); ++c)
    for (size_t k = 0; candidate[c] && k < working.children[c].context.size(); ++k) {
      auto& step = out.domain.children[c].context[k];
      const auto it = samples.find({c, k});
      if (it == samples.end() || static_cast<int>(it->second.distances.size()) < options.min_frames)
        step.importance = ContextImportance::irrelevant;
      else if (it->second.types.size() == 1)
        step.type = {ContextTypeKind::object_type, *it->second.types.begin()};
    }
  for (const auto& [key, s] : samples) {
    if (static_cast<int>(s.distances.size()) < options.min_frames) continue;
    auto& step = out.domain.children[key.first].context[key.second];
    step.area = learned_area(s, step.area, options.coverage);
    LearnedArea learned{domain.children[key.first].name, key.second,
                        static_cast<int>(s.distances.size()), step.area};
    if (step.type.kind != ContextTypeKind::other_hand) {
      // Concentrated or spread: the area must hold the labelled object (in `coverage` of the
      // frames) more often than another object by the factor 1 / distinct.
      learned.others = others_inside(s.frames, step.area, step.type);
      learned.needed = learned.others <= options.distinct * options.coverage;
      if (!learned.needed) step.importance = ContextImportance::irrelevant;
    }
    out.areas.push_back(learned);
  }
  // A candidate child none of whose steps needs context has none.
  for (size_t c = 0; c < candidate.size(); ++c) {
    auto& context = out.domain.children[c].context;
    if (candidate[c] && !out.domain.children[c].has_context()) context.clear();
  }
  return out;
}

}  // namespace werkbank::perception
