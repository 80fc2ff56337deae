#pragma once
// Workbench: the whole system as one object (issue 11). It owns its sources, runs the stages
// of the data flow (docs/streams.md) in order, owns the one scene state, fuses and stores placed
// assemblies, writes the session and its event log to the database, records every stream
// and tells its subscribers every event, so a dialog, a report or a web page reads the same
// scene.
//
//   person camera ─> [skin] ─regions─> [tracking] ─hands─> [activities] ─┐
//                          objects (Θ_t) ─> [actions with object context] ┤ recognised actions
//   table camera ─> [objects] ─table observations ─────────────────────┤
//   observed actions (event lines a person reports) ────────────────────┼─> [symbolic layer]
//   text (text observations) ───────────────────────────────────────────┘        │ events
//                                                      [fusion] <─ placed assemblies ┘
//                                                         └─> assembly database + session log
//
// A packet enters at its stream's boundary (a person-camera image at skin segmentation, a
// table-camera image at object recognition, a regions frame
// at tracking, …), so a recorded stream replays from where it was recorded. Sources are
// read together in time order (the earliest next packet first; ties in the order added).
// The scene starts empty or from a scene file (options.scene, reasoning/scene_io.hpp).
// An observed explicit action (an action observation: `{"event":"pick","hand":"left",
// "id":"p1"}`) is applied through the detector's two-hand model like every inferred one and
// published as an action event; an impossible one is a problem with its reason (and goes to
// the refusal responder) and changes nothing.
//
//   WorkbenchOptions options;
//   options.memory = load_part_memory_options("").value();
//   options.database = "werkbank.db";            // fuse, store and log the session
//   options.record = "session-1";               // one JSON Lines file per stream
//   auto workbench = Workbench::create(options).value();
//   workbench.add_source(JsonLinesSource::open("-").value());
//   workbench.subscribe([](const WorkbenchEvent& e) { std::cout << to_json_line(e) << "\n"; });
//   workbench.run();
//   workbench.snapshot().scene;                  // table, hands, history
//
// A Workbench is movable, not copyable; callbacks run on the thread that calls run()/push().

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/fusion.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/pipeline/streams.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::pipeline {

// Which stages a Workbench builds and walks: its configuration (each command is one). Every
// stage it names is built and validated by Workbench::create(), so a stage that cannot start
// (a model that is missing or not trained) fails create() with the stage's name; a packet of a
// stream no stage of the configuration reads is an error of push() naming the stream.
//
//   configuration              person_from  person_until  table_camera  symbolic
//   `werkbank skin run`        image        regions       false         false
//   `werkbank track`           regions      hands         false         false
//   `werkbank gestures recog…` hands        observations  false         false
//   `werkbank actions recog…`  nullopt      -             false         false  (actions.models)
//   `werkbank run --person V`  image        (default)     false         true
//   `werkbank run --table V`   image        (default)     true          true
//   table camera only          nullopt      -             true          true
struct StageSelection {
  // The person camera's stages, from the one that reads `person_from` (image: skin
  // segmentation, regions: hand tracking, hands: activity recognition) to the one that writes
  // `person_until` (regions, hands, or observations: recognised activities); nullopt = none.
  std::optional<StreamType> person_from = StreamType::image;
  // nullopt = observations when person_camera.gesture_models names a model file, else hands.
  std::optional<StreamType> person_until;
  // Object recognition on table-camera images (TableObjectStage).
  bool table_camera = false;
  // The symbolic layer and fusion on the observations; without them the run ends at the
  // person camera's last stream (tap_streams gives it; nothing is published).
  bool symbolic = true;
};

struct WorkbenchOptions {
  StageSelection stages;
  reasoning::PartMemoryOptions memory;
  reasoning::ActionDetectorOptions detector;
  // Seconds in which a recognised activity chooses the hand / connection of the next action.
  double activity_window = 2.0;
  assembly::FusionOptions fusion;
  // The assembly database: placed assemblies are stored in it and the session is logged.
  // "" = none (assemblies are still fused; nothing is stored).
  // A file, or a PostgreSQL URI (db::Database::open).
  std::filesystem::path database;
  // The workbench the session and its events are stored under (db::OpenOptions::bench):
  // `--bench NAME`; "" = the host name.
  std::string bench;
  std::string session_title = "workbench session";
  std::string session_started_at;  // ISO 8601 UTC; "" = now (tests inject a time)
  // A folder for one JSON Lines file per stream that carried data (image.jsonl — times and
  // sizes only —, regions.jsonl, hands.jsonl, observations.jsonl, events.jsonl); each
  // replays from its boundary through a JsonLinesSource of that stream. Beside them, not
  // streams: probabilities.jsonl (per person-camera frame, each parent model's end
  // probability, {"t":…,"stream":"probabilities","p_end":{"Connect":0.02,…}}), areas.jsonl
  // (with action recognition, per hands frame the unified context areas,
  // perception::to_json_line: {"t":…,"stream":"areas","objects":[…],"classifiers":[…]}),
  // person-frame.ppm (one person-camera frame, the 50th or the first) and, at the end of
  // run(), timings.json ({"stages":[{"stage","seconds","calls"}]}, with a person camera also
  // "person_camera":{"images","hands_frames","hand_frames","best_hand_score","rejected",
  // "no_hand"}, person_camera()) and scene.json (the scene,
  // reasoning/scene_io.hpp). "" = no recording.
  std::filesystem::path record;
  // A scene file to start from (reasoning::load_scene; table, hands, history); "" = an empty
  // table.
  std::filesystem::path scene;
  // The person camera's stages (stages.person_from, person_until).
  PersonCameraOptions person_camera;
  // The table camera's object recognition (TableObjectStage, with stages.table_camera): what
  // it recognises in a table-camera image (Image::camera == Camera::table) enters the
  // symbolic layer as that image's `table` observation.
  TableCameraOptions table_camera;
  // Action recognition with object context (thesis Ch. 6): with trained models
  // (actions.models), both hands' integrated recognisers run on the hands (the tracker's, a
  // hands stream, or `hands` observations) in the scene of the `objects` observations, and
  // each recognised Pick(X)/Place(X)/Put/Screw enters the symbolic layer
  // (SymbolicStage::take_recognised: the table camera decides what happened on the table,
  // action recognition which hand). Create() fails when the models cannot be used.
  ActionRecognitionOptions actions;
  Status validate() const;
};

// The wall time one stage took over a run: the sum of its process() calls (the stages after
// it not included) and how many there were.
struct StageTiming {
  std::string stage;  // the stage's contract name: "skin segmentation", "symbolic layer", …
  double seconds = 0;
  int calls = 0;
};

// What a reader of the scene gets at one moment.
struct Snapshot {
  reasoning::SceneState scene;                       // table, hands, history
  std::vector<reasoning::TakenActivity> activities;  // recognised activities taken
  std::vector<StoredAssembly> stored;                // the last history_limit fused and stored
  int observations = 0;                              // observations the symbolic layer took
  // With action recognition: the unified context areas of its samples after the last hands
  // frame (ActionStage::last_areas; where a task-based object recogniser should look).
  std::optional<UnifiedAreasFrame> areas;
  // With table-camera images: what object recognition looked at so far (whole images, share
  // of the pixels; TableObjectStage::looked).
  std::optional<TableObjectStage::Looked> table_looked;
};

// The stages `options` configures, in data-flow order (the order a packet walks them), each
// by its contract; nothing is built. Fails on a configuration that does not hold together
// (person_until before person_from, action recognition without the hands stream).
Result<std::vector<StageContract>> stage_list(const WorkbenchOptions& options);

// The part memory options of data/reasoning/part-memory.json, of `file` when given, or no
// filtering at all (PartMemoryOptions::unfiltered) when `unfiltered`.
Result<reasoning::PartMemoryOptions> load_part_memory_options(const std::filesystem::path& file,
                                                              bool unfiltered = false);

class Workbench {
 public:
  using Callback = std::function<void(const WorkbenchEvent&)>;
  // Answers a text observation from the scene (a dialog): the reply is published.
  using TextResponder =
      std::function<std::string(std::string_view text, const reasoning::SceneState& scene)>;
  // Answers an observed action the two-hand model refused (`reason` as in problems()); the
  // reply is published with the event line as its text.
  using RefusalResponder =
      std::function<std::string(const reasoning::Observation& action, std::string_view reason,
                                const reasoning::SceneState& scene)>;

  // Builds every stage of stage_list(options) (a failure names the stage: "activity
  // recognition: FILE is not trained: …"), opens the database (and begins the session) and
  // the recording folder, and loads the scene file.
  static Result<Workbench> create(WorkbenchOptions options);
  Workbench(Workbench&&) noexcept;
  Workbench& operator=(Workbench&&) noexcept;
  ~Workbench();

  void add_source(std::unique_ptr<Source> source);
  // Runs before each packet run() pushes, with the packet's time; a failure stops the run
  // (the recording still gets its timings.json and scene.json) and is what run() returns. A live
  // view paces the sources with it (sleeping until the packet's time) and pushes packets of its own
  // in between (typed text).
  using BeforePacket = std::function<Status(double t)>;
  // Reads every source to its end, in time order. Fails when a packet's stream has no stage
  // in the configuration or the recording cannot be written; malformed lines and failed
  // fusions are problems, not failures. At the end, a source with nothing valid in it
  // (Source::verdict) fails the run, after everything else ran.
  Status run(const BeforePacket& before_packet = {});
  // One packet by hand, at its stream's boundary.
  Status push(const Packet& packet);

  // Every published event, once and in order; returns an id for unsubscribe.
  int subscribe(Callback callback);
  // Every packet as it enters its stage, the ones the stages make included: the person
  // camera's image, the regions skin segmentation found in it, the hands the tracker selected,
  // every observation the symbolic layer takes (a web view draws them; they are not events).
  // One tap; an empty function removes it.
  using StreamTap = std::function<void(const Packet&)>;
  void tap_streams(StreamTap tap);
  // With action recognition: after each hands frame its recognisers stepped on (both hands
  // known), the stage at time t: its last_lines() (each recognised action's event line) and
  // trace_lines(). One callback; an empty function removes it.
  using ActionFrame = std::function<void(const ActionStage& stage, double t)>;
  void on_action_frame(ActionFrame frame);
  void unsubscribe(int id);
  void set_text_responder(TextResponder responder);
  void set_refusal_responder(RefusalResponder responder);
  // Publishes an event of a subscriber's (a dialog's feedback reply, say): while another
  // event is being told it is queued and published right after that event's subscribers
  // ran, in the order queued; otherwise at once. Recorded and logged like every event.
  Status publish(const WorkbenchEvent& event);
  // Starts from `scene` instead of what the Workbench holds (SymbolicSession::start_from).
  void start_from(const reasoning::SceneState& scene);
  // The observation being processed while its events are told (so a subscriber knows what
  // caused an event: the event line of an observed action, say), else null.
  const reasoning::Observation* current_observation() const;
  // Problems ("FILE:LINE: reason - skipped", failed fusions) go here as they happen; by
  // default they are only collected in problems().
  void on_problem(std::function<void(const std::string&)> report);
  // Adds a problem (a subscriber's, say) as if a stage had found it.
  void report_problem(std::string message);

  Snapshot snapshot() const;
  const reasoning::SceneState& scene() const;
  const reasoning::SymbolicSession& session() const;
  const std::vector<std::string>& problems() const;
  // Every stage that ran, in the order it first ran (also the recording's timings.json).
  const std::vector<StageTiming>& stage_timings() const;
  // What the person camera saw of hands so far (also the recording's timings.json,
  // "person_camera"): images, hands frames, frames with a hand, rejected activities.
  HandSummary person_camera() const;
  // The stages create() built (stage_list of the options), in data-flow order.
  const std::vector<StageContract>& stages() const;
  // The database's id of this session's log; nullopt without a database.
  std::optional<long long> session_id() const;
  // The workbench the session is stored under (options.bench, the database's, or the host
  // name); also in the recording's timings.json and on the live page.
  std::string bench() const;

 private:
  struct Impl;
  explicit Workbench(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::pipeline
