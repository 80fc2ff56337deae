// The action rules of thesis Fig. 2.12 and the placed-assembly rule of p. 137-138
// (action_detector.hpp).
#include "werkbank/reasoning/action_detector.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "bounded.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::reasoning {

namespace {

std::string percent(double fraction) {
  std::ostringstream out;
  out << std::lround(fraction * 100) << " %";
  return out.str();
}

// Share of `recognised` (colour-type labels) found in `structure`'s parts, each part used
// once (p. 138: "at least 75% of the objects from object recognition are matched").
double matched_fraction(const assembly::Assembly& structure,
                        const std::vector<std::string>& recognised) {
  if (recognised.empty()) return 0;
  std::vector<std::string> available;
  for (const auto& p : structure.parts()) available.push_back(p.kind());
  int matched = 0;
  for (const auto& label : recognised) {
    auto it = std::find(available.begin(), available.end(), label);
    if (it == available.end()) continue;
    ++matched;
    available.erase(it);
  }
  return static_cast<double>(matched) / static_cast<double>(recognised.size());
}

int id_number(const std::string& id) { return std::atoi(id.c_str() + 1); }

}  // namespace

Status ActionDetectorOptions::validate() const {
  if (!(placed_fraction > 0 && placed_fraction <= 1))
    return Status::failure("action_detector.placed_fraction must be in (0,1], got " +
                           std::to_string(placed_fraction));
  if (!(late_part_window >= 0) || !(late_part_radius >= 0))
    return Status::failure("action_detector.late_part_window and late_part_radius must be >= 0");
  if (history_limit < 1)
    return Status::failure("action_detector.history_limit must be >= 1, got " +
                           std::to_string(history_limit));
  if (!(hand_position_max_age >= 0))
    return Status::failure("action_detector.hand_position_max_age must be >= 0, got " +
                           std::to_string(hand_position_max_age));
  if (!(hand_association_window >= 0))
    return Status::failure("action_detector.hand_association_window must be >= 0, got " +
                           std::to_string(hand_association_window));
  if (!(hand_history_seconds > 0))
    return Status::failure("action_detector.hand_history_seconds must be > 0, got " +
                           std::to_string(hand_history_seconds));
  return ok_status();
}

ActionDetector::ActionDetector(ActionDetectorOptions options) : options_(options) {
  assert(options_.validate().ok());
}

std::string ActionDetector::new_part_id() {
  std::string id(1, 'p');
  id.append(std::to_string(next_part_++));
  return id;
}

std::string ActionDetector::new_assembly_id() {
  std::string id(1, 'a');
  id.append(std::to_string(next_assembly_++));
  return id;
}

std::string ActionDetector::result_id(const Connection& connection) {
  // An assembly keeps its id while parts are added to it (two_hand_model.hpp); a bolt
  // alone starts a new one.
  std::string id = hands_.result_id(connection, "");
  return id.empty() ? new_assembly_id() : id;
}

void ActionDetector::observe_hands(double t, const std::vector<HandObservation>& hands) {
  HandSample sample;
  sample.t = t;
  for (const auto& h : hands) {
    hand_position_[static_cast<int>(h.hand)] = h.position;
    hand_position_t_[static_cast<int>(h.hand)] = t;
    sample.at[static_cast<int>(h.hand)] = h.position;
  }
  hand_track_.push_back(sample);
  while (!hand_track_.empty() && hand_track_.front().t < t - options_.hand_history_seconds)
    hand_track_.pop_front();
  scene_.t = std::max(scene_.t, t);
}

ActionEvent& ActionDetector::emit(std::vector<ActionEvent>& out, double t, ActionKind kind,
                                  std::optional<Hand> hand, std::string id, std::string subject,
                                  std::string reason) {
  ActionEvent e;
  e.t = t;
  e.kind = kind;
  e.hand = hand;
  e.id = std::move(id);
  e.subject = std::move(subject);
  e.reason = std::move(reason);
  e.hands = hands_.states();
  out.push_back(e);
  return out.back();
}

std::vector<ActionEvent> ActionDetector::apply(const SceneChange& change) {
  std::vector<ActionEvent> out;
  scene_.t = std::max(scene_.t, change.t);
  switch (change.kind) {
    case SceneChangeKind::disappeared:
      on_disappeared(change, out);
      break;
    case SceneChangeKind::appeared:
      if (change.objects.size() == 1 && !change.objects[0].object.is_assembly())
        on_new_part(change, change.objects[0], out);
      else
        on_new_group(change, out);
      break;
    case SceneChangeKind::cluster_appeared:
      on_new_group(change, out);
      break;
  }
  sync_table();
  for (const auto& e : out) remember(e);
  return out;
}

