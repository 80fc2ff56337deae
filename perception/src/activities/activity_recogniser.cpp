// Continuous activity recognition with Put/Screw post-processing (thesis Ch. 5.3-5.4).
#include "werkbank/perception/activities/activity_recogniser.hpp"

#include <cmath>

#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::perception {

ActivityRecogniser::ActivityRecogniser(GestureModelSet models, Domain domain)
    : filter_(std::move(models)), domain_(std::move(domain)) {
  const auto& m = filter_.models();
  const std::string trigger = domain_.put_screw_parent();
  connect_parent_ = trigger.empty() ? -1 : m.parent_index(trigger);
  if (connect_parent_ >= 0 && domain_.put_screw) {
    approach_child_ = m.child_index(domain_.put_screw->start_child);
    move_away_child_ = m.child_index(domain_.put_screw->end_child);
  }
  if (approach_child_ < 0 || move_away_child_ < 0) connect_parent_ = -1;
}

void ActivityRecogniser::reset() {
  filter_.reset();
  last_left_.reset();
  last_right_.reset();
  recording_.clear();
  approach_frame_ = -1;
  frame_ = 0;
}

std::vector<ActivityEvent> ActivityRecogniser::step(const std::array<double, 2>& left,
                                                    const std::array<double, 2>& right, double t) {
  // Eq. 5.2: x_t = (vx_L, vy_L, vx_R, vy_R, d).
  const auto pl = last_left_.value_or(left), pr = last_right_.value_or(right);
  const double z[5] = {left[0] - pl[0], left[1] - pl[1], right[0] - pr[0], right[1] - pr[1],
                       std::hypot(right[0] - left[0], right[1] - left[1])};
  last_left_ = left;
  last_right_ = right;
  recording_.push(z[1], z[3]);
  const auto recognised = filter_.step(std::span<const double>(z, 5), t);
  std::vector<ActivityEvent> out;
  // p. 106: recording starts when an Approach is detected; if the next recognised child model
  // is a Move away a Connect is recognised and the recording post-processed, else discarded.
  for (const auto& r : recognised) {
    if (r.is_parent) continue;
    if (r.index == approach_child_) {
      approach_frame_ = frame_;
    } else if (r.index != move_away_child_) {
      approach_frame_ = -1;
    }
  }
  for (const auto& r : recognised) {
    ActivityEvent e;
    e.recognition = r;
    if (r.is_parent && r.index == connect_parent_ && approach_frame_ >= 0 &&
        !filter_.models().connect.empty()) {
      const auto [l, rr] = recording_.since(approach_frame_);
      const auto d = classify_connect(filter_.models().connect,
                                      connect_features(l, rr, filter_.models().frame_rate));
      e.connect_type = d.label;
      e.connect_distance = d.distance;
      e.connect_start_frame = approach_frame_;
      approach_frame_ = -1;
    }
    if (r.is_parent) {
      e.activity.model = r.name;
      e.activity.p_end = r.end_probability;
      if (const auto* meaning = domain_.activity(r.name)) {
        e.activity.hand = meaning->hand;
        e.activity.action = meaning->action;
      }
      if (e.connect_start_frame >= 0)
        e.activity.connect = e.connect_type.empty() ? "rejected" : e.connect_type;
    }
    out.push_back(e);
  }
  ++frame_;
  recording_.keep_from(approach_frame_ >= 0 ? approach_frame_ : frame_);
  return out;
}

}  // namespace werkbank::perception
