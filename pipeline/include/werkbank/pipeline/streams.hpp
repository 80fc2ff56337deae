#pragma once
// The typed streams between the Workbench's stages (docs/streams.md, "Data flow"), each with its
// JSON Lines form, so that any stage can be recorded, replayed from its boundary and tested
// without the stages before it (CONVENTIONS.md 11).
//
//   stream        value                      JSON Lines form (one object per line)
//   image         Image (person camera)      pixels not written; a recording's image.jsonl
//                                             notes {"t":…,"stream":"image","width":…,"height":…}
//   regions       perception::RegionsFrame   perception/regions_io.hpp (to_json_line,
//                                             parse_regions_line): {"t":…,"stream":"regions",
//                                             "regions":[{"cx":…,"cy":…,"area":…,"bbox":[x,y,w,h],
//                                             "face":false,"polygon":[…]}]}
//   hands         ImageHands (image pixels)  reasoning's hands line (reasoning/observation.hpp
//                                             to_json_line(t, hands), parse_observation_line):
//                                             {"t":…,"stream":"hands","hands":[{"hand":"left",
//                                             "x":…,"y":…}]}
//   observations  reasoning::Observation     table / hands (table units) / text / activity
//                                             lines (reasoning/observation.hpp to_json_line)
//   events        WorkbenchEvent             action events of reasoning/events.hpp, activity
//                                             lines, {"event":"stored",…}, {"event":"reply",…},
//                                             {"event":"change",…}
//
// One format per stream: each module owns the reader and writer of its stream types, so the
// Workbench records what `werkbank skin run --jsonl`, `werkbank track` and `werkbank gestures
// recognise` write, and replays what they read. This file writes and reads only the
// Workbench's own events.
//
// Readers take what the writers write; a malformed line is the caller's to report
// (core::JsonLinesReader: "FILE:LINE: reason - skipped").

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::pipeline {

enum class StreamType { image, regions, hands, observations, events };
std::string_view to_string(StreamType stream);  // "image", "regions", …
std::optional<StreamType> stream_type_from_string(std::string_view word);

// The regions stream is perception's (thesis p. 85; perception/regions_io.hpp).
using RegionsFrame = perception::RegionsFrame;

// The hands stream: the two hands in the person camera's image (pixels, x right, y towards
// the table) at time t, as the tracker gives them (perception::hand_observations: left first,
// a hand the tracker has not selected yet missing). Written as reasoning's hands line,
// reasoning::to_json_line(t, hands).
struct ImageHands {
  double t = 0;
  std::vector<reasoning::HandObservation> hands;
};

// The two hands as the stages after the tracker see them: each hand where a hands frame last
// had it (a frame names only the hands the tracker has selected, so a hand missing from one
// frame stays where it was). Activity recognition starts once both are known; action
// recognition of a one-handed domain (the office: the right hand) once its hand is.
//
//   HandPair pair;
//   pair.see(hands.hands);
//   if (auto both = pair.positions()) recogniser.step(both->first, both->second, t);
class HandPair {
 public:
  using Position = std::array<double, 2>;  // x, y in image pixels
  void see(const std::vector<reasoning::HandObservation>& hands);
  const std::optional<Position>& left() const { return left_; }
  const std::optional<Position>& right() const { return right_; }
  // Left and right once the hands `needed` asks for are known, else nullopt. A hand not
  // needed and not yet seen takes the other hand's position (and {0, 0} when neither is).
  std::optional<std::pair<Position, Position>> positions(std::array<bool, 2> needed = {true,
                                                                                       true}) const;

 private:
  std::optional<Position> left_, right_;
};

// A placed assembly after fusion (thesis §7.2) and storage in the assembly database.
struct StoredAssembly {
  double t = 0;
  std::string scene_id;                    // the scene's id of the placed assembly ("a1")
  long long database_id = 0;               // db::AssemblyId; 0 when no database is attached
  bool inserted = false;                   // false: the database had this structure already
  std::string notation;                    // the process notation when fusion confirmed it, else ""
  std::vector<std::string> liaison_lines;  // the fused liaison graph, one line per bolt
  // §7.2's two inputs of the fusion: the visual liaison graph (the assembly the table camera
  // recognised; empty when it saw only parts, and the process structure stood in for it) and
  // the process structure's graph (what the hands built). JSON "visual" and "process", written
  // when the visual graph is not empty.
  std::vector<std::string> visual_lines, process_lines;
  std::string canonical_key;        // its canonical key (assembly/liaison.hpp)
  std::vector<std::string> report;  // fusion's steps, in words
};

// What the Workbench tells its subscribers, in the order it happened.
struct WorkbenchEvent {
  enum class Kind {
    change,    // a scene change of the part memory (reasoning::SceneChange); not logged
    action,    // an inferred action (reasoning::ActionEvent), fusion hand-offs included
    activity,  // a recognised activity taken by the symbolic layer
    stored,    // a placed assembly fused and stored
    reply,     // the text responder's answer to a text observation
  };
  Kind kind = Kind::action;
  double t = 0;
  reasoning::SceneChange change;            // kind == change
  reasoning::ActionEvent action;            // kind == action
  reasoning::ActivityObservation activity;  // kind == activity
  StoredAssembly stored;                    // kind == stored
  std::string text, reply;                  // kind == reply: the utterance and the answer
};
std::string_view to_string(WorkbenchEvent::Kind kind);  // "action", "activity", …

// One JSON object, no newline: a change {"t":…,"event":"change","change":"new","reason":…},
// an action reasoning's event line, an activity the
// observation line, a stored assembly {"t":…,"event":"stored","id":"a1","db_id":…,
// "notation":…,"liaison":[…],"canonical_key":…}, a reply {"t":…,"event":"reply","text":…,
// "reply":…}.
std::string to_json_line(const WorkbenchEvent& event);
// Reads one line of the events stream back (a recording's events.jsonl): an action event
// (reasoning::parse_action_event), an activity (reasoning::parse_observation_line), a stored
// assembly, a reply or a change (its kind and reason). The error says what is wrong without
// the line number ("not a JSON object", "unknown event \"jump\" (…)").
Result<WorkbenchEvent> parse_event_line(std::string_view line);

}  // namespace werkbank::pipeline