void ActionDetector::remember(const ActionEvent& event) {
  detail::push_bounded(scene_.history, event, options_.history_limit);
}

std::vector<FusionHandOff> ActionDetector::take_fusion_hand_offs() {
  std::vector<FusionHandOff> out;
  out.swap(fusions_);
  return out;
}

std::optional<Hand> ActionDetector::associated_hand(const TablePosition& at,
                                                    double last_seen) const {
  if (last_seen < 0) return std::nullopt;
  double nearest[2] = {-1, -1};
  for (const auto& sample : hand_track_) {
    if (std::abs(sample.t - last_seen) > options_.hand_association_window) continue;
    for (int h = 0; h < 2; ++h) {
      if (!sample.at[h]) continue;
      const double d = std::hypot(sample.at[h]->x - at.x, sample.at[h]->y - at.y);
      if (nearest[h] < 0 || d < nearest[h]) nearest[h] = d;
    }
  }
  if (nearest[0] < 0 || nearest[1] < 0) return std::nullopt;
  return nearest[1] < nearest[0] ? Hand::right : Hand::left;
}

Hand ActionDetector::choose_picking_hand(const TablePosition& at, double last_seen) const {
  if (auto empty = hands_.first_empty(); empty && !hands_.both_empty()) return *empty;
  if (!options_.use_hand_positions) return Hand::left;
  // Both empty: the hand that came nearest to the part when it was last seen (the
  // hand-to-object association), else the nearer hand by the latest positions, else hand 1.
  if (auto associated = associated_hand(at, last_seen)) return *associated;
  double best = -1;
  Hand chosen = Hand::left;
  for (Hand h : {Hand::left, Hand::right}) {
    const auto& p = hand_position_[static_cast<int>(h)];
    if (!p || scene_.t - hand_position_t_[static_cast<int>(h)] > options_.hand_position_max_age)
      return Hand::left;
    const double d = std::hypot(p->x - at.x, p->y - at.y);
    if (best < 0 || d < best) {
      best = d;
      chosen = h;
    }
  }
  return chosen;
}

void ActionDetector::on_disappeared(const SceneChange& change, std::vector<ActionEvent>& out) {
  const int track = change.objects.at(0).track;
  if (consumed_tracks_.erase(track)) return;  // a part of an assembly already taken
  auto where = track_item_.find(track);
  if (where == track_item_.end()) return;  // never reported new: nothing to take
  const std::string item_id = where->second;
  Item item = items_.at(item_id);
  items_.erase(item_id);
  for (int t : item.tracks) {
    track_item_.erase(t);
    if (t != track) consumed_tracks_.insert(t);
  }
  const std::string label =
      item.structure ? assembly::print_notation(*item.structure) : item.item.notation;
  Held held = item.structure ? Held::of(*item.structure, item_id) : Held::unknown(label, item_id);
  std::string why = label + " disappeared (" + change.reason + ")";

  if (hands_.both_full()) {
    // p. 44: both hands full and another part disappears — the two contents must have been
    // connected, so that one hand was free to take it.
    // A recognised Connect's type (Put / Screw …) chooses the connection when it can be made.
    std::string by_activity;
    auto connection = hands_.connect(ConnectMode::put_or_screw);
    if (connect_hint_ && change.t <= connect_hint_->until) {
      const auto& type = connect_hint_->activity.connect;
      const bool put = type.rfind("Put", 0) == 0, screw = type.rfind("Screw", 0) == 0;
      if (put || screw) {
        auto hinted = hands_.connect(put ? ConnectMode::put_only : ConnectMode::screw_only);
        if (hinted) {
          connection = hinted;
          std::ostringstream says;
          says << " (" << type << " as the recognised activity " << connect_hint_->activity.model
               << " at t=" << connect_hint_->t << " says)";
          by_activity = says.str();
        }
      }
      connect_hint_.reset();
    }
    if (!connection) {
      emit(out, change.t, ActionKind::error, std::nullopt, item_id, label,
           why + " while both hands were full, but " + connection.error().message +
               "; the hand states stay as they are (p. 47)");
      return;
    }
    const auto& c = connection.value();
    const std::string name = c.kind == ActionKind::put ? "Put" : "Screw";
    const std::string assembly_id = result_id(c);
    hands_.apply(c, assembly_id);
    auto& e =
        emit(out, change.t, c.kind, c.bolt_hand, assembly_id, c.bolt_label,
             name + " inferred: both hands full and " + label + " disappeared; " + c.other_label +
                 (c.kind == ActionKind::put ? " put onto " : " screwed onto ") + c.bolt_label +
                 by_activity);
    e.object = c.other_label;
    e.result = assembly::print_notation(c.result);
  }
  Hand hand = choose_picking_hand(item.item.position, change.last_seen);
  if (auto hinted = hinted_hand(change.t); hinted && hands_.is_empty(*hinted)) hand = *hinted;
  const std::string by_activity = use_hand_hint(hand);
  hands_.take(hand, held);
  emit(out, change.t, ActionKind::pick, hand, item_id, label,
       why + " and the " + std::string(to_string(hand)) + " hand was empty: Pick (Fig. 2.12)" +
           by_activity);
}

