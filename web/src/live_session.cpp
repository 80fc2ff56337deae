// LiveSession (live_session.hpp): the Workbench on its own thread, paced by the wall clock,
// and the views the HTTP threads read.
#include "werkbank/web/live_session.hpp"

#include <condition_variable>
#include <deque>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "werkbank/assembly/assembly_svg.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/web/context_areas.hpp"

namespace werkbank::web {
namespace {

using Clock = std::chrono::steady_clock;
// A packet pushed later than this after it was due is late: one person-camera frame (25 Hz).
constexpr double kLate = 0.040;
using nlohmann::json;

json hands_json(const reasoning::HandStates& hands) {
  return json::parse(reasoning::to_json(reasoning::SceneState{0, {}, hands, {}}))["hands"];
}

json regions_json(const pipeline::RegionsFrame& frame) {
  json regions = json::array();
  for (const auto& r : frame.regions) {
    json polygon = json::array();
    for (const auto& [x, y] : r.polygon) polygon.push_back({x, y});
    regions.push_back({{"cx", r.cx},
                       {"cy", r.cy},
                       {"area", r.area},
                       {"bbox", {r.x, r.y, r.width, r.height}},
                       {"face", r.is_face},
                       {"polygon", polygon}});
  }
  return regions;
}

// An assembly of the scene with its picture; null when the notation does not parse.
json assembly_json(const std::string& id, const std::string& where, const std::string& notation) {
  auto parsed = assembly::parse_assembly(notation);
  if (!parsed) return nullptr;
  const auto& a = parsed.value();
  json lines = json::array();
  for (const auto& line : a.lines()) {
    std::string text;
    for (int p : line) text += (text.empty() ? "" : " - ") + to_string(a.parts()[p]);
    lines.push_back(text);
  }
  return {{"id", id},
          {"where", where},
          {"notation", notation},
          {"complete", a.is_complete()},
          {"parts", a.size()},
          {"liaison", lines},
          {"svg", assembly::assembly_svg(a)}};
}

json guide_view_json(const std::optional<dialog::GuideState>& guide) {
  if (!guide) return nullptr;
  json steps = json::array();
  for (std::size_t i = 0; i < guide->steps.size(); ++i)
    steps.push_back({{"step", assembly::to_string(guide->steps[i].kind)},
                     {"argument", guide->steps[i].argument},
                     {"said", guide->said[i]}});
  return {{"name", guide->name},
          {"current", guide->current},
          {"mistake", guide->mistake},
          {"steps", steps}};
}

}  // namespace

Status LiveSessionOptions::validate() const {
  if (!(speed >= 0))
    return Status::failure("live.speed must be >= 0, got " + std::to_string(speed));
  if (rounds < 0) return Status::failure("live.rounds must be >= 0, got " + std::to_string(rounds));
  if (!(pause_between_rounds >= 0))
    return Status::failure("live.pause_between_rounds must be >= 0");
  if (kept_messages < 1) return Status::failure("live.kept_messages must be >= 1");
  if (track_length < 1) return Status::failure("live.track_length must be >= 1");
  if (!(person_interval >= 0)) return Status::failure("live.person_interval must be >= 0");
  if (jpeg_quality < 1 || jpeg_quality > 100)
    return Status::failure("live.jpeg_quality must be in [1,100], got " +
                           std::to_string(jpeg_quality));
  return ok_status();
}

struct LiveSession::Impl {
  RoundFactory factory;
  assembly::AssemblyStore* store;
  LiveSessionOptions options;
  std::thread thread;

  // --- shared with the HTTP threads, under `mutex` ---
  mutable std::mutex mutex;
  mutable std::condition_variable posted;  // a message was posted, or stopping
  std::condition_variable inbox_changed;   // an utterance is waiting, or stopping
  bool stop_requested = false;
  std::deque<LiveMessage> messages;
  long long next_id = 1;
  std::string scene, person, jpeg, table, table_image_jpeg, assemblies, guide = "null";
  struct Utterance {
    std::string text;
    std::promise<Result<std::string>> reply;
  };
  std::deque<Utterance> inbox;
  std::vector<std::string> problems;
  int round = 0;
  bool running = false, done = false;
  long long packets = 0, frames = 0;
  long long late_packets = 0;  // pushed more than kLate after they were due
  double t = 0, lag = 0, max_lag = 0;
  Clock::time_point started = Clock::now();

