// The Workbench (workbench.hpp): sources in time order, the stages in data-flow order, the
// one scene, fusion and storage, the session log, recording and subscriptions.
#include "werkbank/pipeline/workbench.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "werkbank/core/data_files.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::pipeline {

Status WorkbenchOptions::validate() const {
  if (auto s = memory.validate(); !s) return s;
  if (auto s = detector.validate(); !s) return s;
  if (auto s = fusion.validate(); !s) return s;
  if (auto s = table_camera.validate(); !s) return s;
  if (!(activity_window >= 0))
    return Status::failure("workbench.activity_window must be >= 0, got " +
                           std::to_string(activity_window));
  if (!(person_camera.min_hand_score >= 0 && person_camera.min_hand_score <= 1))
    return Status::failure("person_camera.min_hand_score must be in [0,1], got " +
                           std::to_string(person_camera.min_hand_score));
  if (person_camera.hand_evidence_frames < 1)
    return Status::failure("person_camera.hand_evidence_frames must be >= 1, got " +
                           std::to_string(person_camera.hand_evidence_frames));
  return ok_status();
}

namespace {

// Visits a Packet with one lambda per alternative.
template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

StreamType person_until(const WorkbenchOptions& o) {
  if (o.stages.person_until) return *o.stages.person_until;
  return o.person_camera.gesture_models.empty() ? StreamType::hands : StreamType::observations;
}

}  // namespace

Result<std::vector<StageContract>> stage_list(const WorkbenchOptions& options) {
  using List = Result<std::vector<StageContract>>;
  std::vector<StageContract> list;
  if (const auto from = options.stages.person_from) {
    const StreamType until = person_until(options);
    if (*from != StreamType::image && *from != StreamType::regions && *from != StreamType::hands)
      return List::failure("stages.person_from must be image, regions or hands, got " +
                           std::string(to_string(*from)));
    if (until <= *from || until == StreamType::events)
      return List::failure(
          "stages.person_until must be a stream after " + std::string(to_string(*from)) +
          " (regions, hands or observations), got " + std::string(to_string(until)));
    for (auto contract :
         {SkinStage::declared(), TrackingStage::declared(), ActivityStage::declared()})
      if (contract.input >= *from && contract.output <= until) list.push_back(std::move(contract));
  }
  if (options.actions.enabled()) list.push_back(ActionStage::declared());
  if (options.stages.table_camera) list.push_back(TableObjectStage::declared());
  if (options.stages.symbolic) {
    list.push_back(SymbolicStage::declared());
    list.push_back(FusionStage::declared());
  }
  return list;
}

Result<reasoning::PartMemoryOptions> load_part_memory_options(const std::filesystem::path& file,
                                                              bool unfiltered) {
  if (unfiltered) return reasoning::PartMemoryOptions::unfiltered();
  return reasoning::PartMemoryOptions::load_file(
      file.empty() ? data_file("reasoning/part-memory.json") : file);
}

struct Workbench::Impl {
  WorkbenchOptions options;
  std::optional<db::Database> database;
  std::optional<db::SessionId> session;
  // The stages of stage_list(options), in data-flow order, each built by create() (or
  // absent from the configuration); `stages` their contracts, whose names time them.
  std::vector<StageContract> stages;
  SymbolicStage symbolic;  // the session's scene; a stage of the walk with stages.symbolic
  std::optional<FusionStage> fusion;
  std::optional<SkinStage> skin;
  std::optional<TrackingStage> tracking;
  std::optional<ActivityStage> activity;
  std::optional<ActionStage> actions;
  std::optional<TableObjectStage> table_objects;
  std::vector<std::unique_ptr<Source>> sources;
  std::map<int, Callback> subscribers;
  int next_subscriber = 1;
  TextResponder responder;
  RefusalResponder refusal_responder;
  // Events published while another is being told wait here (Workbench::publish).
  bool telling = false;
  std::deque<WorkbenchEvent> queued;
  const reasoning::Observation* observing = nullptr;
  std::function<void(const std::string&)> report;
  std::vector<std::string> problems;
  std::vector<StoredAssembly> stored;
  int observations = 0;
  std::map<std::string, std::ofstream> recordings;  // by file stem ("regions", …)
  StreamTap tap;
  ActionFrame action_frame;
  std::vector<StageTiming> timings;  // in the order the stages first ran
  int person_frames = 0;
  HandSummary hand_summary;  // the person camera's hands (Workbench::person_camera)
  HandEvidence hand_evidence{options.person_camera.hand_evidence_frames};