void ActionDetector::add_part(double t, const StableObject& object, std::vector<ActionEvent>& out,
                              const std::string& reason) {
  Item item;
  item.item.id = new_part_id();
  item.item.notation = object.object.label();
  item.item.position = object.object.position;
  item.item.since = t;
  item.tracks = {object.track};
  std::string subject = item.item.notation;
  if (auto part = assembly::parse_part(object.object.label())) {
    auto p = part.value();
    p.id = std::to_string(id_number(item.item.id));
    if (auto a = assembly::Assembly::of(p)) {
      item.structure = a.value();
      subject = assembly::to_string(p);
    }
  }
  track_item_[object.track] = item.item.id;
  const std::string id = item.item.id;
  items_[id] = std::move(item);
  emit(out, t, ActionKind::new_part, std::nullopt, id, subject, reason);
}

bool ActionDetector::absorb_late_part(const SceneChange& change, const StableObject& object) {
  const std::string label = object.object.label();
  for (auto& [id, item] : items_) {
    if (!item.item.is_assembly || !item.structure || item.recognised.empty()) continue;
    if (change.t - item.item.since > options_.late_part_window) continue;
    if (std::hypot(item.item.position.x - object.object.position.x,
                   item.item.position.y - object.object.position.y) > options_.late_part_radius)
      continue;
    long in_structure = 0;
    for (const auto& p : item.structure->parts()) in_structure += p.kind() == label;
    const long seen = std::count(item.recognised.begin(), item.recognised.end(), label);
    if (seen >= in_structure) continue;
    item.recognised.push_back(label);
    item.tracks.push_back(object.track);
    track_item_[object.track] = id;
    return true;
  }
  return false;
}

void ActionDetector::on_new_part(const SceneChange& change, const StableObject& object,
                                 std::vector<ActionEvent>& out) {
  const std::string label = object.object.label();
  if (absorb_late_part(change, object)) return;
  // Footnote 4 of p. 47: a new part while a hand holds a similar one (same type and
  // colour) was placed by that hand; a recognised activity's hand is asked first.
  const Hand first = hinted_hand(change.t).value_or(Hand::left);
  for (Hand h : {first, other(first)}) {
    const auto& held = hands_.hand(h);
    if (!held || !held->structure || !held->structure->is_part() ||
        held->structure->part().kind() != label)
      continue;
    Held placed = hands_.release(h);
    Item item;
    item.item.id = placed.id;
    item.item.notation = label;
    item.item.position = object.object.position;
    item.item.since = change.t;
    item.tracks = {object.track};
    item.structure = placed.structure;
    track_item_[object.track] = placed.id;
    items_[placed.id] = item;
    const std::string by_activity = use_hand_hint(h);
    emit(out, change.t, ActionKind::place, h, placed.id, placed.label,
         label + " new (" + change.reason + ") while the " + std::string(to_string(h)) +
             " hand held a similar part: Place (p. 47, footnote 4)" + by_activity);
    return;
  }
  add_part(change.t, object, out,
           label + " new (" + change.reason +
               ") and no hand holds a similar part: New, a part added to the table");
}