  // --- the session's thread only ---
  std::optional<pipeline::Workbench> workbench;
  std::optional<dialog::Dialog> dialog;
  std::vector<dialog::Reply> replies;  // of the utterance being pushed
  bool scene_dirty = true, person_dirty = false, table_dirty = false;
  std::deque<json> transcript;
  std::optional<pipeline::Image> last_image;
  std::optional<pipeline::RegionsFrame> last_regions;
  std::vector<reasoning::HandObservation> last_hands;
  std::deque<std::array<double, 2>> tracks[2];
  std::optional<reasoning::TableFrame> last_table;
  // table_painter: the table contents drawn last (their key), the boxes of their parts.
  std::string drawn_table_key;
  json table_image;
  std::string new_table_jpeg;
  long long table_frames = 0;
  std::optional<double> first_t;
  Clock::time_point wall_start;
  Clock::time_point last_person_view;
  double last_t = 0;

  std::optional<perception::ActionDomain> actions;  // for the context areas
  std::string actions_problem;                      // why there are none, reported at start

  Impl(RoundFactory f, assembly::AssemblyStore* s, LiveSessionOptions o)
      : factory(std::move(f)), store(s), options(std::move(o)) {
    if (options.action_domain.empty()) return;
    auto domain = perception::load_action_domain(options.action_domain);
    if (domain)
      actions = std::move(domain).value();
    else
      actions_problem = "no context areas: " + domain.error().message;
  }

  bool stopping() const {
    std::lock_guard lock(mutex);
    return stop_requested;
  }

  void post(std::string type, std::string data) {
    std::lock_guard lock(mutex);
    post_locked(std::move(type), std::move(data));
  }
  void post_locked(std::string type, std::string data) {
    messages.push_back({next_id++, std::move(type), std::move(data)});
    while (static_cast<int>(messages.size()) > options.kept_messages) messages.pop_front();
    posted.notify_all();
  }

  std::function<void(const std::string&)> report;
  std::function<std::optional<Opening>(int round)> make_opening;
  std::optional<Opening> opening;  // of this round, until said

  void problem(std::string message) {
    if (report) report(message);
    std::lock_guard lock(mutex);
    problems.push_back(std::move(message));
    if (problems.size() > 1000) problems.erase(problems.begin());
  }

  // --- what the Workbench tells ---
  void on_event(const pipeline::WorkbenchEvent& e) {
    if (e.kind == pipeline::WorkbenchEvent::Kind::reply) {
      int r;
      {
        std::lock_guard lock(mutex);
        r = round;
      }
      transcript.push_back({{"round", r}, {"t", e.t}, {"text", e.text}, {"reply", e.reply}});
      while (static_cast<int>(transcript.size()) > options.transcript_length)
        transcript.pop_front();
    }
    scene_dirty = true;
    post("event", pipeline::to_json_line(e));
  }

  void on_packet(const pipeline::Packet& packet) {
    if (const auto* image = std::get_if<pipeline::Image>(&packet)) {
      last_image = *image;
      last_regions.reset();
      last_hands.clear();
      person_dirty = true;
    } else if (const auto* regions = std::get_if<pipeline::RegionsFrame>(&packet)) {
      last_regions = *regions;
      person_dirty = true;
    } else if (const auto* hands = std::get_if<pipeline::ImageHands>(&packet)) {
      last_hands = hands->hands;
      for (const auto& h : hands->hands) {
        auto& track = tracks[static_cast<int>(h.hand)];
        track.push_back({h.position.x, h.position.y});
        while (static_cast<int>(track.size()) > options.track_length) track.pop_front();
      }
      person_dirty = true;
    } else if (const auto* o = std::get_if<reasoning::Observation>(&packet)) {
      if (o->stream == reasoning::StreamKind::table) {
        last_table = o->table;
        table_dirty = true;
      }
    }
  }