  // One hands frame into the summary: a frame with a hand when either hand's evidence
  // reaches the activities' min_hand_score.
  void count_hands(const ImageHands& hands) {
    ++hand_summary.hands_frames;
    hand_evidence.see(hands.hands);
    double best = -1;
    for (auto h : {reasoning::Hand::left, reasoning::Hand::right})
      if (const auto s = hand_evidence.score(h)) best = std::max(best, *s);
    if (best < 0) return;
    hand_summary.scored = true;
    hand_summary.best = std::max(hand_summary.best, best);
    if (best >= options.person_camera.min_hand_score) ++hand_summary.hand_frames;
  }

  HandSummary person_camera() const {
    HandSummary s = hand_summary;
    if (activity) s.rejected = activity->rejected();
    return s;
  }

  // Runs `process` (one stage's call) and adds its wall time to the stage's timing.
  template <typename S, typename F>
  auto timed(const S& stage_of, F&& process) {
    const std::string stage = stage_of.contract().name;
    const auto start = std::chrono::steady_clock::now();
    auto out = process();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto it = std::find_if(timings.begin(), timings.end(),
                           [&](const StageTiming& s) { return s.stage == stage; });
    if (it == timings.end()) it = timings.insert(timings.end(), StageTiming{stage});
    it->seconds += seconds;
    ++it->calls;
    return out;
  }

  Status build_stages();

  explicit Impl(WorkbenchOptions o)
      : options(std::move(o)),
        symbolic(options.memory, options.detector, options.activity_window) {}

  void problem(std::string message) {
    if (report) report(message);
    problems.push_back(std::move(message));
  }

  Status record(StreamType stream, const std::string& line) {
    return record(std::string(to_string(stream)), line);
  }

  Status record(const std::string& stem, const std::string& line) {
    if (options.record.empty()) return ok_status();
    auto it = recordings.find(stem);
    if (it == recordings.end()) {
      const auto file = options.record / (stem + ".jsonl");
      std::ofstream out(file);
      if (!out) return Status::failure("cannot write the recording " + file.string());
      it = recordings.emplace(stem, std::move(out)).first;
    }
    it->second << line << '\n';
    return ok_status();
  }

  // The recording's probabilities.jsonl: every parent model's p_end in this frame.
  Status record_end_probabilities(double t) {
    if (options.record.empty()) return ok_status();
    const auto probabilities = activity->end_probabilities();
    if (probabilities.empty()) return ok_status();
    nlohmann::json p = nlohmann::json::object();
    for (const auto& e : probabilities) p[e.model] = e.p_end;
    return record("probabilities",
                  nlohmann::json{{"t", t}, {"stream", "probabilities"}, {"p_end", p}}.dump());
  }

  // The recording's person-frame.ppm: one person-camera frame (the first, then the 50th,
  // 2 s in, when the hands are usually in view), for a report to draw the tracks over. A
  // binary PPM by hand: pipeline/ writes no image files through OpenCV.
  Status record_frame(const Image& image) {
    if (options.record.empty() || image.bgr.type() != CV_8UC3) return ok_status();
    const int frame = person_frames++;
    if (frame != 0 && frame != 50) return ok_status();
    const auto file = options.record / "person-frame.ppm";
    std::ofstream out(file, std::ios::binary);
    out << "P6\n" << image.bgr.cols << " " << image.bgr.rows << "\n255\n";
    for (int y = 0; y < image.bgr.rows; ++y) {
      const auto* row = image.bgr.ptr<unsigned char>(y);
      for (int x = 0; x < image.bgr.cols; ++x) {
        const char rgb[3] = {static_cast<char>(row[3 * x + 2]), static_cast<char>(row[3 * x + 1]),
                             static_cast<char>(row[3 * x])};
        out.write(rgb, 3);
      }
    }
    if (!out) return Status::failure("cannot write the recording " + file.string());
    return ok_status();
  }

