// The Workbench on the bundled demo session (data/sessions/demo-session.jsonl): the events in
// order, the snapshot after the run, subscriptions, fusion and storage of the placed
// assemblies in a database file, the session log, record -> replay, bad lines, and
// recognised activities reaching the symbolic layer.
#include "werkbank/pipeline/workbench.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::pipeline {
namespace {

namespace fs = std::filesystem;
using reasoning::ActionKind;
using reasoning::Hand;

// A fresh folder under the test temp dir, removed at the end.
class TempFolder {
 public:
  TempFolder() {
    std::random_device seed;
    path_ = fs::path(testing::TempDir()) / ("werkbank_pipeline_" + std::to_string(seed()));
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::string demo_file() { return data_file("sessions/demo-session.jsonl").string(); }

WorkbenchOptions bundled_options() {
  WorkbenchOptions o;
  auto memory = load_part_memory_options("");
  EXPECT_TRUE(memory.ok());
  if (memory) o.memory = memory.value();
  o.session_started_at = "2026-12-16T10:00:00Z";
  return o;
}

Workbench make(const WorkbenchOptions& options, const std::string& file) {
  auto created = Workbench::create(options);
  EXPECT_TRUE(created.ok()) << (created.ok() ? "" : created.error().message);
  auto workbench = std::move(created).value();
  auto source = JsonLinesSource::open(file);
  EXPECT_TRUE(source.ok());
  workbench.add_source(std::move(source).value());
  return workbench;
}

std::string describe_action(const reasoning::ActionEvent& e) {
  std::string s =
      std::to_string(e.t).substr(0, 4) + " " + std::string(reasoning::to_string(e.kind));
  if (e.hand) s += " " + std::string(reasoning::to_string(*e.hand));
  return s + " " + e.id;
}

constexpr const char* kFirstAssembly = "(orange-round-bolt#1 wood-bar3#2 green-cube#3)";
constexpr const char* kSecondAssembly =
    "(green-hexagon-bolt#4 wood-bar7#5 nut:(orange-round-bolt#1 wood-bar3#2 green-cube#3))";

TEST(Workbench, DemoSessionGivesTheActionsOfFigure212InOrder) {
  auto workbench = make(bundled_options(), demo_file());
  std::vector<std::string> actions;
  workbench.subscribe([&](const WorkbenchEvent& e) {
    if (e.kind == WorkbenchEvent::Kind::action) actions.push_back(describe_action(e.action));
  });
  ASSERT_TRUE(workbench.run().ok());
  const std::vector<std::string> expected{
      // N_rec 6 and T_skip 1.2 s (data/reasoning/part-memory.json) at 10 images per second.
      "0.50 new p1",        "0.50 new p2",        "0.50 new p3",        "0.50 new p4",
      "0.50 new p5",        "2.60 pick left p1",  "4.20 pick right p2", "7.20 put left a1",
      "7.20 pick right p3", "9.50 screw left a1", "9.50 place left a1", "9.50 fusion a1",
      "11.6 pick left p4",  "13.2 pick right p5", "16.1 put left a2",   "16.1 pick right a1",
      "18.5 screw left a2", "18.5 place left a2", "18.5 fusion a2"};
  EXPECT_EQ(actions, expected);
  EXPECT_TRUE(workbench.problems().empty());
}

TEST(Workbench, SnapshotAfterTheRunHoldsTheSceneAndTheStoredAssemblies) {
  auto workbench = make(bundled_options(), demo_file());
  ASSERT_TRUE(workbench.run().ok());
  const auto snapshot = workbench.snapshot();
  EXPECT_EQ(snapshot.observations, 205);
  EXPECT_DOUBLE_EQ(snapshot.scene.t, 21.5);
  ASSERT_EQ(snapshot.scene.table.size(), 1u);
  EXPECT_EQ(snapshot.scene.table[0].id, "a2");
  EXPECT_EQ(snapshot.scene.table[0].notation, kSecondAssembly);
  EXPECT_TRUE(snapshot.scene.hand(Hand::left).empty());
  EXPECT_TRUE(snapshot.scene.hand(Hand::right).empty());
  EXPECT_EQ(snapshot.scene.history.size(), 19u);
  EXPECT_TRUE(snapshot.activities.empty());
  // Without a database the placed assemblies are fused but not stored.
  ASSERT_EQ(snapshot.stored.size(), 2u);
  EXPECT_EQ(snapshot.stored[0].notation, kFirstAssembly);
  EXPECT_EQ(snapshot.stored[0].database_id, 0);
  EXPECT_EQ(snapshot.stored[1].scene_id, "a2");
  EXPECT_EQ(reasoning::to_json(snapshot.scene), reasoning::to_json(workbench.scene()));
}

TEST(Workbench, EverySubscriberSeesEveryEventOnceAndInOrder) {
  auto workbench = make(bundled_options(), demo_file());
  std::vector<std::string> first, second, late;
  int third = 0;
  workbench.subscribe([&](const WorkbenchEvent& e) { first.push_back(to_json_line(e)); });
  const int id = workbench.subscribe([&](const WorkbenchEvent&) { ++third; });
  workbench.subscribe([&](const WorkbenchEvent& e) {
    second.push_back(to_json_line(e));
    if (second.size() == 3) workbench.unsubscribe(id);  // mid-run, from inside a callback
  });
  ASSERT_TRUE(workbench.run().ok());
  EXPECT_EQ(first, second);
  EXPECT_EQ(third, 3);
  // The action events are the scene's history, once each, in order; before each action
  // group comes its scene change; then the two stored assemblies.
  std::vector<std::string> actions;
  int changes = 0, stored = 0;
  for (const auto& line : first) {
    if (line.find("\"event\":\"change\"") != std::string::npos)
      ++changes;
    else if (line.find("\"event\":\"stored\"") != std::string::npos)
      ++stored;
    else
      actions.push_back(line);
  }
  const auto& history = workbench.scene().history;
  ASSERT_EQ(actions.size(), history.size());
  for (size_t i = 0; i < history.size(); ++i)
    EXPECT_EQ(actions[i], reasoning::to_json_line(history[i])) << i;
  EXPECT_EQ(stored, 2);
  EXPECT_GE(changes, 14);
}

TEST(Workbench, PlacedAssembliesAreFusedAndStoredInTheDatabase) {
  TempFolder tmp;
  auto options = bundled_options();
  options.database = tmp / "werkbank.db";
  std::vector<StoredAssembly> seen;
  {
    auto workbench = make(options, demo_file());
    workbench.subscribe([&](const WorkbenchEvent& e) {
      if (e.kind == WorkbenchEvent::Kind::stored) seen.push_back(e.stored);
    });
    ASSERT_TRUE(workbench.run().ok());
    EXPECT_TRUE(workbench.problems().empty());
  }
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].scene_id, "a1");
  EXPECT_TRUE(seen[0].inserted);
  EXPECT_EQ(seen[0].liaison_lines,
            std::vector<std::string>{"orange-round-bolt#1 - wood-bar3#2 - green-cube#3"});
  EXPECT_EQ(seen[0].notation, kFirstAssembly);
  EXPECT_EQ(seen[0].canonical_key, "orange-round-bolt - wood-bar3 - green-cube");
  EXPECT_EQ(seen[1].canonical_key,
            "green-hexagon-bolt - wood-bar7 - green-cube#1; orange-round-bolt - wood-bar3 - "
            "green-cube#1");
  auto db = db::Database::open(options.database);
  ASSERT_TRUE(db.ok()) << db.error().message;
  auto& database = db.value();
  auto record = database.find_by_id(seen[1].database_id);
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->notation, kSecondAssembly);
  EXPECT_EQ((*record)->source, db::Source::fused);
  EXPECT_EQ((*record)->canonical_key, seen[1].canonical_key);
  EXPECT_EQ((*record)->canonical_key,
            assembly::LiaisonGraph::from_assembly(*assembly::parse_assembly(kSecondAssembly))
                .canonical_key());
  // The first placed assembly became the nut subassembly of the second.
  auto links = database.subassemblies_of(seen[1].database_id);
  ASSERT_TRUE(links.ok());
  ASSERT_EQ(links->size(), 1u);
  EXPECT_EQ((*links)[0].child, seen[0].database_id);
  EXPECT_EQ((*links)[0].role, db::SubassemblyRole::nut);
  EXPECT_EQ(database.assembly_count().value(), 2);
}

