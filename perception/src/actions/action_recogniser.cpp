// Integrated action recognition with object context (action_recogniser.hpp).
#include "werkbank/perception/actions/action_recogniser.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "motion_direction.hpp"
#include "werkbank/perception/activities/put_screw.hpp"

namespace werkbank::perception {
namespace {

using motion::kDegrees;
using motion::kDirectionFrames;
using motion::kDirectionMinimum;

constexpr int kOtherHandId = 1;

// The index of the context segment context_at() returns.
int segment_index(const ActionChildModel& m, int step, int length) {
  const ContextStep* c = &m.context_at(step, length);
  for (size_t i = 0; i < m.context.size(); ++i)
    if (&m.context[i] == c) return static_cast<int>(i);
  return 0;
}

std::string hand_letter(Hand h) { return h == Hand::left ? "L" : "R"; }

}  // namespace

HandActionRecogniser::HandActionRecogniser(const ActionDomain& domain, GestureModelSet models,
                                           Hand hand)
    : domain_(domain), filter_(std::move(models)), hand_(hand) {
  assert(filter_.models().children.size() == domain_.children.size());
  filter_.set_context(this);
  const size_t nc = domain_.children.size();
  segment_of_step_.resize(nc);
  in_area_.resize(nc);
  for (size_t c = 0; c < nc; ++c) {
    const int length = filter_.models().children[c].length();
    for (int k = 0; k < length; ++k)
      segment_of_step_[c].push_back(segment_index(domain_.children[c], k, length));
    in_area_[c].resize(std::max<size_t>(1, domain_.children[c].context.size()));
  }
  reset();
}

void HandActionRecogniser::reset() {
  filter_.reset();
  rng_.seed(filter_.models().parameters.seed * 7919ULL + static_cast<std::uint64_t>(hand_) + 1);
  contents_ = {};
  held_id_ = 0;
  last_.reset();
  recent_.clear();
  direction_ = 90.0;
  moving_ = false;
  ids_.clear();
  names_ = {"", hand_letter(reasoning::other(hand_))};
  types_ = {"", "hand"};
}

int HandActionRecogniser::intern(const std::string& id, const std::string& type) {
  auto [it, fresh] = ids_.emplace(id, static_cast<int>(names_.size()));
  if (fresh) {
    names_.push_back(id);
    types_.push_back(type);
  } else {
    // The object recognition may call an id by another type in another frame (noise); the
    // latest word is kept for reports.
    types_[static_cast<size_t>(it->second)] = type;
  }
  return it->second;
}

void HandActionRecogniser::set_contents(HandContents contents) {
  contents_ = std::move(contents);
  held_id_ = contents_.state == HoldingState::holding && !contents_.object.empty()
                 ? intern(contents_.object, contents_.type)
                 : 0;
}

void HandActionRecogniser::prepare_context(std::array<double, 2> hand, std::array<double, 2> other,
                                           std::span<const SceneObject> objects) {
  // The hand's direction of motion for relative context areas (Fig. 6.2a); kept while the
  // hand rests.
  // The displacement over the last kDirectionFrames frames, so that the jitter of a slow hand
  // does not turn the area.
  recent_.push_back(hand);
  if (recent_.size() > kDirectionFrames + 1) recent_.erase(recent_.begin());
  const double vx = hand[0] - recent_.front()[0], vy = hand[1] - recent_.front()[1];
  moving_ = vx * vx + vy * vy > kDirectionMinimum * kDirectionMinimum;
  if (moving_) direction_ = std::atan2(vy, vx) * 180.0 / std::numbers::pi;
  std::vector<int> object_ids(objects.size());
  for (size_t j = 0; j < objects.size(); ++j)
    object_ids[j] = intern(objects[j].id, objects[j].type);
  // Θ_t,contextarea of every context segment (Algorithm 1, line 5): the area depends on the
  // observed hand only, so it is the same for every sample of a child model at this step.
  for (size_t c = 0; c < domain_.children.size(); ++c) {
    const auto& model = domain_.children[c];
    for (size_t k = 0; k < model.context.size(); ++k) {
      auto& list = in_area_[c][k];
      list.clear();
      const ContextStep& step = model.context[k];
      if (step.importance == ContextImportance::irrelevant) continue;
      if (step.area.orientation == ContextOrientation::relative && !relative_areas_open()) continue;
      if (step.type.kind == ContextTypeKind::other_hand) {
        if (step.area.contains(hand, direction_, other)) list.push_back(kOtherHandId);
        continue;
      }
      for (size_t j = 0; j < objects.size(); ++j) {
        const auto& o = objects[j];
        if (step.type.matches_object(o.type) &&
            step.area.contains(hand, direction_, {o.position.x, o.position.y}))
          list.push_back(object_ids[j]);
      }
    }
  }
}

std::vector<Recognition> HandActionRecogniser::step(std::array<double, 2> hand,
                                                    std::array<double, 2> other,
                                                    std::span<const SceneObject> objects,
                                                    double t) {
  prepare_context(hand, other, objects);
  const auto previous = last_.value_or(hand);
  const double z[2] = {hand[0] - previous[0], hand[1] - previous[1]};
  last_ = hand;
  return filter_.step(std::span<const double>(z, 2), t);
}

std::vector<ObjectEvidence> HandActionRecogniser::object_evidence(int child) const {
  const auto& models = filter_.models();
  const auto probabilities = object_probabilities(
      filter_.samples(), filter_.weights(), child,
      models.children[static_cast<size_t>(child)].phi_max(), models.parameters.end_fraction);
  std::vector<ObjectEvidence> out;
  for (const auto& p : probabilities)
    out.push_back({names_[static_cast<size_t>(p.object)], types_[static_cast<size_t>(p.object)],
                   p.probability});
  return out;
}

bool HandActionRecogniser::may_start(int child) const {
  const ActionChildModel& m = domain_.children[static_cast<size_t>(child)];
  return precondition_holds(m.precondition, m.holds, contents_.state, contents_.type);
}

void HandActionRecogniser::initialise(Sample& s) const {
  // A new sample takes the global hand contents (p. 109) and is not yet bound.
  s.psi.object = 0;
  s.psi.contents = static_cast<int>(contents_.state);
  s.psi.held = held_id_;
}

bool HandActionRecogniser::transition(Sample& s, int finished) const {
  // Eq. 6.16: the finished child's effect changes only this sample's hand contents; the next
  // child inherits them.
  switch (domain_.children[static_cast<size_t>(finished)].effect) {
    case ActionEffect::holding:
      s.psi.contents = static_cast<int>(HoldingState::holding);
      s.psi.held = s.psi.object;
      break;
    case ActionEffect::empty:
      s.psi.contents = static_cast<int>(HoldingState::empty);
      s.psi.held = 0;
      break;
    case ActionEffect::unknown:
      s.psi.contents = static_cast<int>(HoldingState::unknown);
      break;
    case ActionEffect::none:
      break;
  }
  // Within a parent the next child's precondition is checked on the hand state only, not on
  // the type held: the office parents branch into the other place's lift (pick up phone:
  // reach left, then lift left or lift middle, p. 114), whose `holds` names another type.
  return precondition_holds(domain_.children[static_cast<size_t>(s.child)].precondition,
                            static_cast<HoldingState>(s.psi.contents));
}

int HandActionRecogniser::context_segment(const Sample& s) const {
  const auto& steps = segment_of_step_[static_cast<size_t>(s.child)];
  if (steps.empty()) return 0;
  const int k = std::clamp(static_cast<int>(s.phi), 0, static_cast<int>(steps.size()) - 1);
  return steps[static_cast<size_t>(k)];
}

double HandActionRecogniser::factor(Sample& s) {
  const auto c = static_cast<size_t>(s.child);
  const ActionChildModel& model = domain_.children[c];
  if (model.context.empty()) return domain_.factors.nocontext;
  const int segment = context_segment(s);
  return context_factor(model.context[static_cast<size_t>(segment)].importance,
                        in_area_[c][static_cast<size_t>(segment)], s.psi.object, domain_.factors,
                        rng_);
}

std::string to_json_line(const RecognisedAction& a) {
  nlohmann::ordered_json j;
  j["t"] = std::round(a.t * 1000) / 1000;
  j["event"] = a.action;
  // The parent's name where it says more than the event (office: "take cup"; not "Pick").
  if (!a.name.empty() && !std::equal(a.name.begin(), a.name.end(), a.action.begin(), a.action.end(),
                                     [](char x, char y) { return std::tolower(x) == y; }))
    j["action"] = a.name;
  if (a.hand) j["hand"] = std::string(reasoning::to_string(*a.hand));
  if (!a.object.empty()) j["object"] = a.object;
  if (!a.type.empty()) j["type"] = a.type;
  if (a.action == "pick" || !a.object.empty()) j["p"] = std::round(a.p * 1000) / 1000;
  j["p_end"] = std::round(a.p_end * 1000) / 1000;
  if (!a.connect.empty()) j["connect"] = a.connect;
  if (a.evidence.size() > 1) {
    auto& list = j["candidates"] = nlohmann::ordered_json::array();
    for (const auto& e : a.evidence)
      list.push_back({{"object", e.object}, {"p", std::round(1000 * e.probability) / 1000}});
  }
  if (!a.reason.empty()) j["reason"] = a.reason;
  return j.dump();
}

std::optional<reasoning::RecognisedHandAction> to_hand_action(const RecognisedAction& a,
                                                              std::span<const SceneObject> seen) {
  reasoning::RecognisedHandAction r;
  r.t = a.t;
  r.hand = a.hand;
  r.object = a.object;
  r.p = a.p;
  r.p_end = a.p_end;
  if (a.action == "connect") {
    if (a.connect.rfind("Put", 0) == 0)
      r.kind = reasoning::ActionKind::put;
    else if (a.connect.rfind("Screw", 0) == 0)
      r.kind = reasoning::ActionKind::screw;
    else
      return std::nullopt;
    return r;
  }
  r.kind = a.action == "pick" ? reasoning::ActionKind::pick : reasoning::ActionKind::place;
  if (r.kind == reasoning::ActionKind::pick) {
    r.label = a.type;
    for (const auto& o : seen) {
      if (o.id != a.object) continue;
      if (o.is_assembly())
        r.label = o.assembly;
      else if (!o.colour.empty())
        r.label = o.colour + "-" + a.type;
    }
  }
  return r;
}

Result<ActionRecogniser> ActionRecogniser::create(const ActionDomain& domain,
                                                  const GestureModelSet& trajectories) {
  if (!trajectories.trained())
    return Error{"the trajectory models " + trajectories.name +
                 " are not trained (werkbank actions train)"};
  // The context learned with the models, in place of the domain file's (action_model.hpp).
  ActionDomain taught = domain;
  if (auto s = apply_context_section(taught, trajectories.context, trajectories.name); !s)
    return s.error();
  if (auto s = taught.factors.validate(); !s) return Error{s.error().message};
  ActionRecogniser r;
  for (Hand h : {Hand::left, Hand::right}) {
    if (!taught.hands[static_cast<size_t>(h)]) continue;
    auto models = hand_model_set(taught, trajectories, hand_letter(h));
    if (!models) return models.error();
    r.hands_[static_cast<size_t>(h)] =
        std::make_unique<HandActionRecogniser>(taught, std::move(models).value(), h);
  }
  r.connect_model_ = trajectories.connect;
  r.frame_rate_ = trajectories.frame_rate;
  r.connect_window_ = taught.connect_window;
  return r;
}

void ActionRecogniser::reset() {
  for (auto& h : hands_)
    if (h) h->reset();
  for (auto& l : last_) l.clear();
  placing_ = {};
  resolved_ = {};
  applied_ = {};
  touched_ = {};
  connect_time_ = {};
  connect_p_ = {0, 0};
  assembly_ = {};
  approach_frame_ = -1;
  last_left_.reset();
  last_right_.reset();
  recording_.clear();
  frame_ = 0;
}

const HandContents& ActionRecogniser::contents(Hand h) const {
  static const HandContents kNoHand;
  const auto& r = hands_[static_cast<size_t>(h)];
  return r ? r->contents() : kNoHand;
}

void ActionRecogniser::restore(const std::array<HandContents, 2>& contents) {
  for (size_t i = 0; i < 2; ++i)
    if (hands_[i]) hands_[i]->set_contents(contents[i]);
}

void ActionRecogniser::on_child(Hand h, const Recognition& r, double t) {
  auto& mine = *hands_[static_cast<size_t>(h)];
  // A one-handed domain (office, p. 113): the other hand stays empty.
  HandActionRecogniser* other_hand = hands_[static_cast<size_t>(reasoning::other(h))].get();
  HandContents no_hand;
  const HandContents& other_contents = other_hand ? other_hand->contents() : no_hand;
  const ActionChildModel& model = mine.domain().children[static_cast<size_t>(r.index)];
  auto& last = applied_[static_cast<size_t>(h)];
  // Two child models of one trajectory (Pick down, Place down) may both be recognised in one
  // reach; the later one replaces the earlier one's effect.
  if (model.effect != ActionEffect::none && last.child >= 0 && last.child != r.index &&
      mine.domain().children[static_cast<size_t>(last.child)].trajectory == model.trajectory) {
    restore(last.contents);
    assembly_ = last.assembly;
    resolved_[static_cast<size_t>(h)].clear();
  }
  const HandContents before = mine.contents();
  // A child with a context and no effect (reach front: the keyboard): Eq. 6.9 at its
  // recognition, for its parent's touch.
  if (model.effect == ActionEffect::none && model.has_context()) {
    auto& touched = touched_[static_cast<size_t>(h)];
    touched.clear();
    for (const auto& e : mine.object_evidence(r.index))
      if (e.type != "hand") touched.push_back(e);
  }
  if (model.effect != ActionEffect::none) {
    auto& applied = applied_[static_cast<size_t>(h)];
    applied.child = r.index;
    applied.t = t;
    applied.contents = {contents(Hand::left), contents(Hand::right)};
    applied.assembly = assembly_;
    applied.evidence.clear();
  }
  switch (model.effect) {
    case ActionEffect::holding: {
      // Eq. 6.17 with the object of Eq. 6.9 on this child's samples: GHC = X.
      HandContents now{HoldingState::holding, "", ""};
      auto& evidence = applied_[static_cast<size_t>(h)].evidence;
      for (const auto& e : mine.object_evidence(r.index))
        if (e.type != "hand") evidence.push_back(e);
      if (!evidence.empty()) {
        now.object = evidence.front().object;
        now.type = evidence.front().type;
      } else {
        now.type = model.context_object_type();  // GHS = phone without a bound phone
      }
      mine.set_contents(now);
      // p. 111: a Pick after a Connect shows that this hand was empty, so the other holds the
      // connected parts.
      if (other_hand && before.state == HoldingState::unknown &&
          other_contents.state == HoldingState::unknown) {
        other_hand->set_contents(assembly_);
        resolved_[static_cast<size_t>(h)] =
            "the hand contents were unknown after the connect; this pick shows the " +
            std::string(reasoning::to_string(reasoning::other(h))) + " hand holds " +
            assembly_.object;
      }
      break;
    }
    case ActionEffect::empty:
      placing_[static_cast<size_t>(h)] = before.state == HoldingState::unknown ? assembly_ : before;
      mine.set_contents({});
      // p. 111: a Place after a Connect shows that this hand held the connected parts.
      if (other_hand && before.state == HoldingState::unknown &&
          other_contents.state == HoldingState::unknown) {
        other_hand->set_contents({});
        resolved_[static_cast<size_t>(h)] =
            "the hand contents were unknown after the connect; this place shows this hand held "
            "the connected parts and the " +
            std::string(reasoning::to_string(reasoning::other(h))) + " hand is empty";
      }
      break;
    case ActionEffect::unknown:
      // p. 111: after the first child of a ConnectXX both GHCs become unknown; the connected
      // parts are what both hands held.
      if (before.state != HoldingState::unknown && other_contents.state != HoldingState::unknown) {
        std::string joined;
        for (const auto& c : {contents(Hand::left), contents(Hand::right)})
          if (!c.object.empty()) joined += (joined.empty() ? "" : "+") + c.object;
        assembly_ = {HoldingState::holding, joined, "assembly"};
      }
      if (approach_frame_ < 0) approach_frame_ = frame_;
      mine.set_contents({HoldingState::unknown, "", ""});
      break;
    case ActionEffect::none:
      break;
  }
}

void ActionRecogniser::on_parent(Hand h, const Recognition& r, double t,
                                 std::vector<RecognisedAction>& out) {
  auto& mine = *hands_[static_cast<size_t>(h)];
  const ActionParentModel& parent = mine.domain().parents[static_cast<size_t>(r.index)];
  const auto& children = mine.filter().models().parents[static_cast<size_t>(r.index)].children;
  RecognisedAction a;
  a.t = t;
  a.action = parent.action;
  a.name = parent.name;
  a.p_end = r.end_probability;
  // A parent whose first child's effect was not the one applied last (the other model of the
  // same trajectory won, e.g. Place after a Pick down was recognised): undo that effect and
  // apply the first child's.
  auto apply_first_child = [&] {
    auto& applied = applied_[static_cast<size_t>(h)];
    if (applied.child == children.front()) return;
    if (applied.child >= 0) {
      restore(applied.contents);
      assembly_ = applied.assembly;
    }
    Recognition first = r;
    first.index = children.front();
    resolved_[static_cast<size_t>(h)].clear();
    on_child(h, first, t);
  };
  // A parent recognised from samples that started in a later child, with no child of it
  // recognised and its first child's precondition not holding (a place with an empty hand):
  // the hand did not do it.
  // (Neither rule applies to a connect, whose two hands are matched below.)
  const bool one_hand = parent.action != "connect";
  if (one_hand && applied_[static_cast<size_t>(h)].child < 0 && !children.empty()) {
    const ActionChildModel& first = mine.domain().children[static_cast<size_t>(children.front())];
    if (!precondition_holds(first.precondition, first.holds, mine.contents().state,
                            mine.contents().type))
      return;
  }
  // A branching parent that ends in the child of another action (pick up phone ends in lift
  // middle as take cup does, p. 114) while this hand's recognised child is that other action's
  // first child of another trajectory (reach middle, not reach left): not this action.
  // Only a child recognised within the longest this parent can take (its children's lengths
  // at the slowest ρ) counts; an older one belongs to an action that was never recognised.
  const auto& engine = mine.filter().models();
  double longest = 0;
  for (int c : children) longest += engine.children[static_cast<size_t>(c)].length();
  longest /= engine.parameters.rho_min * engine.frame_rate;
  if (const auto& got = applied_[static_cast<size_t>(h)];
      one_hand && got.child >= 0 && got.child != children.front() && t - got.t <= longest &&
      mine.domain().children[static_cast<size_t>(got.child)].trajectory !=
          mine.domain().children[static_cast<size_t>(children.front())].trajectory)
    return;
  if (parent.action == "pick") {
    a.hand = h;
    apply_first_child();
    // Eq. 6.9 at the recognition of the first child, whose context bound the object.
    a.evidence = applied_[static_cast<size_t>(h)].evidence;
    if (a.evidence.empty())
      for (const auto& e : mine.object_evidence(children.back()))
        if (e.type != "hand") a.evidence.push_back(e);
    if (!a.evidence.empty()) {
      double total = 0;
      for (const auto& e : a.evidence) total += e.probability;
      for (auto& e : a.evidence) e.probability /= total;  // shares of Σ_j P_O
      a.object = a.evidence.front().object;
      a.type = a.evidence.front().type;
      a.p = a.evidence.front().probability;
      mine.set_contents({HoldingState::holding, a.object, a.type});
    }
    if (a.evidence.size() > 3) a.evidence.resize(3);
    applied_[static_cast<size_t>(h)] = {};
  } else if (parent.action == "place") {
    a.hand = h;
    apply_first_child();
    a.object = placing_[static_cast<size_t>(h)].object;
    a.type = placing_[static_cast<size_t>(h)].type;
    a.p = a.object.empty() ? 0.0 : 1.0;
    applied_[static_cast<size_t>(h)] = {};
  } else if (parent.action == "touch") {
    // An action on an object the hand does not take (type on keyboard): Eq. 6.9 on the first
    // child with a context; the hand contents stay.
    a.hand = h;
    a.evidence = std::move(touched_[static_cast<size_t>(h)]);
    touched_[static_cast<size_t>(h)].clear();
    for (int c : children)
      if (a.evidence.empty() && mine.domain().children[static_cast<size_t>(c)].has_context()) {
        for (const auto& e : mine.object_evidence(c))
          if (e.type != "hand") a.evidence.push_back(e);
        break;
      }
    double total = 0;
    for (const auto& e : a.evidence) total += e.probability;
    for (auto& e : a.evidence) e.probability /= total;
    if (!a.evidence.empty()) {
      a.object = a.evidence.front().object;
      a.type = a.evidence.front().type;
      a.p = a.evidence.front().probability;
    }
    if (a.evidence.size() > 3) a.evidence.resize(3);
    applied_[static_cast<size_t>(h)] = {};
  } else if (parent.action == "connect") {
    const auto o = static_cast<size_t>(reasoning::other(h));
    const auto me = static_cast<size_t>(h);
    connect_time_[me] = t;
    connect_p_[me] = r.end_probability;
    if (!connect_time_[o] || t - *connect_time_[o] > connect_window_) return;
    // ConnectLR and ConnectRL at about the same time: one Connect (p. 109).
    a.p_end = std::min(connect_p_[0], connect_p_[1]);
    a.object = assembly_.object;
    a.type = assembly_.object.empty() ? "" : "assembly";
    a.p = a.object.empty() ? 0.0 : 1.0;
    if (!connect_model_.empty() && approach_frame_ >= 0) {
      const auto [l, rr] = recording_.since(approach_frame_);
      const auto d = classify_connect(connect_model_, connect_features(l, rr, frame_rate_));
      a.connect = d.label.empty() ? "rejected" : d.label;
    }
    connect_time_ = {};
    approach_frame_ = -1;
  } else {
    return;
  }
  a.reason = resolved_[static_cast<size_t>(h)];
  resolved_[static_cast<size_t>(h)].clear();
  out.push_back(std::move(a));
}

std::vector<RecognisedAction> ActionRecogniser::step(std::array<double, 2> left,
                                                     std::array<double, 2> right,
                                                     std::span<const SceneObject> objects,
                                                     double t) {
  recording_.push(left[1] - last_left_.value_or(left)[1],
                  right[1] - last_right_.value_or(right)[1]);
  last_left_ = left;
  last_right_ = right;
  if (hands_[0]) last_[0] = hands_[0]->step(left, right, objects, t);
  if (hands_[1]) last_[1] = hands_[1]->step(right, left, objects, t);
  std::vector<RecognisedAction> out;
  for (Hand h : {Hand::left, Hand::right}) {
    // Child models recognised in the same step: the more probable one last, so that of two
    // models of one trajectory (Pick down, Place down) it is the one whose effect stays (the
    // rule of on_child), not the one later in the domain file.
    std::vector<const Recognition*> children;
    for (const auto& r : last_[static_cast<size_t>(h)])
      if (!r.is_parent) children.push_back(&r);
    std::stable_sort(children.begin(), children.end(), [](const auto* a, const auto* b) {
      return a->end_probability < b->end_probability;
    });
    for (const auto* r : children) on_child(h, *r, t);
  }
  for (Hand h : {Hand::left, Hand::right})
    for (const auto& r : last_[static_cast<size_t>(h)])
      if (r.is_parent) on_parent(h, r, t, out);
  // A ConnectXX whose partner did not come within the window is no Connect.
  for (auto& c : connect_time_)
    if (c && t - *c > connect_window_) c.reset();
  ++frame_;
  recording_.keep_from(approach_frame_ >= 0 ? approach_frame_ : frame_);
  return out;
}

}  // namespace werkbank::perception