  // The recording's timings.json (seconds and calls per stage) and scene.json (the scene at
  // the end, reasoning/scene_io.hpp's format), written at the end of run().
  // The workbench this run stores its session under (db::OpenOptions::bench).
  std::string bench() const {
    if (database) return database->bench();
    return options.bench.empty() ? db::default_bench() : options.bench;
  }

  Status record_end() const {
    if (options.record.empty()) return ok_status();
    {
      const auto file = options.record / "scene.json";
      std::ofstream out(file);
      out << to_json(symbolic.session().scene()) << '\n';
      if (!out) return Status::failure("cannot write the recording " + file.string());
    }
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& s : timings)
      stages.push_back({{"stage", s.stage}, {"seconds", s.seconds}, {"calls", s.calls}});
    nlohmann::json timing{{"bench", bench()}, {"stages", stages}};
    if (const auto h = person_camera(); h.images > 0 || h.hands_frames > 0)
      timing["person_camera"] = {
          {"images", h.images},
          {"hands_frames", h.hands_frames},
          {"hand_frames", h.hand_frames},
          {"best_hand_score", h.scored ? nlohmann::json(h.best) : nlohmann::json()},
          {"rejected", h.rejected},
          {"no_hand", h.no_hand_note(options.person_camera.min_hand_score)}};
    const auto file = options.record / "timings.json";
    std::ofstream out(file);
    out << timing.dump(1) << '\n';
    if (!out) return Status::failure("cannot write the recording " + file.string());
    return ok_status();
  }

  Status publish(const WorkbenchEvent& event) {
    if (telling) {
      queued.push_back(event);
      return ok_status();
    }
    telling = true;
    Status done = tell(event);
    while (done && !queued.empty()) {
      const WorkbenchEvent next = std::move(queued.front());
      queued.pop_front();
      done = tell(next);
    }
    queued.clear();
    telling = false;
    return done;
  }

  Status tell(const WorkbenchEvent& event) {
    const std::string line = to_json_line(event);
    if (auto s = record(StreamType::events, line); !s) return s;
    if (database && session && event.kind != WorkbenchEvent::Kind::change)
      if (auto s = database->append_event(*session, event.t, line); !s)
        // The database cannot take more (a full disk, a size limit): stop with one message
        // rather than one per event; what was committed before stays.
        return Status::failure("cannot log the event at t=" + std::to_string(event.t) +
                               " in the database: " + s.error().message + "; the run stops here");
    // Subscribers may unsubscribe while being told: walk a copy of the ids.
    std::vector<int> ids;
    for (const auto& [id, callback] : subscribers) ids.push_back(id);
    for (int id : ids)
      if (auto it = subscribers.find(id); it != subscribers.end()) it->second(event);
    return ok_status();
  }

  Status observe(const reasoning::Observation& observation) {
    observing = &observation;
    Status done = observe_now(observation);
    observing = nullptr;
    return done;
  }

  Status observe_now(const reasoning::Observation& observation) {
    ++observations;
    if (tap) tap(observation);
    if (auto s = record(StreamType::observations, reasoning::to_json_line(observation)); !s)
      return s;
    if (!options.stages.symbolic) return recognise_actions_in(observation);
    const auto events =
        timed(symbolic, [&] { return symbolic.process(observation, observation.t); });
    for (const auto& e : events)
      if (auto s = publish(e); !s) return s;
    for (auto& refusal : symbolic.take_refusals()) {
      problem(refusal.reason);
      if (!refusal_responder) continue;
      WorkbenchEvent e;
      e.kind = WorkbenchEvent::Kind::reply;
      e.t = refusal.observation.t;
      e.text = refusal.observation.text;
      e.reply = refusal_responder(refusal.observation, refusal.reason, symbolic.session().scene());
      if (auto p = publish(e); !p) return p;
    }
    if (auto s = fuse_placed(); !s) return s;
    if (auto s = recognise_actions_in(observation); !s) return s;
    if (observation.stream == reasoning::StreamKind::text && responder) {
      WorkbenchEvent e;
      e.kind = WorkbenchEvent::Kind::reply;
      e.t = observation.t;
      e.text = observation.text;
      e.reply = responder(observation.text, symbolic.session().scene());
      if (auto p = publish(e); !p) return p;
    }
    return ok_status();
  }

  // Action recognition on an observation: an `objects` one is its scene, a `hands` one a frame.
  Status recognise_actions_in(const reasoning::Observation& observation) {
    if (!actions) return ok_status();
    if (observation.stream == reasoning::StreamKind::objects) actions->see(observation.objects);
    if (observation.stream == reasoning::StreamKind::hands)
      return recognise_actions({observation.t, observation.hands});
    return ok_status();
  }

  // The placed assemblies the symbolic layer handed on: fused, stored, published.
  Status fuse_placed() {
    if (!fusion) return ok_status();
    for (const auto& hand_off : symbolic.take_fusion_hand_offs()) {
      auto fused = timed(*fusion, [&] { return fusion->process(hand_off, hand_off.t); });
      for (auto& s : fused) {
        WorkbenchEvent e;
        e.kind = WorkbenchEvent::Kind::stored;
        e.t = s.t;
        e.stored = s;
        // The last history_limit of them (the database keeps every one): a Workbench that
        // runs all day holds a bounded list.
        if (stored.size() >= options.detector.history_limit)
          stored.erase(stored.begin(),
                       stored.begin() + static_cast<std::ptrdiff_t>(
                                            stored.size() - options.detector.history_limit + 1));
        stored.push_back(std::move(s));
        if (auto p = publish(e); !p) return p;
      }
      for (auto& p : fusion->take_problems()) problem(std::move(p));
    }
    return ok_status();
  }

  // The recognised actions no table change confirmed before t change the hands on their own.
  Status settle(double t) {
    if (!options.stages.symbolic) return ok_status();
    for (const auto& e : symbolic.advance(t))
      if (auto s = publish(e); !s) return s;
    return fuse_placed();
  }

  // Both hands' integrated recognisers on one frame of hands; what they recognise enters the
  // symbolic layer (its action events published, a placed assembly fused).
  Status recognise_actions(const ImageHands& hands) {
    if (auto s = settle(hands.t); !s) return s;
    const auto recognised = timed(*actions, [&] { return actions->process(hands, hands.t); });
    if (const auto& areas = actions->last_areas(); areas && areas->t == hands.t)
      if (auto s = record("areas", perception::to_json_line(areas->t, areas->areas)); !s) return s;
    if (action_frame && actions->last_areas() && actions->last_areas()->t == hands.t)
      action_frame(*actions, hands.t);
    if (!options.stages.symbolic) return ok_status();
    for (const auto& a : recognised) {
      for (const auto& e : symbolic.take_recognised(a))
        if (auto s = publish(e); !s) return s;
      if (auto s = fuse_placed(); !s) return s;
    }
    return ok_status();
  }

  // The tracked hands, in table coordinates (person_to_table), to the symbolic layer: the
  // action detector attributes a Pick to the hand that came nearest the part (issue 28).
  // They are not recorded as observations (the hands stream is), and they move the scene's
  // time: `werkbank run` turns them off (workbench_sources.cpp) so that its replays agree.
  Status hands_to_symbolic(const ImageHands& hands) {
    if (!options.stages.symbolic || !options.detector.use_hand_positions || hands.hands.empty())
      return ok_status();
    reasoning::Observation seen;
    seen.t = hands.t;
    seen.stream = reasoning::StreamKind::hands;
    for (const auto& h : hands.hands)
      seen.hands.push_back(
          {h.hand, person_to_table_position(options.table_camera, h.position.x, h.position.y)});
    // A hands observation changes nothing itself; recognised actions whose window ended
    // before it are applied first (SymbolicStage::process).
    for (const auto& e : symbolic.process(seen, seen.t))
      if (auto s = publish(e); !s) return s;
    return fuse_placed();
  }

  Status hands(const ImageHands& hands) {
    if (tap) tap(hands);
    count_hands(hands);
    if (auto s = record(StreamType::hands, reasoning::to_json_line(hands.t, hands.hands)); !s)
      return s;
    if (auto s = hands_to_symbolic(hands); !s) return s;
    if (!activity && !actions) return unread(StreamType::hands);
    if (activity) {
      const auto found = timed(*activity, [&] { return activity->process(hands, hands.t); });
      if (auto s = record_end_probabilities(hands.t); !s) return s;
      for (const auto& o : found)
        if (auto s = observe(o); !s) return s;
    }
    if (actions) return recognise_actions(hands);
    return ok_status();
  }

  Status regions(const RegionsFrame& frame) {
    if (tap) tap(frame);
    if (auto s = record(StreamType::regions, to_json_line(frame)); !s) return s;
    if (!tracking) return unread(StreamType::regions);
    const auto found = timed(*tracking, [&] { return tracking->process(frame, frame.t); });
    for (const auto& h : found)
      if (auto s = hands(h); !s) return s;
    return ok_status();
  }

  // A packet of a stream the configuration has no stage for: the stream's end when a stage
  // of the configuration made it (`werkbank track` ends at the hands), else an error naming
  // the stream (a table image without table object recognition).
  Status unread(StreamType stream, std::string_view what = {}) const {
    for (const auto& stage : stages)
      if (stage.output == stream) return ok_status();
    return Status::failure(
        "no stage of this Workbench reads " +
        (what.empty() ? "the " + std::string(to_string(stream)) + " stream" : std::string(what)) +
        " (its stages: " + stage_names() + ")");
  }

  std::string stage_names() const {
    std::string names;
    for (const auto& stage : stages) names += (names.empty() ? "" : ", ") + stage.name;
    return names.empty() ? "none" : names;
  }

  // Pixels are not recorded; the image stream's file notes each frame's time and size (and
  // the camera, when it is the table's).
  Status record_image(const Image& image) {
    return record(StreamType::image,
                  "{\"t\":" + std::to_string(image.t) + ",\"stream\":\"image\"" +
                      (image.camera == Camera::table ? ",\"camera\":\"table\"" : "") +
                      ",\"width\":" + std::to_string(image.bgr.cols) +
                      ",\"height\":" + std::to_string(image.bgr.rows) + "}");
  }

  Status image(const Image& image) {
    if (image.camera == Camera::table) return table_image(image);
    if (tap) tap(image);
    if (auto s = record_image(image); !s) return s;
    if (auto s = record_frame(image); !s) return s;
    if (!skin) return unread(StreamType::image, "person-camera images");
    ++hand_summary.images;
    const auto found = timed(*skin, [&] { return skin->process(image, image.t); });
    if (auto s = skin->take_failure(); !s) return s;
    for (const auto& r : found)
      if (auto s = regions(r); !s) return s;
    return ok_status();
  }

  // A table-camera image: object recognition (thesis p. 36-38), then its `table` observation
  // goes to the symbolic layer like a recorded one.
  Status table_image(const Image& image) {
    if (tap) tap(image);
    if (auto s = record_image(image); !s) return s;
    if (!table_objects) return unread(StreamType::image, "table-camera images");
    // §7.3: what the hands hold becomes the expectations when several new objects appear.
    table_objects->expect_from_hands(symbolic.session().scene().hands);
    // §6.7: where the actions expect objects (task-based recognition looks only there).
    table_objects->look_in(actions ? actions->last_areas() : std::optional<UnifiedAreasFrame>{});
    const auto found =
        timed(*table_objects, [&] { return table_objects->process(image, image.t); });
    for (const auto& o : found)
      if (auto s = observe(o); !s) return s;
    return ok_status();
  }
};