TEST(Workbench, TheSessionAndItsEventLogAreWrittenToTheDatabase) {
  TempFolder tmp;
  auto options = bundled_options();
  options.database = tmp / "werkbank.db";
  options.session_title = "demo session";
  std::vector<std::string> published;
  long long session = 0;
  {
    auto workbench = make(options, demo_file());
    workbench.subscribe([&](const WorkbenchEvent& e) {
      if (e.kind != WorkbenchEvent::Kind::change) published.push_back(to_json_line(e));
    });
    ASSERT_TRUE(workbench.run().ok());
    ASSERT_TRUE(workbench.session_id().has_value());
    session = *workbench.session_id();
  }
  auto db = db::Database::open(options.database);
  ASSERT_TRUE(db.ok());
  auto sessions = db.value().list_sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 1u);
  EXPECT_EQ((*sessions)[0].id, session);
  EXPECT_EQ((*sessions)[0].title, "demo session");
  EXPECT_EQ((*sessions)[0].started_at, "2026-12-16T10:00:00Z");
  EXPECT_EQ((*sessions)[0].event_count, 21);  // 19 actions and 2 stored assemblies
  auto events = db.value().session_events(session);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), published.size());
  for (size_t i = 0; i < published.size(); ++i) {
    EXPECT_EQ((*events)[i].sequence, static_cast<int>(i));
    EXPECT_EQ((*events)[i].json, published[i]) << i;
  }
  EXPECT_DOUBLE_EQ(events->front().t, 0.5);
  EXPECT_NE(events->back().json.find("\"event\":\"stored\""), std::string::npos);
}

