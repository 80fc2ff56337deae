// The Workbench's commands as a user runs them: `werkbank replay -` from a pipe, `--record`
// then a replay of the recording (the same scene), `--db` storing the placed assemblies,
// `werkbank run` on a generated session.
#include <string>

#include "run_werkbank.hpp"

namespace werkbank::testing_support {
namespace {

const std::string kDemo = std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/demo-session.jsonl";

// The last line of `text` (the {"scene":…} line of --json).
std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  const auto start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - start);
}

TEST(PipelineCli, ReplayReadsStdinLikeAFile) {
  const auto from_file = werkbank("replay " + kDemo + " --json");
  const auto from_pipe = werkbank("replay - --json < " + kDemo);
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  ASSERT_EQ(from_pipe.exit_code, 0) << from_pipe.err;
  EXPECT_EQ(from_pipe.out, from_file.out);
  EXPECT_EQ(last_line(from_file.out).rfind("{\"scene\":{", 0), 0u);
}

TEST(PipelineCli, ARecordedReplayGivesTheSameScene) {
  const std::string dir = ::testing::TempDir() + "werkbank_cli_recording";
  const auto live = werkbank("replay " + kDemo + " --json --record " + dir);
  ASSERT_EQ(live.exit_code, 0) << live.err;
  const auto again = werkbank("replay " + dir + "/observations.jsonl --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(last_line(again.out), last_line(live.out));
  EXPECT_NE(slurp(dir + "/events.jsonl").find("\"event\":\"fusion\""), std::string::npos);
}

TEST(PipelineCli, ReplayWithADatabaseStoresThePlacedAssemblies) {
  const std::string db = ::testing::TempDir() + "werkbank_cli_pipeline.db";
  std::remove(db.c_str());
  const auto r = werkbank("replay " + kDemo + " --db " + db);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("    Stored a1 as assembly #1 (new): orange-round-bolt - wood-bar3 - "
                       "green-cube\n"),
            std::string::npos)
      << r.out;
  const auto list = werkbank("db list --db " + db);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("(green-hexagon-bolt#4 wood-bar7#5 nut:(orange-round-bolt#1 "
                          "wood-bar3#2 green-cube#3))"),
            std::string::npos)
      << list.out;
  EXPECT_NE(list.out.find("(2 assemblies in"), std::string::npos) << list.out;
}

TEST(PipelineCli, RunOnAGeneratedSessionPrintsEventsAndTheScene) {
  const auto r = werkbank("run --generate 6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"event\":\"place\""), std::string::npos);
  EXPECT_NE(r.out.find("\"event\":\"stored\""), std::string::npos);
  EXPECT_EQ(last_line(r.out).rfind("{\"scene\":{", 0), 0u);
  const auto bad = werkbank("run --person " + kDemo + " --person-stream pixels");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--person-stream must be image, regions or hands, got pixels"),
            std::string::npos);
}

// The table stage's recognition flags: a word that is none of the four is refused by name,
// in `run` and in `eval session` (before any model is trained).
TEST(PipelineCli, ABadTableRecognitionIsRefusedByName) {
  const auto run = werkbank("run --generate 6 --table-recognition tasks");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(
                "--table-recognition must be whole, task-based, interval or changed, got 'tasks'"),
            std::string::npos)
      << run.err;
  const auto interval = werkbank(
      "run --generate 6 --table-recognition task-based "
      "--whole-image-every -1");
  EXPECT_EQ(interval.exit_code, 2);
  EXPECT_NE(interval.err.find("table_camera.whole_image_every must be >= 0, got -1"),
            std::string::npos)
      << interval.err;
  const auto eval = werkbank("eval session --sessions 1 --table-recognition whole,tasks");
  EXPECT_EQ(eval.exit_code, 2);
  EXPECT_NE(eval.err.find("interval, changed, a comma-separated list of them or both, got 'tasks'"),
            std::string::npos)
      << eval.err;
  EXPECT_EQ(eval.err.find("training"), std::string::npos) << eval.err;
}

}  // namespace
}  // namespace werkbank::testing_support
