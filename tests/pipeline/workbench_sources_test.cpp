// Opening a Workbench from its files, adding its sources, and replaying a stream
// (pipeline/workbench_sources.hpp, pipeline/replay.hpp): exit codes and messages.
#include "werkbank/pipeline/workbench_sources.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/pipeline/replay.hpp"

namespace werkbank::pipeline {
namespace {

TEST(WorkbenchSources, MissingOptionsFileIsReportedWithTheCommand) {
  std::ostringstream err;
  WorkbenchFiles files;
  files.options_file = "/nonexistent.json";
  EXPECT_FALSE(open_workbench(files, "run", {}, err));
  EXPECT_EQ(err.str().rfind("werkbank run: ", 0), 0u) << err.str();
}

TEST(WorkbenchSources, ExitCodesNameWhatFailed) {
  std::ostringstream err;
  auto bench = open_workbench({}, "run", {}, err);
  ASSERT_TRUE(bench) << err.str();
  SourceOptions bad_stream;
  bad_stream.person = "x";
  bad_stream.person_stream = "bogus";
  EXPECT_EQ(add_sources(bad_stream, *bench, "run", err), 2);
  SourceOptions missing;
  missing.observations = {"/nonexistent.jsonl"};
  EXPECT_EQ(add_sources(missing, *bench, "run", err), 1);
  SourceOptions bad_from;
  bad_from.replay = "/nonexistent";
  bad_from.from = "bogus";
  EXPECT_EQ(add_sources(bad_from, *bench, "run", err), 2);
  EXPECT_NE(err.str().find("werkbank run: --from must be regions, hands or observations, got "
                           "bogus\n"),
            std::string::npos)
      << err.str();
}

TEST(WorkbenchSources, PersonCameraIsSkippedBesideOtherSources) {
  std::ostringstream err;
  auto bench = open_workbench({}, "run", {}, err);
  ASSERT_TRUE(bench);
  SourceOptions sources;
  sources.person = "/nonexistent.avi";
  sources.observations = {data_file("sessions/demo-session.jsonl").string()};
  bool person_failed = false;
  EXPECT_EQ(add_sources(sources, *bench, "run", err, &person_failed), 0);
  EXPECT_TRUE(person_failed);
  EXPECT_NE(err.str().find("going on without the person camera"), std::string::npos);
}

TEST(WorkbenchSources, TableRecognitionIsChecked) {
  SourceOptions sources;
  sources.table_recognition = "bogus";
  WorkbenchOptions options;
  EXPECT_FALSE(apply_camera_options(sources, options));
}

TEST(Replay, DemoSessionEndsWithTheScene) {
  std::ostringstream out, err;
  ReplayOptions options;
  options.file = data_file("sessions/demo-session.jsonl").string();
  options.json = true;
  EXPECT_EQ(run_replay(options, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("{\"scene\":"), std::string::npos);
  options.file = "/nonexistent.jsonl";
  EXPECT_EQ(run_replay(options, out, err), 1);
  EXPECT_NE(err.str().find("werkbank replay: cannot open observation stream"), std::string::npos);
}

}  // namespace
}  // namespace werkbank::pipeline
