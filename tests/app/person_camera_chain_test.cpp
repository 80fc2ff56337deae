// The person-camera chain as a user runs it, through real pipes (issue 11):
//   werkbank skin run FRAMES --jsonl | werkbank track - | werkbank gestures recognise … - |
//   werkbank replay
// on a generated person camera (always) and on real frames from ../shared/data (skips when
// absent).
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

// Runs the chain on FRAMES; the recognised stream is kept with tee for the checks. Today's
// `werkbank replay` opens a path, so it reads the pipe as /dev/stdin.
ChainRun run_chain(const fs::path& dir, const fs::path& frames, const fs::path& models) {
  const std::string w = WERKBANK_BINARY;
  const fs::path recognised = dir / "recognised.jsonl", replay = dir / "replay.txt",
                 errors = dir / "errors.txt";
  const std::string command = w + " skin run '" + frames.string() + "' --init global --jsonl | " +
                              w + " track - | " + w + " gestures recognise --models '" +
                              models.string() + "' - | tee '" + recognised.string() + "' | " + w +
                              " replay /dev/stdin";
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

TEST(PersonCameraChain, GeneratedPersonThroughPipes) {
  const fs::path dir = fresh_dir("werkbank_chain_generated");
  const CommandRun frames =
      werkbank("sim person --person 7 --out '" + (dir / "frames").string() + "'");
  ASSERT_EQ(frames.exit_code, 0) << frames.err;
  EXPECT_TRUE(has(frames.out, "wrote 394 frames (192x144, 25 Hz)")) << frames.out;
  const CommandRun trained =
      werkbank("gestures train --generated --out '" + (dir / "models.json").string() + "'");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;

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

}  // namespace