void ActionDetector::on_new_group(const SceneChange& change, std::vector<ActionEvent>& out) {
  // The recognised parts: every part of the cluster, the parts of a recognised assembly.
  std::vector<std::string> recognised;
  std::optional<assembly::Assembly> visual;
  TablePosition centre;
  for (const auto& o : change.objects) {
    centre.x += o.object.position.x / static_cast<double>(change.objects.size());
    centre.y += o.object.position.y / static_cast<double>(change.objects.size());
    if (!o.object.is_assembly()) {
      recognised.push_back(o.object.label());
      continue;
    }
    if (auto a = assembly::parse_assembly(o.object.assembly)) {
      for (const auto& p : a->parts()) recognised.push_back(p.kind());
      if (change.objects.size() == 1) visual = a.value();
    }
  }

  std::vector<Candidate> candidates;
  // Candidates of a recognised activity's hand first: it wins a tie.
  const Hand first = hinted_hand(change.t).value_or(Hand::left);
  for (Hand h : {first, other(first)}) {
    const auto& held = hands_.hand(h);
    if (held && held->structure && held->structure->is_complete())
      candidates.push_back({ActionKind::place, h, std::nullopt, *held->structure});
    if (held && held->structure && held->structure->is_partial() && hands_.is_empty(other(h)))
      candidates.push_back({ActionKind::connect, h, std::nullopt, *held->structure});
  }
  std::string connect_problem;
  if (hands_.both_full()) {
    if (auto c = hands_.connect(ConnectMode::screw_only))
      candidates.push_back({ActionKind::screw, c->bolt_hand, c.value(), c->result});
    else
      connect_problem = c.error().message;
  }
  const Candidate* best = nullptr;
  for (auto& c : candidates) {
    c.fraction = matched_fraction(c.structure, recognised);
    auto distance = [&](const Candidate& x) {
      return std::abs(static_cast<double>(x.structure.size()) -
                      static_cast<double>(recognised.size()));
    };
    if (!best || c.fraction > best->fraction ||
        (c.fraction == best->fraction && distance(c) < distance(*best)))
      best = &c;
  }
  std::string seen;
  for (const auto& r : recognised) seen += (seen.empty() ? "" : ", ") + r;
  // The reason names at most kPartsNamed parts: it is repeated in the reason of every part of
  // the group (8 lines of 8 000 parts printed 1 GB when it named them all).
  constexpr std::size_t kPartsNamed = 12;
  std::string named;
  for (std::size_t i = 0; i < recognised.size() && i < kPartsNamed; ++i)
    named += (named.empty() ? "" : ", ") + recognised[i];
  if (recognised.size() > kPartsNamed)
    named += ", … and " + std::to_string(recognised.size() - kPartsNamed) + " more";
  const std::string what =
      std::to_string(change.objects.size() == 1 ? recognised.size() : change.objects.size()) +
      " new parts at once (" + named + ")";

  if (best && best->fraction >= options_.placed_fraction) {
    const Candidate chosen = *best;
    const std::string share = percent(chosen.fraction) + " of the recognised parts are in " +
                              assembly::print_notation(chosen.structure) +
                              " (>= " + percent(options_.placed_fraction) + ", p. 138)";
    std::string id;
    Hand hand = chosen.hand;
    if (chosen.before == ActionKind::screw) {
      const auto& c = *chosen.connection;
      id = result_id(c);
      hands_.apply(c, id);
      auto& e = emit(out, change.t, ActionKind::screw, c.bolt_hand, id, c.bolt_label,
                     "Screw inferred: " + what +
                         " and the hands' contents make a complete "
                         "assembly (p. 44); " +
                         c.other_label + " screwed onto " + c.bolt_label);
      e.object = c.other_label;
      e.result = assembly::print_notation(c.result);
    } else if (chosen.before == ActionKind::connect) {
      id = hands_.hand(hand)->id;
      auto& e = emit(out, change.t, ActionKind::connect, hand, id,
                     assembly::print_notation(chosen.structure),
                     "Connect inferred: " + what + " while only the incomplete " +
                         assembly::print_notation(chosen.structure) + " was held (p. 138)");
      e.result = e.subject;
    } else {
      id = hands_.hand(hand)->id;
    }
    Held placed = hands_.release(hand);
    Item item;
    item.item.id = placed.id;
    item.item.notation = placed.label;
    item.item.is_assembly = true;
    item.item.position = centre;
    item.item.since = change.t;
    item.structure = placed.structure;
    item.recognised = recognised;
    for (const auto& o : change.objects) {
      item.tracks.push_back(o.track);
      track_item_[o.track] = placed.id;
    }
    items_[placed.id] = item;
    const std::string by_activity = use_hand_hint(hand);
    emit(out, change.t, ActionKind::place, hand, placed.id, placed.label,
         what + ": Place, " + share + by_activity);
    fusions_.push_back(
        {change.t, placed.id, chosen.structure, visual, recognised, chosen.fraction});
    auto& f = emit(out, change.t, ActionKind::fusion, std::nullopt, placed.id, placed.label,
                   "process structure from the hands and the table camera's " +
                       std::string(visual ? "recognised assembly" : "parts") +
                       " handed on for liaison-graph fusion (§7.2)");
    f.object = visual ? assembly::print_notation(*visual) : seen;
    return;
  }

  std::string why;
  if (best) {
    why = what + ", but the best candidate " + assembly::print_notation(best->structure) +
          " contains only " + percent(best->fraction) + " of them (< " +
          percent(options_.placed_fraction) + ", p. 138)";
    emit(out, change.t, ActionKind::error, std::nullopt, "", seen,
         why + "; the hand states stay as they are");
  } else if (!hands_.both_empty()) {
    why = what + ", but no hand holds an assembly that could have been placed" +
          (connect_problem.empty() ? "" : " (" + connect_problem + ")");
    emit(out, change.t, ActionKind::error, std::nullopt, "", seen,
         why + "; the hand states stay as they are");
  } else {
    why = what + " while both hands were empty";
  }
  // The objects are on the table all the same (partial closed world, p. 47).
  for (const auto& o : change.objects) {
    if (!o.object.is_assembly()) {
      add_part(change.t, o, out, why + ": New");
      continue;
    }
    Item item;
    item.item.id = new_assembly_id();
    item.item.notation = o.object.assembly;
    item.item.is_assembly = true;
    item.item.position = o.object.position;
    item.item.since = change.t;
    item.tracks = {o.track};
    if (auto a = assembly::parse_assembly(o.object.assembly)) {
      item.structure = a.value();
      item.item.notation = assembly::print_notation(a.value());
    }
    track_item_[o.track] = item.item.id;
    const std::string id = item.item.id;
    const std::string notation = item.item.notation;
    items_[id] = std::move(item);
    emit(out, change.t, ActionKind::new_part, std::nullopt, id, notation, why + ": New");
  }
}