  // --- the views, rebuilt on the session's thread ---
  void flush() {
    if (!workbench) return;
    std::string scene_view, assemblies_view, guide_view, person_view, jpeg_bytes, table_view;
    if (scene_dirty) {
      guide_view = guide_view_json(dialog ? dialog->guide_state() : std::nullopt).dump();
      scene_view = build_scene(guide_view);
      assemblies_view = build_assemblies();
    }
    const auto now = Clock::now();
    const bool person_due =
        std::chrono::duration<double>(now - last_person_view).count() >= options.person_interval;
    if (person_dirty && last_image && person_due) {
      last_person_view = now;
      std::vector<uchar> buffer;
      if (!last_image->bgr.empty() &&
          cv::imencode(".jpg", last_image->bgr, buffer,
                       {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality}))
        jpeg_bytes.assign(buffer.begin(), buffer.end());
      person_view = build_person();
    }
    if (scene_dirty && options.table_painter) render_table();
    if (table_dirty && (last_table || !table_image.is_null())) table_view = build_table();
    std::lock_guard lock(mutex);
    t = last_t;
    if (!scene_view.empty()) {
      scene = scene_view;
      assemblies = assemblies_view;
      guide = guide_view;
      post_locked("scene", scene_view);
    }
    if (!person_view.empty()) {
      ++frames;
      person = person_view;
      if (!jpeg_bytes.empty()) jpeg = std::move(jpeg_bytes);
      post_locked("person", person_view);
    }
    if (!new_table_jpeg.empty()) table_image_jpeg = std::move(new_table_jpeg);
    new_table_jpeg.clear();
    if (!table_view.empty()) {
      table = table_view;
      post_locked("table", table_view);
    }
    if (!person_view.empty()) person_dirty = false;
    scene_dirty = table_dirty = false;
  }

  std::string build_scene(const std::string& guide_view) {
    const auto snapshot = workbench->snapshot();
    json activities = json::array();
    for (const auto& a : snapshot.activities)
      activities.push_back(json::parse(reasoning::to_json_line(a.t, a.activity)));
    json stored = json::array();
    for (const auto& s : snapshot.stored) {
      pipeline::WorkbenchEvent e;
      e.kind = pipeline::WorkbenchEvent::Kind::stored;
      e.t = s.t;
      e.stored = s;
      stored.push_back(json::parse(pipeline::to_json_line(e)));
    }
    bool finished;
    int r;
    {
      std::lock_guard lock(mutex);
      finished = done;
      r = round;
    }
    json view = {{"round", r},
                 {"bench", workbench->bench()},
                 {"t", snapshot.scene.t},
                 {"done", finished},
                 {"scene", json::parse(reasoning::to_json(snapshot.scene))},
                 {"activities", activities},
                 {"stored", stored},
                 {"observations", snapshot.observations},
                 {"transcript", json(transcript)},
                 {"guide", json::parse(guide_view)}};
    return view.dump();
  }

  std::string build_assemblies() {
    const auto& scene = workbench->scene();
    json list = json::array();
    for (const auto& item : scene.table)
      if (item.is_assembly)
        if (auto a = assembly_json(item.id, "table", item.notation); !a.is_null())
          list.push_back(a);
    for (auto hand : {reasoning::Hand::left, reasoning::Hand::right}) {
      const auto& held = scene.hand(hand);
      if (held.notation.empty() || held.notation.front() == '(' || held.notation.front() == '[') {
        if (held.notation.empty()) continue;
        if (auto a = assembly_json(held.id, std::string(to_string(hand)) + " hand", held.notation);
            !a.is_null())
          list.push_back(a);
      }
    }
    json stored = json::array();
    for (const auto& s : workbench->snapshot().stored)
      stored.push_back({{"id", s.scene_id},
                        {"db_id", s.database_id},
                        {"inserted", s.inserted},
                        {"notation", s.notation},
                        {"liaison", s.liaison_lines},
                        {"canonical_key", s.canonical_key}});
    return json{{"t", scene.t}, {"assemblies", list}, {"stored", stored}}.dump();
  }

