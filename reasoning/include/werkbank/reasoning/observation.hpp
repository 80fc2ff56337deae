#pragma once
// Reading observation streams (docs/streams.md): JSON Lines with
// a time `t` in seconds and a `stream` — "table" (the recognised objects of one table image),
// "hands" (hand positions), "objects" (the symbolic scene Θ_t near the person, SceneObject), "text"
// (an utterance), and recognised activities
// ({"event":"activity",…}), and "action" (an observed explicit action a person reports:
// {"t":…,"stream":"action","line":"{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p1\"}"},
// the event line of scene_io.hpp as written, applied through the two-hand model by
// SymbolicSession::apply_observed). Other event lines ({"event":…}) and unknown streams are
// kept as `other` so a reader can say what it skipped. A line that is not JSON, is not an
// object or lacks a numeric `t` is reported with its line number and skipped;
// nothing else in the stream is lost.
//
//   auto stream = read_observations(file, "demo-session.jsonl");
//   for (const auto& p : stream.problems) std::cerr << p.message << "\n";
//   // "demo-session.jsonl:7: not valid JSON (syntax error at byte 12) — skipped"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::reasoning {

struct HandObservation {
  Hand hand = Hand::left;
  TablePosition position;
  // The evidence that the tracked region is a hand, in [0,1] (the tracker's hand score,
  // perception/tracking/hand_tracker.hpp); nullopt when the stream does not say.
  std::optional<double> score{};
};

// One object of the symbolic scene Θ_t (thesis Eq. 6.7/6.13) that the integrated action
// recogniser reads: what object recognition sees near the person, in person-camera image
// pixels, with an id that stays the same from frame to frame (the `objects` stream):
//   {"t":0.04,"stream":"objects","objects":[{"id":"o3","type":"round-bolt","colour":"red",
//    "x":111.0,"y":100.1}]}
// As in the table stream, a placed assembly gives its notation instead of a type
// ({"id":"o6","assembly":"(blue-round-bolt green-cube)","x":…,"y":…}): an object of kind
// assembly, whose `type` reads "assembly" (the type an action's context names for it, and the
// type the recogniser reports for a Connect's result).
struct SceneObject {
  std::string id;
  std::string type;    // "assembly" for an assembly
  std::string colour;  // "" when the recogniser gives none
  TablePosition position;
  std::string assembly = {};  // the notation of an assembly, "" for a part or another object
  bool is_assembly() const { return !assembly.empty(); }
};

// A recognised activity (the `activities` stream, written by perception's recognisers; the
// domain description says which hand acts and which symbolic action the model means):
//   {"t":2.64,"event":"activity","parent":"Pick/Place R","p_end":0.137,"hand":"right",
//    "action":"pick_or_place"}
//   {"t":7.10,"event":"activity","parent":"Connect","p_end":0.21,"action":"connect",
//    "connect":"Put"}
struct ActivityObservation {
  std::string model;         // the recognised parent model ("Pick/Place R", "Connect")
  double p_end = 0;          // its end probability (Eq. 5.10), in [0,1]
  std::optional<Hand> hand;  // the acting hand, when the domain names one
  std::string action;        // the domain's symbolic action ("pick_or_place", "connect"), or ""
  std::string connect;       // a Connect's post-processed type ("Put", "Screw L", …), or ""
  // The evidence that the acting hand(s) were hands: the mean hand score of the last frames
  // (pipeline::PersonCameraOptions::hand_evidence_frames); nullopt when the hands stream had
  // no scores.
  std::optional<double> hand_score{};
};

enum class StreamKind { table, hands, objects, text, activity, action, other };

struct Observation {
  double t = 0;
  StreamKind stream = StreamKind::other;
  int line = 0;                        // 1-based line number in its file, 0 when not from a file
  TableFrame table;                    // stream == table
  std::vector<HandObservation> hands;  // stream == hands
  std::vector<SceneObject> objects;    // stream == objects
  std::string text;                    // stream == text; action: the event line as written
  ActivityObservation activity;        // stream == activity
};

// Parses one line. The error says what is wrong without the line number ("object 2 has no
// \"type\" and no \"assembly\"").
Result<Observation> parse_observation_line(std::string_view line);

struct StreamProblem {
  int line = 0;
  std::string message;  // "SOURCE:LINE: what is wrong — skipped"
};

struct ObservationStream {
  std::vector<Observation> observations;  // in file order
  // Malformed lines, in file order: the first core::kProblemsShown, then one summary (line 0).
  std::vector<StreamProblem> problems;
  // Fails when the stream had lines and none was valid (core::LineProblems::verdict).
  Status verdict = ok_status();
};

// Reads every line of `in`; blank lines are ignored, malformed ones become problems.
ObservationStream read_observations(std::istream& in, std::string_view source);
// As above from a file; fails only when the file cannot be opened.
Result<ObservationStream> load_observations(const std::filesystem::path& path);

// The JSON line of a table frame ({"t":…,"stream":"table","objects":[…]}), as the
// session generator writes it.
std::string to_json_line(const TableFrame& frame);
// {"t":…,"stream":"hands","hands":[{"hand":"left","x":…,"y":…[,"score":…]},…]}
std::string to_json_line(double t, const std::vector<HandObservation>& hands);
// {"t":…,"stream":"objects","objects":[{"id":…,"type":…,"colour":…,"x":…,"y":…},…]}; an
// assembly as {"id":…,"assembly":NOTATION,"x":…,"y":…}

std::string to_json_line(double t, const std::vector<SceneObject>& objects);
// {"t":…,"event":"activity","parent":…,"p_end":…[,"hand":…][,"action":…][,"connect":…]
//  [,"hand_score":…]}
std::string to_json_line(double t, const ActivityObservation& activity);
// Any observation in the form parse_observation_line reads back (table, hands, activity;
// text as {"t":…,"stream":"text","text":…}; an action as {"t":…,"stream":"action","line":…};
// an `other` line as {"t":…,"stream":"other"}).
std::string to_json_line(const Observation& observation);

}  // namespace werkbank::reasoning