bool ActionDetector::connect_now(double t, const std::string& type, const std::string& why,
                                 std::vector<ActionEvent>& out) {
  const bool put = type.rfind("Put", 0) == 0, screw = type.rfind("Screw", 0) == 0;
  if (!options_.connect_at_once || !(put || screw) || !hands_.both_full()) return false;
  auto c = hands_.connect(put ? ConnectMode::put_only : ConnectMode::screw_only);
  if (!c) return false;
  const std::string id = result_id(c.value());
  hands_.apply(c.value(), id);
  auto& e = emit(out, t, c->kind, c->bolt_hand, id, c->bolt_label,
                 why + ": " + c->other_label + (put ? " put onto " : " screwed onto ") +
                     c->bolt_label + " at once (both hands were full; p. 134-135)");
  e.object = c->other_label;
  e.result = assembly::print_notation(c->result);
  sync_table();
  scene_.history.push_back(e);
  recognised_checked_ = scene_.history.size();
  connect_hint_.reset();
  return true;
}

void ActionDetector::take_activity(double t, const ActivityObservation& activity, double window) {
  scene_.t = std::max(scene_.t, t);
  if (!activity.connect.empty() &&
      connect_now(t, activity.connect,
                  "the recognised activity " + activity.model + " (" + activity.connect + ")",
                  connected_))
    return;
  if (activity.hand) hand_hint_ = ActivityHint{t, t + window, activity};
  if (!activity.connect.empty()) connect_hint_ = ActivityHint{t, t + window, activity};
}

std::optional<Hand> ActionDetector::hinted_hand(double t) const {
  if (!hand_hint_ || t > hand_hint_->until) return std::nullopt;
  return hand_hint_->activity.hand;
}

std::string ActionDetector::use_hand_hint(Hand chosen) {
  // The hint is for the next Pick or Place only, whether or not it chose its hand.
  if (!hand_hint_) return "";
  const ActivityHint hint = *hand_hint_;
  hand_hint_.reset();
  if (scene_.t > hint.until || hint.activity.hand != chosen) return "";
  std::ostringstream out;
  out << "; the " << to_string(chosen) << " hand as the recognised activity " << hint.activity.model
      << " (p_end " << hint.activity.p_end << ", t=" << hint.t << ") says";
  return out.str();
}

namespace {
bool same_action(ActionKind inferred, ActionKind recognised) {
  const auto connect = [](ActionKind k) { return k == ActionKind::put || k == ActionKind::screw; };
  return inferred == recognised || (connect(inferred) && connect(recognised));
}

// "Pick(red-round-bolt)", "Put".
std::string recognised_name(const RecognisedHandAction& a) {
  std::string name(to_string(a.kind));
  name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  return a.label.empty() ? name : name + "(" + a.label + ")";
}
}  // namespace

std::string ActionDetector::recognised_text(const RecognisedHandAction& a) const {
  std::ostringstream out;
  out << recognised_name(a);
  if (a.hand) out << " by the " << to_string(*a.hand) << " hand";
  out << " recognised at t=" << a.t << " (p_end " << a.p_end;
  if (!a.object.empty()) out << ", object " << a.object;
  if (a.kind == ActionKind::pick && !a.object.empty())
    out << " with P_O share " << a.p << ", Eq. 6.9";
  out << ")";
  return out.str();
}