Workbench::Workbench(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Workbench::Workbench(Workbench&&) noexcept = default;
Workbench& Workbench::operator=(Workbench&&) noexcept = default;
Workbench::~Workbench() = default;

namespace {

// `created` into `stage`, or the failure named by the stage's contract.
template <typename S>
Status build(std::optional<S>& stage, Result<S> created) {
  if (!created) return Status::failure(S::declared().name + ": " + created.error().message);
  stage.emplace(std::move(created).value());
  return ok_status();
}

}  // namespace

// Every stage of the list, in data-flow order: the first that cannot start fails create().
Status Workbench::Impl::build_stages() {
  const auto& o = options;
  for (const auto& stage : stages) {
    Status built = ok_status();
    if (stage == SkinStage::declared()) built = build(skin, SkinStage::create(o.person_camera));
    if (stage == TrackingStage::declared()) tracking.emplace(o.person_camera);
    if (stage == ActivityStage::declared())
      built = build(activity, ActivityStage::create(o.person_camera));
    if (stage == ActionStage::declared()) built = build(actions, ActionStage::create(o.actions));
    if (stage == TableObjectStage::declared())
      built = build(table_objects, TableObjectStage::create(o.table_camera));
    if (stage == FusionStage::declared()) fusion.emplace(database ? &*database : nullptr, o.fusion);
    if (!built) return built;
  }
  return ok_status();
}

Result<Workbench> Workbench::create(WorkbenchOptions options) {
  if (auto s = options.validate(); !s) return s.error();
  auto stages = stage_list(options);
  if (!stages) return stages.error();
  auto impl = std::make_unique<Impl>(std::move(options));
  impl->stages = std::move(stages).value();
  auto& o = impl->options;
  if (!o.record.empty()) {
    std::error_code error;
    std::filesystem::create_directories(o.record, error);
    if (error)
      return Result<Workbench>::failure("cannot create the recording folder " + o.record.string() +
                                        ": " + error.message());
  }
  if (!o.database.empty()) {
    db::OpenOptions open;
    open.bench = o.bench;
    auto opened = db::Database::open(o.database, open);
    if (!opened) return opened.error();
    impl->database.emplace(std::move(opened).value());
    auto session = impl->database->begin_session(o.session_title, o.session_started_at);
    if (!session) return session.error();
    impl->session = session.value();
  }
  if (auto s = impl->build_stages(); !s) return s.error();
  if (!o.scene.empty()) {
    auto scene = reasoning::load_scene(o.scene);
    if (!scene) return scene.error();
    impl->symbolic.start_from(*scene);
  }
  return Workbench(std::move(impl));
}

void Workbench::add_source(std::unique_ptr<Source> source) {
  impl_->sources.push_back(std::move(source));
}

Status Workbench::push(const Packet& packet) {
  // Each packet enters the walk at the stage that reads its stream.
  Impl& bench = *impl_;
  const Status done =
      std::visit(Overloaded{[&](const Image& image) { return bench.image(image); },
                            [&](const RegionsFrame& frame) { return bench.regions(frame); },
                            [&](const ImageHands& hands) { return bench.hands(hands); },
                            [&](const reasoning::Observation& o) { return bench.observe(o); }},
                 packet);
  // A recording is complete after every packet (a live run may be stopped at any time); a
  // write that failed (a full disk, a file size limit) ends the run with one message, and
  // what was written before stays a valid recording up to its last complete line.
  for (auto& [stream, file] : impl_->recordings) {
    file.flush();
    if (!file)
      return Status::failure("cannot write the recording " +
                             (impl_->options.record / (stream + ".jsonl")).string() +
                             " (is the disk full?); the run stops here");
  }
  return done;
}

Status Workbench::run(const BeforePacket& before_packet) {
  auto& sources = impl_->sources;
  std::vector<std::optional<Packet>> pending(sources.size());
  auto refill = [&](size_t i) {
    pending[i] = sources[i]->next();
    for (auto& p : sources[i]->take_problems()) impl_->problem(std::move(p));
  };
  for (size_t i = 0; i < sources.size(); ++i) refill(i);
  for (;;) {
    std::optional<size_t> earliest;
    for (size_t i = 0; i < pending.size(); ++i)
      if (pending[i] && (!earliest || time_of(*pending[i]) < time_of(*pending[*earliest])))
        earliest = i;
    if (!earliest) break;
    const Packet packet = std::move(*pending[*earliest]);
    // A stop asked for before a packet (Ctrl-C, a server that closes) still ends the recording
    // (timings.json, scene.json): what was produced until then is kept.
    if (before_packet)
      if (auto s = before_packet(time_of(packet)); !s) {
        if (auto ended = impl_->record_end(); !ended) return ended;
        return s;
      }
    if (auto s = push(packet); !s) return s;
    refill(*earliest);
  }
  // Recognised actions still waiting for a table change: none will come any more.
  if (impl_->actions)
    if (auto s = impl_->settle(std::numeric_limits<double>::infinity()); !s) return s;
  // Every source has ended; one that had nothing valid in it fails the run (a new user's
  // file of random bytes is not an empty session).
  if (auto s = impl_->record_end(); !s) return s;
  for (const auto& source : sources)
    if (auto s = source->verdict(); !s) return s;
  return ok_status();
}

int Workbench::subscribe(Callback callback) {
  const int id = impl_->next_subscriber++;
  impl_->subscribers[id] = std::move(callback);
  return id;
}

void Workbench::unsubscribe(int id) { impl_->subscribers.erase(id); }

void Workbench::tap_streams(StreamTap tap) { impl_->tap = std::move(tap); }

void Workbench::set_text_responder(TextResponder responder) {
  impl_->responder = std::move(responder);
}

void Workbench::set_refusal_responder(RefusalResponder responder) {
  impl_->refusal_responder = std::move(responder);
}

Status Workbench::publish(const WorkbenchEvent& event) { return impl_->publish(event); }

void Workbench::start_from(const reasoning::SceneState& scene) {
  impl_->symbolic.start_from(scene);
}

const reasoning::Observation* Workbench::current_observation() const { return impl_->observing; }

void Workbench::on_problem(std::function<void(const std::string&)> report) {
  impl_->report = std::move(report);
}

void Workbench::report_problem(std::string message) { impl_->problem(std::move(message)); }

Snapshot Workbench::snapshot() const {
  return {impl_->symbolic.session().scene(),
          impl_->symbolic.session().activities(),
          impl_->stored,
          impl_->observations,
          impl_->actions ? impl_->actions->last_areas() : std::optional<UnifiedAreasFrame>{},
          impl_->table_objects ? std::optional(impl_->table_objects->looked()) : std::nullopt};
}

const reasoning::SceneState& Workbench::scene() const { return impl_->symbolic.session().scene(); }

const reasoning::SymbolicSession& Workbench::session() const { return impl_->symbolic.session(); }

const std::vector<std::string>& Workbench::problems() const { return impl_->problems; }

const std::vector<StageTiming>& Workbench::stage_timings() const { return impl_->timings; }

const std::vector<StageContract>& Workbench::stages() const { return impl_->stages; }

HandSummary Workbench::person_camera() const { return impl_->person_camera(); }

void Workbench::on_action_frame(ActionFrame frame) { impl_->action_frame = std::move(frame); }

std::string Workbench::bench() const { return impl_->bench(); }

std::optional<long long> Workbench::session_id() const {
  if (!impl_->session) return std::nullopt;
  return *impl_->session;
}

}  // namespace werkbank::pipeline