TEST(Workbench, ARecordedSessionReplaysToTheSameScene) {
  TempFolder tmp;
  auto options = bundled_options();
  options.record = tmp / "recording";
  std::string live;
  {
    auto workbench = make(options, demo_file());
    ASSERT_TRUE(workbench.run().ok());
    live = reasoning::to_json(workbench.scene());
  }
  ASSERT_TRUE(fs::exists(tmp / "recording/observations.jsonl"));
  ASSERT_TRUE(fs::exists(tmp / "recording/events.jsonl"));
  auto replayed = make(bundled_options(), (tmp / "recording/observations.jsonl").string());
  ASSERT_TRUE(replayed.run().ok());
  EXPECT_EQ(reasoning::to_json(replayed.scene()), live);
  EXPECT_NE(live.find(kSecondAssembly), std::string::npos);
}

// The recording keeps the stage timings and the final scene beside the streams, and
// recorded_sources replays it from the observations to the same events.
TEST(Workbench, ARecordingKeepsTimingsAndTheSceneAndReplaysFromItsObservations) {
  TempFolder tmp;
  auto options = bundled_options();
  options.record = tmp / "recording";
  int observations = 0;
  std::string live, live_kept;
  {
    auto workbench = make(options, demo_file());
    ASSERT_TRUE(workbench.run().ok());
    observations = workbench.snapshot().observations;
    live = reasoning::to_json(workbench.scene());
    // The scene file keeps the table and the hands (reasoning/scene_io.hpp), not the history.
    auto kept = workbench.scene();
    kept.history.clear();
    kept.t = 0;
    for (auto& item : kept.table) item.since = 0;
    live_kept = reasoning::to_json(kept);
    const auto& timings = workbench.stage_timings();
    ASSERT_FALSE(timings.empty());
    EXPECT_EQ(timings.front().stage, "symbolic layer");
    EXPECT_EQ(timings.front().calls, observations);
  }
  const auto scene = reasoning::load_scene(tmp / "recording/scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(reasoning::to_json(*scene), live_kept);
  EXPECT_NE(live_kept.find("\"id\":\"a2\""), std::string::npos) << live_kept;
  std::ifstream timings_file(tmp / "recording/timings.json");
  std::stringstream timings;
  timings << timings_file.rdbuf();
  EXPECT_NE(timings.str().find("\"calls\": " + std::to_string(observations)), std::string::npos)
      << timings.str();
  // No person camera: nothing to replay from hands, and image is never replayable.
  auto hands = recorded_sources(tmp / "recording", StreamType::hands);
  ASSERT_FALSE(hands.ok());
  EXPECT_NE(hands.error().message.find("hands.jsonl is missing"), std::string::npos);
  EXPECT_FALSE(recorded_sources(tmp / "recording", StreamType::image).ok());
  auto sources = recorded_sources(tmp / "recording", StreamType::observations);
  ASSERT_TRUE(sources.ok()) << sources.error().message;
  ASSERT_EQ(sources->size(), 1u);
  auto replay_options = bundled_options();
  replay_options.record = tmp / "replayed";
  {
    auto replayed = Workbench::create(replay_options).value();
    for (auto& s : sources.value()) replayed.add_source(std::move(s));
    ASSERT_TRUE(replayed.run().ok());
    EXPECT_EQ(reasoning::to_json(replayed.scene()), live);
  }
  std::ifstream a(tmp / "recording/events.jsonl"), b(tmp / "replayed/events.jsonl");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_GT(sa.str().size(), 100u);
  EXPECT_EQ(sa.str(), sb.str());
}

// Observed explicit actions (event lines a person reports) on a Workbench that starts from a
// scene file are recorded as action observations and replay to the same scene.
TEST(Workbench, ObservedActionsFromASceneFileRecordAndReplay) {
  TempFolder tmp;
  const auto file = (tmp / "actions.jsonl").string();
  {
    std::ofstream out(file);
    out << R"({"t":1.0,"stream":"action","line":"{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p1\"}"})"
        << "\n"
        << R"({"t":2.0,"stream":"action","line":"{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p4\"}"})"
        << "\n"
        << R"({"t":3.0,"stream":"action","line":"{\"event\":\"pick\",\"hand\":\"right\",\"id\":\"p4\"}"})"
        << "\n"
        << R"({"t":4.0,"stream":"action","line":"{\"event\":\"put\",\"hand\":\"left\"}"})"
        << "\n";
  }
  auto options = bundled_options();
  options.scene = data_file("dialog/demo_scene.json");
  options.record = tmp / "recording";
  std::string live;
  {
    auto workbench = make(options, file);
    std::vector<std::string> actions;
    workbench.subscribe([&](const WorkbenchEvent& e) {
      if (e.kind == WorkbenchEvent::Kind::action)
        actions.push_back(std::string(reasoning::to_string(e.action.kind)) + "@" +
                          std::to_string(static_cast<int>(e.t)));
    });
    ASSERT_TRUE(workbench.run().ok());
    // The second pick is impossible (the left hand is full): a problem, nothing changed.
    EXPECT_EQ(actions, std::vector<std::string>({"pick@1", "pick@3", "put@4"}));
    EXPECT_EQ(workbench.problems(),
              std::vector<std::string>({"event pick: the left hand already holds red-round-bolt"}));
    EXPECT_EQ(workbench.scene().hand(Hand::left).notation, "[red-round-bolt wood-bar3]");
    EXPECT_TRUE(workbench.scene().hand(Hand::right).empty());
    EXPECT_EQ(workbench.scene().table.size(), 5u);
    live = reasoning::to_json(workbench.scene());
  }
  options.record.clear();
  auto replayed = make(options, (tmp / "recording/observations.jsonl").string());
  ASSERT_TRUE(replayed.run().ok());
  EXPECT_EQ(reasoning::to_json(replayed.scene()), live);
}