std::vector<ActionEvent> ActionDetector::take_recognised(const RecognisedHandAction& action,
                                                         double window) {
  std::vector<ActionEvent> out = settle_recognised(action.t);
  scene_.t = std::max(scene_.t, action.t);
  const std::string what = recognised_text(action);
  // The table camera was first: a change it caused within the window confirms the action.
  for (size_t i = scene_.history.size(); i-- > recognised_checked_;) {
    const ActionEvent inferred = scene_.history[i];
    if (inferred.t < action.t - window) break;
    if (!same_action(inferred.kind, action.kind)) continue;
    recognised_checked_ = scene_.history.size();
    if (action.kind == ActionKind::pick && action.hand && inferred.hand &&
        *inferred.hand != *action.hand && hands_.is_empty(*action.hand) &&
        !hands_.is_empty(*inferred.hand) && hands_.hand(*inferred.hand)->id == inferred.id) {
      hands_.take(*action.hand, hands_.release(*inferred.hand));
      emit(out, action.t, ActionKind::pick, action.hand, inferred.id, inferred.subject,
           inferred.subject + " is in the " + std::string(to_string(*action.hand)) +
               " hand, not the " + std::string(to_string(*inferred.hand)) + ": " + what +
               " (the table camera decides what was picked, action recognition which hand)");
      sync_table();
      for (const auto& e : out) scene_.history.push_back(e);
      recognised_checked_ = scene_.history.size();
    }
    return out;
  }
  if ((action.kind == ActionKind::put || action.kind == ActionKind::screw) &&
      connect_now(action.t, action.kind == ActionKind::put ? "Put" : "Screw", what, out))
    return out;
  ActivityObservation hint;
  hint.model = recognised_name(action) + " (action recognition)";
  hint.p_end = action.p_end;
  hint.hand = action.hand;
  if (action.kind == ActionKind::put) hint.connect = "Put";
  if (action.kind == ActionKind::screw) hint.connect = "Screw";
  take_activity(action.t, hint, window);
  pending_.push_back({action, action.t + window, scene_.history.size()});
  return out;
}

std::vector<ActionEvent> ActionDetector::settle_recognised(double t) {
  std::vector<ActionEvent> out;
  std::vector<PendingRecognised> waiting;
  for (const auto& p : pending_) {
    if (t <= p.until) {
      waiting.push_back(p);
      continue;
    }
    bool confirmed = false;
    for (size_t i = p.history_at; i < scene_.history.size() && !confirmed; ++i)
      confirmed =
          scene_.history[i].t <= p.until && same_action(scene_.history[i].kind, p.action.kind);
    if (!confirmed) apply_recognised_alone(p, out);
  }
  pending_ = std::move(waiting);
  if (!out.empty()) {
    sync_table();
    for (const auto& e : out) scene_.history.push_back(e);
    recognised_checked_ = scene_.history.size();
  }
  // The connections take_activity made (already in the history) come first.
  if (!connected_.empty()) {
    out.insert(out.begin(), connected_.begin(), connected_.end());
    connected_.clear();
  }
  return out;
}

