// What a careful new user tries first: random bytes, a binary file for a plan, a video that
// is none, a camera that is not there, a folder of other things. Each gets a few short,
// printable lines of werkbank's own and a failing exit status, never a flood and never a
// silent success.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "run_werkbank.hpp"

namespace werkbank {
namespace {

namespace fs = std::filesystem;
using testing_support::werkbank;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("werkbank_new_user_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `bytes` random bytes (fixed seed), as a file.
fs::path random_file(const fs::path& path, std::size_t bytes) {
  std::mt19937 rng(19);
  std::ofstream out(path, std::ios::binary);
  for (std::size_t i = 0; i < bytes; ++i) out.put(static_cast<char>(rng() % 256));
  return path;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// No control byte but the newline; bytes >= 0x80 only as parts of the messages' own "…".
void expect_printable(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') continue;
    ASSERT_GE(c, 0x20) << "a control byte at " << i << " of: " << text;
    ASSERT_NE(c, 0x7f) << text;
    if (c >= 0x80) {
      ASSERT_EQ(text.compare(i, 3, "\xe2\x80\xa6"), 0) << "a raw byte at " << i << " of: " << text;
      i += 2;
    }
  }
}

class GarbageStream : public testing::TestWithParam<std::string> {};

// `werkbank replay` and `werkbank track` on 100 kB of random bytes: the first five problems,
// one summary, one verdict; exit 1.
TEST_P(GarbageStream, FailsWithAFewLinesAndASummary) {
  const auto file = random_file(scratch(GetParam()) / "random.bin", 100000);
  const auto run = werkbank(GetParam() + " " + file.string());
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.out, "");
  const auto lines = lines_of(run.err);
  ASSERT_EQ(lines.size(), 7u) << run.err;
  const std::string prefix = "werkbank " + GetParam() + ": ";
  for (const auto& line : lines) EXPECT_EQ(line.rfind(prefix, 0), 0u) << line;
  EXPECT_NE(lines[5].find(" more problems not shown; "), std::string::npos) << lines[5];
  EXPECT_NE(lines[6].find(file.string() + ": no valid line: all "), std::string::npos) << lines[6];
  expect_printable(run.err);
}

INSTANTIATE_TEST_SUITE_P(Commands, GarbageStream, testing::Values("replay", "track"));

TEST(NewUser, AStreamWithOneValidLineAmongGarbageStillRuns) {
  const auto dir = scratch("mixed");
  const auto file = dir / "mixed.jsonl";
  {
    std::ofstream out(file, std::ios::binary);
    out << "\x01\x02garbage\n{\"t\":1.0,\"stream\":\"text\",\"text\":\"hello\"}\n";
  }
  const auto run = werkbank("replay " + file.string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "werkbank replay: " + file.string() + ":1: not valid JSON - skipped\n");
}

TEST(NewUser, PlanVerifyQuotesAndCutsABinaryPlan) {
  const auto dir = scratch("plan");
  const auto plan = random_file(dir / "plan.bin", 5000);
  ASSERT_EQ(werkbank("db add '(red-round-bolt wood-bar3 yellow-cube)' --name airplane --db " +
                     (dir / "w.db").string())
                .exit_code,
            0);
  const auto run = werkbank("plan verify " + plan.string() + " --against airplane --db " +
                            (dir / "w.db").string());
  EXPECT_EQ(run.exit_code, 1);  // a bad input file (issue 30: one exit-code rule)
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_LT(run.err.size(), 300u) << run.err;
  EXPECT_NE(run.err.find(": unknown step \""), std::string::npos) << run.err;
  expect_printable(run.err);
}

TEST(NewUser, TheNotationParserQuotesRawBytes) {
  const auto run = werkbank("assembly parse \"$(printf '(\\001\\377-bolt cube)')\"");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("unknown colour \"\\x01\\xff\""), std::string::npos) << run.err;
  expect_printable(run.err);
}

TEST(NewUser, SkinRunOnANonVideoSaysSoInOneLine) {
  const auto file = random_file(scratch("video") / "clip.avi", 20000);
  const auto run = werkbank("skin run " + file.string() + " --init global");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "werkbank skin run: " + file.string() +
                         ": not an image and not a video OpenCV reads (images: .jpg, .png, ...; "
                         "videos: what FFmpeg decodes)\n");
}

TEST(NewUser, ACameraThatIsNotThereIsOneLine) {
  const auto run = werkbank("skin run 97 --init global");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "werkbank skin run: cannot open camera 97 (no camera with that index; cameras are "
            "/dev/video*)\n");
}

// The pipeline goes on with the table stream when the person camera is not there.
TEST(NewUser, RunGoesOnWithTheOtherStreamWithoutTheCamera) {
  const std::string session =
      std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/demo-session.jsonl";
  const auto run = werkbank("run --person 97 --observations " + session);
  EXPECT_EQ(run.exit_code, 1);
  // The camera's line, then the run's summary for a person.
  EXPECT_EQ(run.err.substr(0, run.err.find('\n') + 1),
            "werkbank run: cannot open camera 97 (no camera with that index; cameras are "
            "/dev/video*); going on without the person camera\n");
  EXPECT_NE(run.err.find("\nwerkbank run: the table: "), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("\"event\":\"place\""), std::string::npos);
  EXPECT_NE(run.out.find("{\"scene\":"), std::string::npos);
}

TEST(NewUser, AFolderWithoutImagesNamesWhatItHas) {
  const auto dir = scratch("folder");
  std::ofstream(dir / "notes.txt") << "not an image\n";
  std::ofstream(dir / "clip.avi") << "not a video either\n";
  const auto run = werkbank("skin run " + dir.string() + " --init global");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "werkbank skin run: " + dir.string() +
                         ": no image files (.jpg, .png, ...) in folder (2 other files)\n");
}

}  // namespace
}  // namespace werkbank
