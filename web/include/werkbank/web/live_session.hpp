#pragma once
// LiveSession: a Workbench (pipeline/workbench.hpp) running on its own thread in real time,
// with a text dialog attached, seen through views that other threads (an HTTP server's) read
// at any moment — the thesis's "virtual scene" that shows what the system sees and believes
// (p. 32, p. 121), for a web page.
//
// Inputs: a factory that makes one round's Workbench with its sources (a simulated session,
// recorded streams, a camera); typed utterances (say()). Outputs, each one JSON object:
//   scene       {"round","t","done","scene":{table,hands,history},"activities":[…],
//                "stored":[…],"observations","transcript":[{"round","t","text","reply"}…],
//                "guide":…} (the transcript is kept across rounds; "guide" as below)
//   guide       the plan the dialog guides along (dialog::Dialog::guide_state()):
//                {"name","current","mistake","steps":[{"step","argument","said"}…]}, or null
//   person      the person camera's last frame: {"t","frame","width","height","regions":[…],
//                "hands":[…],"tracks":{"left":[[x,y]…],"right":[…]},"context_areas":[{"hand",
//                "model","importance","type","x","y","radius","from","to"}…]} and the frame
//                as JPEG
//   table       the table camera's last recognition result {"t","objects":[…]}; with a
//                table_painter also "image":{"frame","width","height","parts":[{"id","label",
//                "box":[x,y,w,h]}]} (the scene's table contents as the painter draws them)
//                and each object's image position "u","v"; the image as JPEG
//   assemblies  every assembly of the scene (table and hands) with its SVG picture and
//                liaison lines, and the ones fused and stored
//   health      {"status":"ok","round","running","done","packets","lag_ms","max_lag_ms",
//                "late_packets" (pushed > 40 ms after due),…}
// and a numbered stream of messages ("scene", "person", "table", "event", "reset") with
// every change, for Server-Sent Events; a reconnecting client asks for those after the last
// number it saw.
//
// The Workbench is touched only by the session's thread: sources are paced against the wall
// clock (a packet of time t is pushed at start + (t - t0) / speed), and between packets the
// thread answers the utterances waiting in say(), as text observations at the current time.
// Views are rebuilt after each packet that changed them.
//
//   LiveSession live([](int round) { return make_workbench(round); }, &store, {});
//   live.start();
//   live.say("what is in my left hand?", 5s);   // {"input":…,"reply":"Your left hand …",…}
//   live.scene_json();
//   live.stop();

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/store.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/table_painter.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::web {

struct LiveSessionOptions {
  // Session seconds per wall-clock second: 1 = real time, 2 = twice as fast; 0 = no pacing
  // (every packet at once, for tests).
  double speed = 1.0;
  // Rounds to run (each a new Workbench from the factory, a new scene); 0 = until stopped.
  int rounds = 1;
  // Wall-clock seconds between two rounds.
  double pause_between_rounds = 2.0;
  int kept_messages = 2000;    // the stream's messages kept for reconnecting clients
  int track_length = 50;       // person-camera hand positions kept per hand
  int transcript_length = 50;  // dialog turns kept in the scene view
  int jpeg_quality = 85;       // of the person-camera frame
  // Wall-clock seconds between two person-camera views (12.5 per second: a page stays
  // light; the frames between still go through every stage).
  double person_interval = 0.08;
  // The action domain (data/domains/NAME/actions.json, or a path) whose context areas are
  // drawn around the hands (web/context_areas.hpp); "" = none.
  std::string action_domain = "construction";
  // Paints the scene's table contents when there is no table camera image, only its
  // recognition results (`--sim`: scenarios::simulated_table_painter); the view serves that
  // image with the parts' boxes. None: no table image.
  std::shared_ptr<const pipeline::TablePainter> table_painter;
  Status validate() const;
};

// One message of the live stream.
struct LiveMessage {
  long long id = 0;  // 1, 2, … in the order posted
  std::string type;  // "scene", "person", "table", "event", "reset"
  std::string data;  // one JSON object
};

// An utterance the person says in a round when the session reaches `t`, before the first
// packet at or after it (`werkbank serve --sim --guided`: "let's build the model 3" as the
// plan's first step is due).
struct Opening {
  double t = 0;
  std::string text;
};

class LiveSession {
 public:
  // Makes the Workbench of round 1, 2, … with its sources added; a failure ends the rounds
  // (and is reported in problems()).
  using RoundFactory = std::function<Result<pipeline::Workbench>(int round)>;

  // `store` (the dialog's named assemblies) may be null; it must outlive the session.
  LiveSession(RoundFactory factory, assembly::AssemblyStore* store, LiveSessionOptions options);
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;
  ~LiveSession();  // stops

  // Problems of the Workbench and of the rounds (malformed lines, a round that cannot start)
  // also go here as they happen, on the session's thread; set before start().
  void on_problem(std::function<void(const std::string&)> report);
  // The opening utterance of round 1, 2, … (none when nullopt); set before start(). Its reply
  // goes into the transcript like a typed one.
  void opening(std::function<std::optional<Opening>(int round)> opening);
  void start();
  // Stops the rounds, ends waiting say() and messages_after() calls, joins the thread.
  void stop();

  std::string scene_json() const;
  std::string person_json() const;  // "" before the first person-camera frame
  std::string person_jpeg() const;  // JPEG bytes; "" before the first frame
  std::string table_json() const;   // "" before the first table recognition result
  std::string table_jpeg() const;   // the painted table image (table_painter); "" otherwise
  std::string assemblies_json() const;
  std::string guide_json() const;  // "null" when the dialog guides no plan
  std::string health_json() const;

  // The dialog's reply (dialog::to_json, plus "t", "round" and the "hands" it answered about) to an
  // utterance on the live scene; fails when no Workbench is running or the session's thread
  // did not answer within `timeout`.
  Result<std::string> say(std::string text, std::chrono::milliseconds timeout);

  // The messages numbered after `after` (at most `limit`), waiting up to `wait` for one.
  std::vector<LiveMessage> messages_after(long long after, std::chrono::milliseconds wait,
                                          int limit = 200) const;
  long long last_message_id() const;
  bool stopping() const;
  std::vector<std::string> problems() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::web