void ActionDetector::apply_recognised_alone(const PendingRecognised& p,
                                            std::vector<ActionEvent>& out) {
  const RecognisedHandAction& a = p.action;
  std::ostringstream window;
  window << p.until - a.t;
  const std::string what = recognised_text(a);
  const std::string unseen = "; the table camera saw no part " +
                             std::string(a.kind == ActionKind::place ? "appear" : "disappear") +
                             " within " + window.str() + " s";
  const auto refuse = [&](const std::string& why) {
    emit(out, p.until, ActionKind::error, a.hand, a.object, a.label,
         what + unseen + ", but " + why + ": the hand states stay as they are (p. 47)");
  };
  if (a.kind == ActionKind::pick && a.hand) {
    if (!hands_.is_empty(*a.hand))
      return refuse("the " + std::string(to_string(*a.hand)) + " hand holds " +
                    hands_.hand(*a.hand)->label);
    std::optional<Held> held;
    if (auto part = assembly::parse_part(a.label))
      if (auto structure = assembly::Assembly::of(part.value()))
        held = Held::of(structure.value(), a.object);
    hands_.take(*a.hand, held ? *held : Held::unknown(a.label.empty() ? "?" : a.label, a.object));
    emit(out, p.until, ActionKind::pick, a.hand, a.object, a.label,
         what + unseen + ": action recognition alone updates the hand states (p. 135)");
    return;
  }
  if (a.kind == ActionKind::place && a.hand) {
    // After a Put/Screw the result is in the bolt's hand by Fig. 2.12's convention; which
    // hand really holds it, action recognition sees (p. 111).
    Hand from = *a.hand;
    std::string moved;
    const auto& other_held = hands_.hand(other(from));
    if (hands_.is_empty(from) && other_held && other_held->structure &&
        !other_held->structure->is_part()) {
      moved = "; the assembly was in the " + std::string(to_string(other(from))) +
              " hand by the connection's convention (the bolt's hand, Fig. 2.12), action "
              "recognition saw the " +
              std::string(to_string(from)) + " hand place it";
      from = other(from);
    }
    if (hands_.is_empty(from))
      return refuse("the " + std::string(to_string(from)) + " hand is empty");
    const Held placed = hands_.release(from);
    emit(out, p.until, ActionKind::place, a.hand, placed.id, placed.label,
         what + unseen + ": the hand is empty; the part is on the table once the camera sees it" +
             moved);
    return;
  }
  if (a.kind == ActionKind::put || a.kind == ActionKind::screw) {
    auto c =
        hands_.connect(a.kind == ActionKind::put ? ConnectMode::put_only : ConnectMode::screw_only);
    if (!c) return refuse(c.error().message);
    const std::string id = result_id(c.value());
    hands_.apply(c.value(), id);
    auto& e = emit(out, p.until, c->kind, c->bolt_hand, id, c->bolt_label,
                   what + unseen + ": action recognition alone connects the two hands' contents");
    e.object = c->other_label;
    e.result = assembly::print_notation(c->result);
    return;
  }
  refuse("it names no hand");
}

void ActionDetector::sync_table() {
  scene_.table.clear();
  for (const auto& [id, item] : items_) scene_.table.push_back(item.item);
  std::sort(scene_.table.begin(), scene_.table.end(), [](const TableItem& a, const TableItem& b) {
    if (a.is_assembly != b.is_assembly) return !a.is_assembly;
    return id_number(a.id) < id_number(b.id);
  });
  scene_.hands = hands_.states();
}

}  // namespace werkbank::reasoning

