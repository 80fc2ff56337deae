// A recorded run as a user makes one (issue 15): `werkbank run --person FRAMES --generate S
// --record DIR` on a generated person camera and a generated table session, then
//   - `werkbank run --replay DIR --from regions|hands|observations` gives the same events
//     (and the same later streams) as the recorded run;
//   - `werkbank report DIR --out report.html` draws it, against a truth file when given;
//   - `werkbank run --person 0` reads a file-backed fake camera (WERKBANK_CAMERA_0) and
//     gives the same events as the frames folder itself; without the variable the camera
//     error stays the one of a machine without a camera.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_werkbank.hpp"

namespace {

namespace fs = std::filesystem;
using werkbank::testing_support::CommandRun;
using werkbank::testing_support::slurp;
using werkbank::testing_support::werkbank;

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

int count_lines(const std::string& text, const std::string& part = "") {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line))
    if (!line.empty() && has(line, part)) ++n;
  return n;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// One recorded run shared by the tests: generated person 7's camera (394 frames), models
// trained on generated persons, and the generated table session of seed 3.
class RecordedRun : public ::testing::Test {
 protected:
  static fs::path dir() { return fs::path(::testing::TempDir()) / "report_replay"; }
  static fs::path frames() { return dir() / "frames"; }
  static fs::path models() { return dir() / "models.json"; }
  static fs::path original() { return dir() / "original"; }

  // ctest runs each test in a process of its own, two at a time: the first makes the
  // recording under a lock, the others wait and reuse it while it is newer than the binary.
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    const int lock = ::open((dir() / "lock").c_str(), O_CREAT | O_RDWR, 0644);
    ASSERT_GE(lock, 0);
    ::flock(lock, LOCK_EX);
    const fs::path done = original() / "timings.json";
    const bool fresh = fs::exists(done) && fs::exists(dir() / "original.out") &&
                       fs::last_write_time(done) > fs::last_write_time(WERKBANK_BINARY);
    int made = 0;
    std::string prepare;
    if (!fresh) {
      for (const auto& p : {frames(), models(), original()}) fs::remove_all(p);
      const std::string w = WERKBANK_BINARY;
      prepare = w + " sim person --person 7 --out " + q(frames()) + " >/dev/null && " + w +
                " gestures train --generated --out " + q(models()) + " >/dev/null && " + w +
                " run --person " + q(frames()) + " --generate 3 --models " + q(models()) +
                " --record " + q(original()) + " >" + q(dir() / "original.out");
      made = std::system(prepare.c_str());
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    ASSERT_EQ(made, 0) << prepare;
  }

  static std::string events(const fs::path& run) { return slurp((run / "events.jsonl").string()); }
};

TEST_F(RecordedRun, TheRecordingHoldsEveryStreamTheReportDraws) {
  for (const char* f :
       {"image.jsonl", "regions.jsonl", "hands.jsonl", "observations.jsonl", "events.jsonl",
        "probabilities.jsonl", "timings.json", "scene.json", "person-frame.ppm"})
    EXPECT_TRUE(fs::exists(original() / f)) << f;
  // One probabilities line per frame both hands were known in, each with the three parents.
  const std::string p = slurp((original() / "probabilities.jsonl").string());
  EXPECT_GT(count_lines(p), 300);
  EXPECT_EQ(count_lines(p, "\"Connect\""), count_lines(p));
  EXPECT_EQ(count_lines(p, "\"Pick/Place L\""), count_lines(p));
  const std::string timings = slurp((original() / "timings.json").string());
  for (const char* stage :
       {"skin segmentation", "hand tracking", "activity recognition", "symbolic layer"})
    EXPECT_TRUE(has(timings, stage)) << timings;
  // 394 frames through skin segmentation.
  EXPECT_TRUE(has(timings, "\"calls\": 394")) << timings;
  EXPECT_GT(count_lines(events(original()), "\"event\":\"activity\""), 0);
}