  std::string build_person() {
    json hands = json::array();
    for (const auto& h : last_hands)
      hands.push_back({{"hand", to_string(h.hand)}, {"x", h.position.x}, {"y", h.position.y}});
    json tracks_view = json::object();
    for (auto hand : {reasoning::Hand::left, reasoning::Hand::right}) {
      json points = json::array();
      for (const auto& p : tracks[static_cast<int>(hand)]) points.push_back({p[0], p[1]});
      tracks_view[std::string(to_string(hand))] = points;
    }
    long long frame;
    {
      std::lock_guard lock(mutex);
      frame = frames + 1;
    }
    json areas = json::array();
    if (actions && workbench)
      for (const auto& h : last_hands) {
        const auto& track = tracks[static_cast<int>(h.hand)];
        // Towards the table (+y) until the hand has moved.
        const double direction =
            motion_direction(std::vector<std::array<double, 2>>(track.begin(), track.end()), 90);
        for (const auto& a :
             context_areas_around(*actions, h.hand, {h.position.x, h.position.y}, direction,
                                  holding_state(workbench->scene().hand(h.hand))))
          areas.push_back({{"hand", to_string(a.hand)},
                           {"model", a.model},
                           {"importance", a.importance},
                           {"type", a.type},
                           {"x", a.centre[0]},
                           {"y", a.centre[1]},
                           {"radius", a.radius},
                           {"from", a.from},
                           {"to", a.to}});
      }
    return json{{"t", last_image->t},
                {"frame", frame},
                {"width", last_image->bgr.cols},
                {"height", last_image->bgr.rows},
                {"regions", last_regions ? regions_json(*last_regions) : json::array()},
                {"hands", hands},
                {"tracks", tracks_view},
                {"context_areas", areas}}
        .dump();
  }

  // The scene's table contents painted by options.table_painter, when they changed.
  void render_table() {
    const auto& items = workbench->scene().table;
    std::string key;
    for (const auto& item : items)
      key += item.id + item.notation + std::to_string(item.position.x) + "," +
             std::to_string(item.position.y) + ";";
    if (key == drawn_table_key && !table_image.is_null()) return;
    drawn_table_key = key;
    const auto drawn = options.table_painter->paint(items);
    json parts = json::array();
    for (const auto& part : drawn.parts) {
      const auto& box = part.box;
      if (box.area() == 0) continue;  // outside the image
      parts.push_back(
          {{"id", part.id}, {"label", part.label}, {"box", {box.x, box.y, box.width, box.height}}});
    }
    std::vector<uchar> buffer;
    if (cv::imencode(".jpg", drawn.image, buffer, {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality}))
      new_table_jpeg.assign(buffer.begin(), buffer.end());
    table_image = {{"frame", ++table_frames},
                   {"width", drawn.image.cols},
                   {"height", drawn.image.rows},
                   {"parts", parts}};
    table_dirty = true;
  }

  std::string build_table() {
    json objects = json::array();
    static const reasoning::TableFrame none;
    for (const auto& o : (last_table ? *last_table : none).objects) {
      json item = {
          {"label", o.label()}, {"x", o.position.x}, {"y", o.position.y}, {"conf", o.confidence}};
      if (!table_image.is_null()) {
        const auto [u, v] = options.table_painter->pixel(o.position);
        item["u"] = u, item["v"] = v;
      }
      if (o.is_assembly())
        item["assembly"] = o.assembly;
      else
        item["type"] = o.type, item["colour"] = o.colour;
      objects.push_back(item);
    }
    json view = {{"t", last_table ? last_table->t : last_t}, {"objects", objects}};
    if (!table_image.is_null()) view["image"] = table_image;
    return view.dump();
  }

  // --- utterances ---
  // The dialog's reply to `text`, said now (a text observation at the current time).
  Result<std::string> answer(const std::string& text, double at) {
    if (!workbench) return Result<std::string>::failure("no session is running");
    replies.clear();
    reasoning::Observation o;
    o.t = at;
    o.stream = reasoning::StreamKind::text;
    o.text = text;
    if (auto s = workbench->push(o); !s) return s.error();
    if (replies.empty()) return Result<std::string>::failure("the dialog gave no reply");
    json reply = json::parse(dialog::to_json(replies.front()));
    reply["t"] = at;
    reply["round"] = round;  // written by this thread only
    reply["hands"] = hands_json(workbench->scene().hands);
    return reply.dump();
  }