namespace werkbank::reasoning {

bool ActionDetector::id_in_use(const std::string& id) const {
  if (items_.count(id)) return true;
  for (Hand h : {Hand::left, Hand::right})
    if (const auto& held = hands_.hand(h); held && held->id == id) return true;
  return false;
}

void ActionDetector::reserve_id(const std::string& id) {
  if (id.size() < 2 || !std::isdigit(static_cast<unsigned char>(id[1]))) return;
  const int n = id_number(id);
  if (id.front() == 'p') next_part_ = std::max(next_part_, n + 1);
  if (id.front() == 'a') next_assembly_ = std::max(next_assembly_, n + 1);
}

void ActionDetector::start_from(const SceneState& scene) {
  items_.clear();
  track_item_.clear();
  consumed_tracks_.clear();
  fusions_.clear();
  hands_ = TwoHandModel();
  next_part_ = 1;
  next_assembly_ = 1;
  for (const auto& t : scene.table) {
    Item item;
    item.item = t;
    if (auto a = assembly::parse_assembly(t.notation)) item.structure = std::move(a).value();
    items_[t.id] = std::move(item);
    reserve_id(t.id);
  }
  for (Hand h : {Hand::left, Hand::right}) {
    const auto& c = scene.hand(h);
    if (c.empty()) continue;
    auto a = assembly::parse_assembly(c.notation);
    hands_.take(h, a ? Held::of(std::move(a).value(), c.id) : Held::unknown(c.notation, c.id));
    reserve_id(c.id);
  }
  for (const auto& e : scene.history) reserve_id(e.id);
  scene_ = scene;
  sync_table();
}

Result<ActionEvent> ActionDetector::apply_observed(const ObservedAction& action) {
  using R = Result<ActionEvent>;
  std::vector<ActionEvent> out;
  const double t = std::max(scene_.t, action.t);
  switch (action.kind) {
    case ActionKind::pick: {
      auto found = items_.find(action.id);
      if (found == items_.end())
        return R::failure("no table item has the id \"" + action.id + "\"");
      auto hand = hands_.picking_hand(action.hand);
      if (!hand) return R::failure(hand.error().message);
      const Item item = found->second;
      items_.erase(found);
      for (int track : item.tracks) {
        track_item_.erase(track);
        consumed_tracks_.insert(track);
      }
      const std::string label =
          item.structure ? assembly::print_notation(*item.structure) : item.item.notation;
      hands_.take(*hand, item.structure ? Held::of(*item.structure, item.item.id)
                                        : Held::unknown(label, item.item.id));
      emit(out, t, ActionKind::pick, *hand, item.item.id, label,
           "observed: the " + std::string(to_string(*hand)) + " hand picked " + label +
               " from the table (Fig. 2.12 Pick)");
      break;
    }
    case ActionKind::put:
    case ActionKind::screw: {
      const bool put = action.kind == ActionKind::put;
      auto c = hands_.connect(put ? ConnectMode::put_only : ConnectMode::screw_only, action.hand);
      if (!c) return R::failure(c.error().message);
      std::string id = action.id;
      if (!id.empty() && id_in_use(id) && id != hands_.hand(Hand::left)->id &&
          id != hands_.hand(Hand::right)->id)
        return R::failure("the id \"" + id + "\" is in use");
      if (id.empty()) id = result_id(*c);
      reserve_id(id);
      hands_.apply(*c, id);
      auto& e = emit(out, t, c->kind, c->bolt_hand, id, c->bolt_label,
                     "observed: " + c->other_label + (put ? " put onto " : " screwed onto ") +
                         c->bolt_label + " (Fig. 2.12 " + (put ? "Put" : "Screw") + ")");
      e.object = c->other_label;
      e.result = assembly::print_notation(c->result);
      break;
    }
    case ActionKind::unscrew: {
      auto d = hands_.disconnect(action.hand);
      if (!d) return R::failure(d.error().message);
      // What comes apart gets back the scene id it had before it was joined (the pick of
      // that part), when that id is free; an assembly that stays one keeps its id.
      auto earlier_id = [&](const assembly::Assembly& a, bool assembly) {
        const std::string label = assembly::print_notation(a);
        for (auto e = scene_.history.rbegin(); e != scene_.history.rend(); ++e)
          if ((e->kind == ActionKind::pick || e->kind == ActionKind::place) &&
              e->subject == label && !e->id.empty() && !id_in_use(e->id))
            return e->id;
        return assembly ? new_assembly_id() : new_part_id();
      };
      const auto& held = *hands_.hand(d->assembly_hand);
      const std::string rest_id = d->rest.is_part() ? earlier_id(d->rest, false) : held.id;
      const std::string removed_id = earlier_id(d->removed, !d->removed.is_part());
      const std::string removed = assembly::print_notation(d->removed);
      const std::string rest = assembly::print_notation(d->rest);
      hands_.apply(*d, rest_id, removed_id);
      auto& e = emit(
          out, t, ActionKind::unscrew, d->assembly_hand, rest_id, d->assembly_label,
          "observed: " + removed + (d->was_complete ? " unscrewed from " : " taken off ") +
              d->assembly_label + " into the " + std::string(to_string(other(d->assembly_hand))) +
              " hand (the undo of " + (d->was_complete ? "Screw" : "Put") + ")");
      e.object = removed;
      e.result = rest;
      break;
    }
    case ActionKind::place: {
      auto hand = hands_.placing_hand(action.hand);
      if (!hand) return R::failure(hand.error().message);
      Held placed = hands_.release(*hand);
      Item item;
      item.item.id = placed.id;
      item.item.notation = placed.label;
      item.item.is_assembly = placed.structure && !placed.structure->is_part();
      item.item.position = action.position;
      item.item.since = t;
      item.structure = placed.structure;
      items_[placed.id] = item;
      emit(out, t, ActionKind::place, *hand, placed.id, placed.label,
           "observed: the " + std::string(to_string(*hand)) + " hand placed " + placed.label +
               " on the table (Fig. 2.12 Place)");
      break;
    }
    case ActionKind::new_part: {
      if (action.id.empty()) return R::failure("a new part needs an id");
      if (id_in_use(action.id)) return R::failure("the id \"" + action.id + "\" is in use");
      auto structure = assembly::parse_assembly(action.notation);
      if (!structure) return R::failure(structure.error().message);
      Item item;
      item.item.id = action.id;
      item.item.notation = action.notation;
      item.item.is_assembly = action.is_assembly;
      item.item.position = action.position;
      item.item.since = t;
      item.structure = std::move(structure).value();
      items_[action.id] = item;
      reserve_id(action.id);
      emit(out, t, ActionKind::new_part, std::nullopt, action.id, action.notation,
           "observed: " + action.notation + " added to the table (Fig. 2.12 New)");
      break;
    }
    default:
      return R::failure("an observed action is pick, put, screw, unscrew, place or new, not " +
                        std::string(to_string(action.kind)));
  }
  scene_.t = t;
  sync_table();
  remember(out.front());
  return out.front();
}

}  // namespace werkbank::reasoning