TEST_F(RecordedRun, AReplayFromEachStageGivesTheSameEvents) {
  const std::string recorded = events(original());
  ASSERT_GT(count_lines(recorded, "\"event\":\"pick\""), 0);
  for (const char* from : {"regions", "hands", "observations"}) {
    const fs::path replay = dir() / (std::string("from-") + from);
    fs::remove_all(replay);
    const CommandRun r = werkbank("run --replay " + q(original()) + " --from " + from +
                                  " --models " + q(models()) + " --record " + q(replay));
    ASSERT_EQ(r.exit_code, 0) << from << ": " << r.err;
    EXPECT_EQ(events(replay), recorded) << "from " << from;
    EXPECT_EQ(r.out, slurp((dir() / "original.out").string())) << "from " << from;
    // The streams after the stage are made again, the same.
    if (std::string(from) == "regions") {
      EXPECT_EQ(slurp((replay / "hands.jsonl").string()),
                slurp((original() / "hands.jsonl").string()));
    }
    if (std::string(from) != "observations") {
      EXPECT_EQ(slurp((replay / "probabilities.jsonl").string()),
                slurp((original() / "probabilities.jsonl").string()));
    }
    EXPECT_EQ(slurp((replay / "observations.jsonl").string()),
              slurp((original() / "observations.jsonl").string()))
        << "from " << from;
  }
}

TEST_F(RecordedRun, AReplayNamesWhatItCannotReplay) {
  CommandRun r = werkbank("run --replay " + q(original()) + " --from image");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "not image (image.jsonl holds frame times and sizes, not pixels)"))
      << r.err;
  r = werkbank("run --replay " + q(original()) + " --from nothing");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--from must be regions, hands or observations, got nothing")) << r.err;
  const fs::path symbolic = dir() / "symbolic-only";
  fs::remove_all(symbolic);
  ASSERT_EQ(werkbank("run --generate 3 --record " + q(symbolic)).exit_code, 0);
  r = werkbank("run --replay " + q(symbolic) + " --from hands");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, (symbolic / "hands.jsonl").string() +
                             " is missing: the recorded run had no hands stream"))
      << r.err;
  r = werkbank("run --replay " + q(dir() / "no-such-run"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "no-such-run is not a recording folder")) << r.err;
}

TEST_F(RecordedRun, TheReportDrawsTheRunAgainstItsTruth) {
  // The truth: the recorded run's own pick and place events, one pick moved by 5 s (so one
  // true pick is missed and one recognised pick is spurious) and, when there is a second,
  // that one of another part (the timeline matches the part kind too: missed as well).
  std::istringstream in(events(original()));
  std::ofstream truth(dir() / "truth.jsonl");
  std::string line;
  int picks = 0, places = 0;
  bool moved = false;
  while (std::getline(in, line)) {
    const bool pick = has(line, "\"event\":\"pick\""), place = has(line, "\"event\":\"place\"");
    if (!pick && !place) continue;
    (pick ? picks : places)++;
    if (pick && !moved) {
      auto event = nlohmann::json::parse(line);
      event["t"] = event["t"].get<double>() + 5.0;
      line = event.dump();
      moved = true;
    } else if (pick && picks == 2) {
      auto event = nlohmann::json::parse(line);
      event["part"] = "purple-felly#99";
      line = event.dump();
    }
    truth << line << "\n";
  }
  truth.close();
  ASSERT_GT(picks, 0);
  const fs::path html = dir() / "report.html";
  const CommandRun r = werkbank("report " + q(original()) + " --out " + q(html) + " --truth " +
                                q(dir() / "truth.jsonl") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"truth_actions\":" + std::to_string(picks + places))) << r.out;
  const int wrong = picks >= 2 ? 2 : 1;  // moved, and another part
  EXPECT_TRUE(has(r.out, "\"matched\":" + std::to_string(picks + places - wrong))) << r.out;
  const std::string page = slurp(html.string());
  for (const char* section :
       {"Recognised actions over time", "Hand contents over time", "Table contents over time",
        "Assemblies", "Hand trajectories", "End probabilities", "Dialog", "Stage timings"})
    EXPECT_TRUE(has(page, section)) << section;
  EXPECT_TRUE(has(page, "true (missed) pick"));
  EXPECT_TRUE(has(page, "spurious pick"));
  EXPECT_TRUE(has(page, "data:image/png;base64,"));  // the recorded frame under the tracks
  EXPECT_TRUE(has(page, "class=\"assembly\"") || has(page, "class='assembly'"));
  // Self-contained: nothing fetched from elsewhere, no script.
  EXPECT_FALSE(has(page, "<script"));
  EXPECT_FALSE(has(page, "src='http"));
  EXPECT_FALSE(has(page, "href='http"));
}