TEST(Workbench, BadLinesAreReportedWithFileAndLineAndSkipped) {
  TempFolder tmp;
  const auto file = (tmp / "bad.jsonl").string();
  {
    std::ofstream out(file);
    out << R"({"t":0.0,"stream":"text","text":"hello"})"
        << "\n"
        << "not json at all\n"
        << R"({"stream":"table","objects":[]})"
        << "\n"
        << "\n"
        << R"({"t":1.0,"stream":"text","text":"still here"})"
        << "\n";
  }
  auto workbench = make(bundled_options(), file);
  std::vector<std::string> reported;
  workbench.on_problem([&](const std::string& p) { reported.push_back(p); });
  std::vector<std::string> replies;
  workbench.set_text_responder([](std::string_view text, const reasoning::SceneState& scene) {
    return "heard \"" + std::string(text) + "\" with " + std::to_string(scene.table.size()) +
           " objects on the table";
  });
  workbench.subscribe([&](const WorkbenchEvent& e) {
    if (e.kind == WorkbenchEvent::Kind::reply) replies.push_back(e.reply);
  });
  ASSERT_TRUE(workbench.run().ok());
  const std::vector<std::string> expected{file + ":2: not valid JSON - skipped",
                                          file + ":3: the line has no numeric \"t\" - skipped"};
  EXPECT_EQ(reported, expected);
  EXPECT_EQ(workbench.problems(), expected);
  EXPECT_EQ(replies,
            (std::vector<std::string>{"heard \"hello\" with 0 objects on the table",
                                      "heard \"still here\" with 0 objects on the table"}));
  EXPECT_EQ(workbench.snapshot().observations, 2);
}

