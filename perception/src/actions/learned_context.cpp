// Context areas learned from labelled recordings (learned_context.hpp).
#include "werkbank/perception/actions/learned_context.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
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

// What the examples say of one context step: distances, and angles to the direction of motion.
struct StepSamples {
  std::vector<double> distances, angles;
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
    if (c.type.kind == ContextTypeKind::other_hand) {
      object = other[f];
    } else {
      const auto& seen = stream.objects[f];
      const auto it = std::find_if(seen.begin(), seen.end(),
                                   [&](const auto& o) { return o.id == segment.object; });
      if (segment.object.empty() || it == seen.end()) continue;
      object = {it->position.x, it->position.y};
    }
    auto& s = samples[{child, step}];
    const double dx = object[0] - hand[f][0], dy = object[1] - hand[f][1];
    s.distances.push_back(std::hypot(dx, dy));
    const auto& from = hand[f >= kDirectionFrames ? f - kDirectionFrames : 0];
    const double mx = hand[f][0] - from[0], my = hand[f][1] - from[1];
    if (std::hypot(mx, my) > kDirectionMinimum && std::hypot(dx, dy) > 0)
      s.angles.push_back(wrapped((std::atan2(dy, dx) - std::atan2(my, mx)) * kDegrees));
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

}  // namespace

Status ContextLearningOptions::validate() const {
  if (!(coverage > 0.0 && coverage <= 1.0))
    return Error{"context learning coverage must be in (0, 1], got " + std::to_string(coverage)};
  if (min_frames < 1)
    return Error{"context learning min_frames must be at least 1, got " +
                 std::to_string(min_frames)};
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
  return s.str();
}

Result<LearnedContext> learn_context_areas(const ActionDomain& domain,
                                           const std::vector<LabelledStream>& streams,
                                           const ContextLearningOptions& options) {
  if (auto valid = options.validate(); !valid) return valid.error();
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
  LearnedContext out{domain, {}};
  for (const auto& [key, s] : samples) {
    if (static_cast<int>(s.distances.size()) < options.min_frames) continue;
    auto& step = out.domain.children[key.first].context[key.second];
    step.area = learned_area(s, step.area, options.coverage);
    out.areas.push_back({domain.children[key.first].name, key.second,
                         static_cast<int>(s.distances.size()), step.area});
  }
  return out;
}

}  // namespace werkbank::perception