TEST_F(RecordedRun, TheReportNamesAFolderThatIsNoRecording) {
  CommandRun r = werkbank("report " + q(dir() / "frames") + " --out -");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err,
                  "holds none of the files of a recording (events.jsonl, "
                  "observations.jsonl, timings.json, …): not a recording"))
      << r.err;
  // A malformed line is named with its file and line, and the rest is drawn.
  const fs::path broken = dir() / "broken";
  fs::remove_all(broken);
  fs::create_directories(broken);
  std::ofstream(broken / "events.jsonl")
      << "{\"t\":1.0,\"event\":\"new\",\"id\":\"p1\",\"subject\":\"red-round-bolt\","
         "\"hands\":{\"left\":{\"kind\":\"empty\",\"id\":\"\"},\"right\":{\"kind\":\"empty\","
         "\"id\":\"\"}}}\nnot json\n";
  r = werkbank("report " + q(broken) + " --out " + q(broken / "r.html") + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, (broken / "events.jsonl").string() + ":2: not a JSON object - skipped"))
      << r.err;
  EXPECT_TRUE(has(r.out, "\"actions\":1")) << r.out;
}

// `run --dialog` answers each text observation on the scene at its time; the report shows the
// transcript.
TEST_F(RecordedRun, ARunWithTheDialogAnswersTheQuestionsAndTheReportShowsThem) {
  const fs::path asked = dir() / "asked";
  fs::remove_all(asked);
  const std::string questions =
      std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/hand-questions.jsonl";
  CommandRun r = werkbank("run --generate 3 --dialog --observations " + q(questions) +
                          " --record " + q(asked));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string recorded = events(asked);
  EXPECT_EQ(count_lines(recorded, "\"event\":\"reply\""), 10) << recorded;
  EXPECT_TRUE(has(recorded,
                  "\"reply\":\"Your left hand is empty.\",\"t\":2.0,"
                  "\"text\":\"what is in my left hand?\""))
      << recorded;
  r = werkbank("report " + q(asked) + " --out " + q(asked / "report.html"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp((asked / "report.html").string());
  size_t rows = 0;
  for (auto at = page.find("<tr class='turn'>"); at != std::string::npos;
       at = page.find("<tr class='turn'>", at + 1))
    ++rows;
  EXPECT_EQ(rows, 10u);
  // Without --dialog the same run has no replies.
  r = werkbank("run --generate 3 --observations " + q(questions));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_lines(r.out, "\"event\":\"reply\""), 0);
}

TEST_F(RecordedRun, CameraZeroReadsAFileBackedFakeCamera) {
  const fs::path fake = dir() / "fake-camera";
  fs::remove_all(fake);
  ::setenv("WERKBANK_CAMERA_0", frames().c_str(), 1);
  const CommandRun r =
      werkbank("run --person 0 --generate 3 --models " + q(models()) + " --record " + q(fake));
  ::unsetenv("WERKBANK_CAMERA_0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(events(fake), events(original()));
  EXPECT_EQ(count_lines(slurp((fake / "image.jsonl").string())), 394);
  // A fake camera that is not there is named with its variable.
  ::setenv("WERKBANK_CAMERA_0", (dir() / "nothing").c_str(), 1);
  const CommandRun missing = werkbank("run --person 0");
  ::unsetenv("WERKBANK_CAMERA_0");
  EXPECT_EQ(missing.exit_code, 1);  // a camera that cannot be opened is a bad input
  EXPECT_TRUE(has(missing.err, "camera 0 (WERKBANK_CAMERA_0=" + (dir() / "nothing").string() +
                                   "): " + (dir() / "nothing").string() +
                                   ": no such file, folder or camera index"))
      << missing.err;
  // Without the variable: the error of a machine without that camera.
  const CommandRun none = werkbank("run --person 97");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_TRUE(has(none.err,
                  "werkbank run: cannot open camera 97 (no camera with that index; "
                  "cameras are /dev/video*)"))
      << none.err;
}

}  // namespace
