// The person-camera chain as a user runs it, through real pipes (issue 11):
//   werkbank skin run FRAMES --jsonl | werkbank track - | werkbank gestures recognise … - |
//   werkbank replay -
// on a generated person camera (always) and on real frames from ../shared/data (skips when
// absent); and the same frames through the Workbench in one process (`werkbank run --person
// FRAMES`), which must find the same hands and the same activities: the two configurations
// share one format per stream and one implementation per stage.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_werkbank.hpp"

namespace {

namespace fs = std::filesystem;
using werkbank::testing_support::CommandRun;
using werkbank::testing_support::slurp;
using werkbank::testing_support::werkbank;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

struct ChainRun {
  int exit_code = -1;
  std::vector<std::string> recognised;  // what `gestures recognise` wrote
  std::string replay, errors;
};

// Runs the chain on FRAMES; the recognised stream is kept with tee for the checks.
ChainRun run_chain(const fs::path& dir, const fs::path& frames, const fs::path& models) {
  const std::string w = WERKBANK_BINARY;
  const fs::path recognised = dir / "recognised.jsonl", replay = dir / "replay.txt",
                 errors = dir / "errors.txt";
  const std::string command = w + " skin run '" + frames.string() + "' --init global --jsonl | " +
                              w + " track - | " + w + " gestures recognise --models '" +
                              models.string() + "' - | tee '" + recognised.string() + "' | " + w +
                              " replay -";
  const std::string shell =
      "/bin/sh -c \"" + command + "\" >'" + replay.string() + "' 2>'" + errors.string() + "'";
  ChainRun r;
  const int status = std::system(shell.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.recognised = lines_of(slurp(recognised.string()));
  r.replay = slurp(replay.string());
  r.errors = slurp(errors.string());
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// DIR/frames: generated person 7's camera (394 frames); DIR/models.json: models trained on
// generated persons.
void generate_person_and_models(const fs::path& dir) {
  const CommandRun frames =
      werkbank("sim person --person 7 --out '" + (dir / "frames").string() + "'");
  ASSERT_EQ(frames.exit_code, 0) << frames.err;
  EXPECT_TRUE(has(frames.out, "wrote 394 frames (192x144, 25 Hz)")) << frames.out;
  const CommandRun trained =
      werkbank("gestures train --generated --out '" + (dir / "models.json").string() + "'");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
}

TEST(PersonCameraChain, GeneratedPersonThroughPipes) {
  const fs::path dir = fresh_dir("werkbank_chain_generated");
  ASSERT_NO_FATAL_FAILURE(generate_person_and_models(dir));

  const ChainRun r = run_chain(dir, dir / "frames", dir / "models.json");
  ASSERT_EQ(r.exit_code, 0) << r.errors;
  EXPECT_EQ(r.errors, "");  // no stage reported a skipped line
  int hands = 0, both = 0;
  std::vector<std::string> activities;
  for (const auto& line : r.recognised) {
    if (has(line, R"("stream":"hands")")) {
      ++hands;
      both += has(line, R"("hand":"left")") && has(line, R"("hand":"right")") ? 1 : 0;
    } else if (has(line, R"("event":"activity")")) {
      activities.push_back(line);
    }
  }
  EXPECT_EQ(hands, 394);  // one hands line per frame passed through
  EXPECT_GE(both, 390);   // both hands found from the third frame on
  // The thesis's test sequence of this person (`sim person` prints the truth): Pick/Place R,
  // Pick/Place L, Connect (Put), Pick/Place L, Connect (Screw L), Pick/Place R.
  ASSERT_EQ(activities.size(), 6u) << r.replay;
  EXPECT_TRUE(has(activities[0], R"("parent":"Pick/Place R")")) << activities[0];
  EXPECT_TRUE(has(activities[0], R"("hand":"right")")) << activities[0];
  EXPECT_TRUE(has(activities[0], R"("action":"pick_or_place")")) << activities[0];
  EXPECT_TRUE(has(activities[1], R"("hand":"left")")) << activities[1];
  EXPECT_TRUE(has(activities[2], R"("parent":"Connect")")) << activities[2];
  EXPECT_TRUE(has(activities[2], R"("action":"connect")")) << activities[2];
  EXPECT_TRUE(has(activities[2], R"("connect":"Put")")) << activities[2];
  EXPECT_FALSE(has(activities[2], R"("hand")")) << activities[2];  // both hands: no one hand
  EXPECT_TRUE(has(activities[4], R"("connect":"Screw L")")) << activities[4];
  EXPECT_TRUE(has(activities[5], R"("parent":"Pick/Place R")")) << activities[5];
  // The replay read every line: 394 hands lines and 6 activities.
  EXPECT_TRUE(has(r.replay, "after 400 observations")) << r.replay;
}

// The lines of `lines` that contain `part`, in order.
std::vector<std::string> with(const std::vector<std::string>& lines, const std::string& part) {
  std::vector<std::string> out;
  for (const auto& line : lines)
    if (has(line, part)) out.push_back(line);
  return out;
}

TEST(PersonCameraChain, TheWorkbenchAgreesWithThePipes) {
  const fs::path dir = fresh_dir("werkbank_chain_workbench");
  ASSERT_NO_FATAL_FAILURE(generate_person_and_models(dir));
  const ChainRun pipes = run_chain(dir, dir / "frames", dir / "models.json");
  ASSERT_EQ(pipes.exit_code, 0) << pipes.errors;

  // The Workbench on the same frames: skin segmentation from the global model (as
  // `--init global`), tracking, activity recognition, the symbolic layer; every stream recorded.
  const CommandRun run =
      werkbank("run --person '" + (dir / "frames").string() + "' --models '" +
               (dir / "models.json").string() + "' --record '" + (dir / "recorded").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // No problem on stderr: only the run's summary for a person (three lines with --record).
  const auto said = lines_of(run.err);
  EXPECT_EQ(said.size(), 3u) << run.err;
  for (const auto& line : said) EXPECT_EQ(line.rfind("werkbank run: ", 0), 0u) << line;
  const auto events = lines_of(run.out);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().rfind(R"({"scene":)", 0), 0u) << events.back();

  // The same hands, line for line: the Workbench's recorded hands stream is what
  // `werkbank track -` wrote.
  const auto recorded_hands = lines_of(slurp((dir / "recorded" / "hands.jsonl").string()));
  const auto piped_hands = with(pipes.recognised, R"("stream":"hands")");
  ASSERT_EQ(piped_hands.size(), 394u);
  EXPECT_EQ(recorded_hands, piped_hands);
  EXPECT_EQ(lines_of(slurp((dir / "recorded" / "regions.jsonl").string())).size(), 394u);
  EXPECT_EQ(lines_of(slurp((dir / "recorded" / "image.jsonl").string())).size(), 394u);

  // The same activities, to the letter (time, parent, p_end, hand, action, Connect type).
  const auto activities = with(events, R"("event":"activity")");
  EXPECT_EQ(activities, with(pipes.recognised, R"("event":"activity")"));
  // Person 7's test sequence (`sim person` prints the truth).
  ASSERT_EQ(activities.size(), 6u) << run.out;
  const std::vector<std::string> parents = {
      R"("parent":"Pick/Place R")", R"("parent":"Pick/Place L")", R"("parent":"Connect")",
      R"("parent":"Pick/Place L")", R"("parent":"Connect")",      R"("parent":"Pick/Place R")"};
  // Each ends where the recogniser's p_end peaks (seconds at 25 Hz).
  // (The fourth moved from 8.8 to 8.84 s when S_class became an exact quantile, issue 20.)
  const std::vector<std::string> ends = {R"("t":2.16})", R"("t":4.44})", R"("t":6.64})",
                                         R"("t":8.84})", R"("t":13.0})", R"("t":15.24})"};
  for (size_t i = 0; i < parents.size(); ++i) {
    EXPECT_TRUE(has(activities[i], parents[i])) << i << ": " << activities[i];
    EXPECT_TRUE(has(activities[i], ends[i])) << i << ": " << activities[i];
  }
  EXPECT_TRUE(has(activities[2], R"("connect":"Put")")) << activities[2];
  EXPECT_TRUE(has(activities[4], R"("connect":"Screw L")")) << activities[4];
  // What the Workbench recorded as observations is what the symbolic layer took: the six
  // activities (the hands stay in the person camera's stages).
  EXPECT_EQ(lines_of(slurp((dir / "recorded" / "observations.jsonl").string())), activities);

  // Mixed configurations: the pipe's regions into the Workbench from stdin, and the recorded
  // hands replayed from their boundary, give the same activities again.
  const std::string w = WERKBANK_BINARY;
  const fs::path mixed_out = dir / "mixed.txt";
  const std::string pipe = w + " skin run '" + (dir / "frames").string() +
                           "' --init global --jsonl | " + w +
                           " run --person - --person-stream regions --models '" +
                           (dir / "models.json").string() + "' >'" + mixed_out.string() + "'";
  ASSERT_EQ(std::system(pipe.c_str()), 0) << pipe;
  EXPECT_EQ(with(lines_of(slurp(mixed_out.string())), R"("event":"activity")"), activities);
  const CommandRun replayed =
      werkbank("run --person '" + (dir / "recorded" / "hands.jsonl").string() +
               "' --person-stream hands --models '" + (dir / "models.json").string() + "'");
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
  EXPECT_EQ(with(lines_of(replayed.out), R"("event":"activity")"), activities);
  // The skin segmentation's own files, as `werkbank skin run` takes them.
  const CommandRun no_model =
      werkbank("run --person '" + (dir / "frames").string() + "' --skin-model /nonexistent.json");
  EXPECT_EQ(no_model.exit_code, 1);
  EXPECT_EQ(no_model.err,
            "werkbank run: skin segmentation: cannot open skin model /nonexistent.json\n");
}

TEST(PersonCameraChain, RealFramesThroughPipes) {
  const char* env = std::getenv("WERKBANK_SHARED_DATA");
  const fs::path shared =
      env ? fs::path(env) : fs::path(WERKBANK_SOURCE_DIR) / ".." / "shared" / "data";
  const fs::path frames = shared / "person" / "something-else" / "videos" / "13201";
  if (!fs::is_directory(frames))
    GTEST_SKIP()
        << "real frames not found at " << frames
        << " (the Something-Else clips of ../shared/data/person; set WERKBANK_SHARED_DATA)";
  const fs::path dir = fresh_dir("werkbank_chain_real");
  const CommandRun trained =
      werkbank("gestures train --generated --out '" + (dir / "models.json").string() + "'");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const ChainRun r = run_chain(dir, frames, dir / "models.json");
  ASSERT_EQ(r.exit_code, 0) << r.errors;
  EXPECT_EQ(r.errors, "");
  int hands = 0, with_hand = 0;
  for (const auto& line : r.recognised)
    if (has(line, R"("stream":"hands")")) {
      ++hands;
      with_hand += has(line, R"("hand":"left")") || has(line, R"("hand":"right")") ? 1 : 0;
    }
  EXPECT_EQ(hands, 49);      // the clip's 49 frames (0001.jpg … 0049.jpg)
  EXPECT_GE(with_hand, 40);  // a hand is selected once its track has lived a few frames
  EXPECT_TRUE(has(r.replay, "after " + std::to_string(r.recognised.size()) + " observations"))
      << r.replay;
}

fs::path shared_data() {
  const char* env = std::getenv("WERKBANK_SHARED_DATA");
  return env ? fs::path(env) : fs::path(WERKBANK_SOURCE_DIR) / ".." / "shared" / "data";
}

// No hands, no actions (issue 29): OpenCV's street video (pedestrians, no hand near a camera)
// gave a "Pick/Place R" with p_end 0.999 from specks of skin colour; each activity now carries
// its hand score and one of regions that were no hands is rejected, and the run says that the
// person camera found no hand.
TEST(PersonCameraChain, NoHandsNoActivities) {
  const fs::path video = shared_data() / "images" / "vtest.avi";
  if (!fs::exists(video))
    GTEST_SKIP() << "vtest.avi not found at " << video
                 << " (OpenCV's street video in ../shared/data/images; set WERKBANK_SHARED_DATA)";
  const fs::path dir = fresh_dir("werkbank_no_hands");
  const CommandRun trained =
      werkbank("gestures train --generated --out '" + (dir / "models.json").string() + "'");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const CommandRun run =
      werkbank("run --person '" + video.string() + "' --models '" + (dir / "models.json").string() +
               "' --record '" + (dir / "rec").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(with(lines_of(run.out), R"("event":"activity")").empty()) << run.out;
  EXPECT_TRUE(has(run.err, "werkbank run: the person camera found no hand in its 795 images"))
      << run.err;
  const std::string timings = slurp((dir / "rec" / "timings.json").string());
  EXPECT_TRUE(has(timings, R"("hand_frames": 0)")) << timings;
  EXPECT_TRUE(has(timings, R"("images": 795)")) << timings;
  // The video's own frame rate (10 Hz, cv::CAP_PROP_FPS): the second frame at 0.1 s.
  const auto images = lines_of(slurp((dir / "rec" / "image.jsonl").string()));
  ASSERT_GE(images.size(), 2u);
  EXPECT_TRUE(has(images[1], R"("t":0.100000)")) << images[1];
}

// A generated person's activities carry the hand score that let them through.
TEST(PersonCameraChain, GeneratedActivitiesCarryTheirHandScore) {
  const fs::path dir = fresh_dir("werkbank_hand_scores");
  ASSERT_NO_FATAL_FAILURE(generate_person_and_models(dir));
  const CommandRun run = werkbank("run --person '" + (dir / "frames").string() + "' --models '" +
                                  (dir / "models.json").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto activities = with(lines_of(run.out), R"("event":"activity")");
  ASSERT_EQ(activities.size(), 6u) << run.out;
  for (const auto& a : activities) EXPECT_TRUE(has(a, R"("hand_score":1.0)")) << a;
  EXPECT_FALSE(has(run.err, "no hand")) << run.err;
}

// An image folder's frames at 25 Hz unless --fps says otherwise; a video's at its own rate
// unless --fps says otherwise.
TEST(PersonCameraChain, FrameRateOfFoldersAndVideos) {
  const fs::path dir = fresh_dir("werkbank_fps");
  const CommandRun frames =
      werkbank("sim person --person 7 --out '" + (dir / "frames").string() + "'");
  ASSERT_EQ(frames.exit_code, 0) << frames.err;
  const auto second_image = [&](const std::string& flags, const std::string& person) {
    const fs::path rec = dir / ("rec" + std::to_string(std::hash<std::string>{}(flags + person)));
    const CommandRun run =
        werkbank("run --person '" + person + "' " + flags + " --record '" + rec.string() + "'");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    const auto images = lines_of(slurp((rec / "image.jsonl").string()));
    return images.size() >= 2 ? images[1] : std::string();
  };
  const std::string folder = (dir / "frames").string();
  EXPECT_TRUE(has(second_image("", folder), R"("t":0.040000)"));
  EXPECT_TRUE(has(second_image("--fps 12", folder), R"("t":0.083333)"));
  const CommandRun bad = werkbank("run --person '" + folder + "' --fps 0");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  const fs::path video = shared_data() / "images" / "vtest.avi";
  if (!fs::exists(video)) GTEST_SKIP() << "vtest.avi not found at " << video;
  EXPECT_TRUE(has(second_image("--fps 20", video.string()), R"("t":0.050000)"));
}

}  // namespace