  void answer_waiting() {
    std::deque<Utterance> waiting;
    {
      std::lock_guard lock(mutex);
      waiting.swap(inbox);
    }
    // The views are rebuilt before any reply is given back, so a client that reads /api/scene
    // right after its reply finds the turn in the transcript.
    std::vector<Result<std::string>> replies;
    replies.reserve(waiting.size());
    for (auto& u : waiting) replies.push_back(answer(u.text, last_t));
    flush();
    for (std::size_t i = 0; i < waiting.size(); ++i)
      waiting[i].reply.set_value(std::move(replies[i]));
  }

  // Before each packet: the views of what the last one did, the utterances waiting, and the
  // wait until the packet is due.
  Status before_packet(double packet_t) {
    flush();
    answer_waiting();
    if (!first_t) {
      first_t = packet_t;
      wall_start = Clock::now();
    }
    if (options.speed > 0) {
      const auto due =
          wall_start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>((packet_t - *first_t) / options.speed));
      for (;;) {
        {
          std::unique_lock lock(mutex);
          inbox_changed.wait_until(lock, due, [this] { return stop_requested || !inbox.empty(); });
          if (stop_requested) return Status::failure("stopped");
          if (inbox.empty()) break;
        }
        answer_waiting();
      }
      const double behind = std::chrono::duration<double>(Clock::now() - due).count();
      std::lock_guard lock(mutex);
      lag = std::max(0.0, behind);
      max_lag = std::max(max_lag, lag);
      if (lag > kLate) ++late_packets;
    } else if (stopping()) {
      return Status::failure("stopped");
    }
    if (opening && packet_t >= opening->t) {
      const Opening said = *std::exchange(opening, std::nullopt);
      last_t = std::max(last_t, said.t);
      if (auto reply = answer(said.text, last_t); !reply)
        problem("round " + std::to_string(round) + ": the opening \"" + said.text +
                "\": " + reply.error().message);
      flush();
    }
    {
      std::lock_guard lock(mutex);
      ++packets;
    }
    last_t = std::max(last_t, packet_t);
    return ok_status();
  }

  // Serves utterances until `until` (or the stop).
  void idle(std::optional<Clock::time_point> until) {
    for (;;) {
      {
        std::unique_lock lock(mutex);
        const auto ready = [this] { return stop_requested || !inbox.empty(); };
        if (until)
          inbox_changed.wait_until(lock, *until, ready);
        else
          inbox_changed.wait(lock, ready);
        if (stop_requested) return;
        if (inbox.empty()) return;  // `until` passed
      }
      answer_waiting();
    }
  }

  void run_rounds() {
    if (!actions_problem.empty()) problem(actions_problem);
    for (int r = 1; options.rounds == 0 || r <= options.rounds; ++r) {
      if (stopping()) break;
      // The old Workbench goes first: the dialog is attached to it.
      workbench.reset();
      dialog.reset();
      auto made = factory(r);
      if (!made) {
        problem("round " + std::to_string(r) + ": " + made.error().message);
        break;
      }
      workbench.emplace(std::move(made).value());
      dialog.emplace(store);
      pipeline::attach_dialog(*workbench, *dialog,
                              [this](const dialog::Reply& reply) { replies.push_back(reply); });
      workbench->subscribe([this](const pipeline::WorkbenchEvent& e) { on_event(e); });
      workbench->tap_streams([this](const pipeline::Packet& p) { on_packet(p); });
      workbench->on_problem([this](const std::string& p) { problem(p); });
      // The transcript stays: the conversation is the person's, across rounds.
      tracks[0].clear();
      tracks[1].clear();
      last_image.reset();
      last_table.reset();
      table_image = nullptr;
      drawn_table_key.clear();
      first_t.reset();
      last_t = 0;
      opening = make_opening ? make_opening(r) : std::nullopt;
      scene_dirty = true;
      {
        std::lock_guard lock(mutex);
        round = r;
        running = true;
        person.clear();
        jpeg.clear();
        table.clear();
        table_image_jpeg.clear();
        post_locked("reset", json{{"round", r}}.dump());
      }
      flush();
      const Status ran = workbench->run([this](double t) { return before_packet(t); });
      {
        std::lock_guard lock(mutex);
        running = false;
      }
      scene_dirty = true;
      flush();
      if (!ran) {
        if (stopping()) break;
        problem("round " + std::to_string(r) + ": " + ran.error().message);
      }
      if (options.rounds == 0 || r < options.rounds)
        idle(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(options.pause_between_rounds)));
    }
    {
      std::lock_guard lock(mutex);
      done = true;
    }
    scene_dirty = true;
    flush();
    // The last scene stays: the dialog still answers on it.
    idle(std::nullopt);
    std::lock_guard lock(mutex);
    for (auto& u : inbox) u.reply.set_value(Result<std::string>::failure("the session stopped"));
    inbox.clear();
  }
};