// --- recognised activities reach the symbolic layer -------------------------------------

// A table image of `parts` ("colour-type"), the first at x = first_x, 150 mm apart.
reasoning::Observation table(double t, std::vector<std::string> parts, double first_x = 100) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::table;
  o.table.t = t;
  double x = first_x;
  for (const auto& p : parts) {
    const auto dash = p.find('-');
    o.table.objects.push_back({p.substr(dash + 1), p.substr(0, dash), "", {x, 100}, 1.0});
    x += 150;
  }
  return o;
}

reasoning::Observation activity(double t, std::optional<Hand> hand, std::string connect) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::activity;
  o.activity.model = hand ? (*hand == Hand::left ? "Pick/Place L" : "Pick/Place R") : "Connect";
  o.activity.p_end = 0.5;
  o.activity.hand = hand;
  o.activity.action = hand ? "pick_or_place" : "connect";
  o.activity.connect = std::move(connect);
  return o;
}

// Runs `observations` through a Workbench with no filtering; returns its action events.
std::vector<reasoning::ActionEvent> run(const std::vector<reasoning::Observation>& observations,
                                        Snapshot* snapshot = nullptr) {
  WorkbenchOptions o;
  o.memory = reasoning::PartMemoryOptions::unfiltered();
  auto workbench = Workbench::create(o).value();
  std::vector<reasoning::ActionEvent> out;
  workbench.subscribe([&](const WorkbenchEvent& e) {
    if (e.kind == WorkbenchEvent::Kind::action) out.push_back(e.action);
  });
  for (const auto& observation : observations) EXPECT_TRUE(workbench.push(observation).ok());
  if (snapshot) *snapshot = workbench.snapshot();
  return out;
}

TEST(WorkbenchActivities, APickPlaceActivityChoosesThePickingHand) {
  const std::vector<reasoning::Observation> without{table(0, {"red-round-bolt"}), table(1, {})};
  auto plain = run(without);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(plain[1].kind, ActionKind::pick);
  EXPECT_EQ(plain[1].hand, Hand::left);  // both hands empty: hand 1

  Snapshot snapshot;
  auto hinted =
      run({table(0, {"red-round-bolt"}), activity(0.5, Hand::right, ""), table(1, {})}, &snapshot);
  ASSERT_EQ(hinted.size(), 2u);
  EXPECT_EQ(hinted[1].kind, ActionKind::pick);
  EXPECT_EQ(hinted[1].hand, Hand::right);
  EXPECT_NE(hinted[1].reason.find("the right hand as the recognised activity Pick/Place R "
                                  "(p_end 0.5, t=0.5) says"),
            std::string::npos)
      << hinted[1].reason;
  ASSERT_EQ(snapshot.activities.size(), 1u);
  EXPECT_EQ(snapshot.activities[0].activity.model, "Pick/Place R");
  EXPECT_EQ(snapshot.scene.hand(Hand::right).notation, "red-round-bolt#1");

  // Outside the window (2 s) the activity says nothing.
  auto late = run({table(0, {"red-round-bolt"}), activity(0.5, Hand::right, ""), table(3, {})});
  ASSERT_EQ(late.size(), 2u);
  EXPECT_EQ(late[1].hand, Hand::left);
}