LiveSession::LiveSession(RoundFactory factory, assembly::AssemblyStore* store,
                         LiveSessionOptions options)
    : impl_(std::make_unique<Impl>(std::move(factory), store, std::move(options))) {}

LiveSession::~LiveSession() { stop(); }

void LiveSession::on_problem(std::function<void(const std::string&)> report) {
  impl_->report = std::move(report);
}

void LiveSession::opening(std::function<std::optional<Opening>(int round)> opening) {
  impl_->make_opening = std::move(opening);
}

void LiveSession::start() {
  if (impl_->thread.joinable()) return;
  impl_->thread = std::thread([this] { impl_->run_rounds(); });
}

void LiveSession::stop() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stop_requested = true;
  }
  impl_->inbox_changed.notify_all();
  impl_->posted.notify_all();
  if (impl_->thread.joinable()) impl_->thread.join();
  std::lock_guard lock(impl_->mutex);
  for (auto& u : impl_->inbox)
    u.reply.set_value(Result<std::string>::failure("the session stopped"));
  impl_->inbox.clear();
}

std::string LiveSession::scene_json() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->scene;
}
std::string LiveSession::person_json() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->person;
}
std::string LiveSession::person_jpeg() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->jpeg;
}
std::string LiveSession::table_json() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->table;
}
std::string LiveSession::table_jpeg() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->table_image_jpeg;
}
std::string LiveSession::assemblies_json() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->assemblies;
}

std::string LiveSession::guide_json() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->guide;
}

std::string LiveSession::health_json() const {
  std::lock_guard lock(impl_->mutex);
  const auto& i = *impl_;
  return json{{"status", "ok"},
              {"round", i.round},
              {"running", i.running},
              {"done", i.done},
              {"t", i.t},
              {"packets", i.packets},
              {"frames", i.frames},
              {"speed", i.options.speed},
              {"lag_ms", i.lag * 1000},
              {"max_lag_ms", i.max_lag * 1000},
              {"late_packets", i.late_packets},
              {"messages", i.next_id - 1},
              {"problems", i.problems.size()},
              {"uptime_s", std::chrono::duration<double>(Clock::now() - i.started).count()}}
      .dump();
}

Result<std::string> LiveSession::say(std::string text, std::chrono::milliseconds timeout) {
  std::future<Result<std::string>> reply;
  {
    std::lock_guard lock(impl_->mutex);
    if (impl_->stop_requested) return Result<std::string>::failure("the session stopped");
    if (!impl_->thread.joinable()) return Result<std::string>::failure("no session is running");
    impl_->inbox.push_back({std::move(text), {}});
    reply = impl_->inbox.back().reply.get_future();
  }
  impl_->inbox_changed.notify_all();
  if (reply.wait_for(timeout) != std::future_status::ready)
    return Result<std::string>::failure("the session did not answer within " +
                                        std::to_string(timeout.count()) + " ms");
  return reply.get();
}

std::vector<LiveMessage> LiveSession::messages_after(long long after,
                                                     std::chrono::milliseconds wait,
                                                     int limit) const {
  std::unique_lock lock(impl_->mutex);
  impl_->posted.wait_for(lock, wait,
                         [&] { return impl_->stop_requested || impl_->next_id - 1 > after; });
  std::vector<LiveMessage> out;
  for (const auto& m : impl_->messages) {
    if (m.id <= after) continue;
    out.push_back(m);
    if (static_cast<int>(out.size()) >= limit) break;
  }
  return out;
}

long long LiveSession::last_message_id() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->next_id - 1;
}

bool LiveSession::stopping() const { return impl_->stopping(); }

std::vector<std::string> LiveSession::problems() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->problems;
}

}  // namespace werkbank::web