TEST(WorkbenchActivities, AConnectTypeChoosesPutOrScrew) {
  // Left builds (red-round-bolt#1 wood-bar3#2 yellow-cube#3), right picks blue-round-bolt#4.
  // When wood-bar5 disappears too, the assembly can go onto the blue bolt as a misc part
  // (through the bar's free hole) or as a nut part (into the cube's free thread): Put is
  // preferred (p. 44) unless a recognised Connect says Screw.
  const std::vector<std::string> parts{"red-round-bolt", "wood-bar3", "yellow-cube",
                                       "blue-round-bolt", "wood-bar5"};
  std::vector<reasoning::Observation> stream;
  for (size_t gone = 0; gone <= parts.size(); ++gone)
    stream.push_back(
        table(static_cast<double>(gone),
              std::vector<std::string>(parts.begin() + static_cast<long>(gone), parts.end()),
              100 + 150 * static_cast<double>(gone)));
  auto put = run(stream);
  ASSERT_EQ(put.size(), 13u);
  EXPECT_EQ(put[9].kind, ActionKind::screw);  // the cube onto [red-round-bolt#1 wood-bar3#2]
  EXPECT_EQ(put[11].kind, ActionKind::put);
  EXPECT_EQ(put[11].result,
            "[blue-round-bolt#4 misc:(red-round-bolt#1 wood-bar3#2 yellow-cube#3)]");

  stream.insert(stream.end() - 1, activity(4.5, std::nullopt, "Screw R"));
  auto screw = run(stream);
  ASSERT_EQ(screw.size(), 13u);
  EXPECT_EQ(screw[11].kind, ActionKind::screw);
  EXPECT_EQ(screw[11].result,
            "(blue-round-bolt#4 nut:(red-round-bolt#1 wood-bar3#2 yellow-cube#3))");
  EXPECT_NE(screw[11].reason.find("(Screw R as the recognised activity Connect at t=4.5 says)"),
            std::string::npos)
      << screw[11].reason;
}

// The hand-to-object association (issue 28): the Workbench hands the tracked hands (person-
// camera pixels, mapped to the table by TableCameraOptions::person_to_table) to the action
// detector, which gives a Pick to the hand that came nearest the part when it was last seen —
// here the right hand, reaching to the bolt in the table's middle; without tracked hands the
// two-hand model's rule gives it to the left hand. The disappearance is reported T_skip
// (1.2 s) after the part was last seen, when both hands are back at rest, as far from the
// bolt as each other: the latest positions alone would not tell.
TEST(Workbench, AttributesAPickToTheTrackedHandNearestThePart) {
  auto pick_hand = [](bool with_hands) {
    WorkbenchOptions options;
    auto bench = Workbench::create(options).value();
    std::optional<Hand> picked;
    bench.subscribe([&](const WorkbenchEvent& e) {
      if (e.kind == WorkbenchEvent::Kind::action && e.action.kind == ActionKind::pick)
        picked = e.action.hand;
    });
    // The bolt at table (0, 150) mm: person-camera pixel (96, 70 + 150 * 74/384) = (96, 98.9);
    // the hands rest at (60, 62) and (132, 62), table (-96, -41.5) and (96, -41.5) mm.
    for (int f = 0; f <= 100; ++f) {
      const double t = f * 0.04;
      const bool reaching = t >= 0.6 && t <= 1.2;
      const reasoning::TablePosition right =
          reaching ? reasoning::TablePosition{96, 99} : reasoning::TablePosition{132, 62};
      if (with_hands) {
        EXPECT_TRUE(bench.push(ImageHands{t, {{Hand::left, {60, 62}}, {Hand::right, right}}}).ok());
      }
      reasoning::Observation table;
      table.t = t;
      table.stream = reasoning::StreamKind::table;
      table.table.t = t;
      if (t < 1.0) {
        reasoning::TableObject bolt;
        bolt.type = "round-bolt";
        bolt.colour = "red";
        bolt.position = {0, 150};
        table.table.objects.push_back(bolt);
      }
      EXPECT_TRUE(bench.push(table).ok());
    }
    return picked;
  };
  EXPECT_EQ(pick_hand(true), Hand::right);
  EXPECT_EQ(pick_hand(false), Hand::left);
}

}  // namespace
}  // namespace werkbank::pipeline
