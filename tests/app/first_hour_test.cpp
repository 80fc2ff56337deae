// What a newcomer met in the first hour (issue 30, the command line): "did you mean" for
// subcommands and flags, help with examples, `werkbank help`, clean messages for whole-file
// parsers, `run` that talks and keeps what it made when interrupted, `report` of a run
// without events and with long labels, `serve --sim` without models, a demo that stays in its
// own temporary folder.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_werkbank.hpp"

namespace werkbank {
namespace {

namespace fs = std::filesystem;
using testing_support::CommandRun;
using testing_support::listed_subcommands;
using testing_support::slurp;
using testing_support::spawn_werkbank;
using testing_support::werkbank;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("werkbank_first_hour_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::string repo = WERKBANK_SOURCE_DIR;
const std::string session = repo + "/data/sessions/demo-session.jsonl";

// --- did you mean, help ---------------------------------------------------------------

TEST(DidYouMean, AMisspelledSubcommand) {
  const CommandRun r = werkbank("dialgo");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "werkbank: unknown subcommand \"dialgo\"; did you mean \"dialog\"?\n"
            "Run 'werkbank --help' for its subcommands.\n");
}

TEST(DidYouMean, AMisspelledSubcommandOfAGroup) {
  const CommandRun r = werkbank("db lsit");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "werkbank db: unknown subcommand \"lsit\"; did you mean \"list\"?"))
      << r.err;
}

TEST(DidYouMean, AMisspelledFlagAndTheFileAfterIt) {
  const CommandRun r = werkbank("dialog --sceen scene.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "werkbank dialog: unknown flag \"--sceen\"; did you mean \"--scene\"?\n"
            "Run 'werkbank dialog --help' for its options.\n");
}

TEST(DidYouMean, NothingCloseIsNotGuessed) {
  const CommandRun r = werkbank("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(has(r.err, "did you mean")) << r.err;
}

TEST(Usage, AMissingOutPointsToTheSubcommandsHelp) {
  const CommandRun r = werkbank("sim person");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "werkbank sim person: --out is required\n"
            "Run 'werkbank sim person --help' for its options.\n");
}

TEST(Help, HelpCommandPrintsTheCommandsHelp) {
  const CommandRun direct = werkbank("plan verify --help");
  const CommandRun via_help = werkbank("help plan verify");
  EXPECT_EQ(via_help.exit_code, 0);
  EXPECT_EQ(via_help.out, direct.out);
  EXPECT_TRUE(has(via_help.out, "Usage: werkbank plan verify")) << via_help.out;
  EXPECT_EQ(werkbank("help").out, werkbank("--help").out);
  const CommandRun wrong = werkbank("help plan verfiy");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_TRUE(has(wrong.err, "did you mean \"verify\"?")) << wrong.err;
}

// Every command's help ends with "Examples:" and 1 to 3 command lines (data/help-examples.txt);
// each example names flags its command has.
TEST(Help, EveryCommandEndsWithExamples) {
  std::vector<std::string> todo = {""};
  int checked = 0;
  while (!todo.empty()) {
    const std::string path = todo.back();
    todo.pop_back();
    const CommandRun r = werkbank(path + " --help");
    ASSERT_EQ(r.exit_code, 0) << path;
    EXPECT_EQ(r.err, "") << path;  // data/help-examples.txt applied without a complaint
    const auto lines = lines_of(r.out);
    std::size_t at = lines.size();
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i] == "Examples:") at = i;
    ASSERT_LT(at, lines.size()) << "werkbank" << path << " --help has no examples";
    const std::size_t count = lines.size() - at - 1;
    EXPECT_GE(count, 1u) << path;
    EXPECT_LE(count, 3u) << path;
    for (std::size_t i = at + 1; i < lines.size(); ++i) {
      const std::string& example = lines[i];
      EXPECT_TRUE(example.rfind("  werkbank", 0) == 0 || example.rfind("  echo ", 0) == 0)
          << path << ": " << example;
      // The example's command is this one or one below it; its flags are in its help.
      const std::string command = "werkbank" + path;
      if (example.find(command) == std::string::npos) continue;
      const std::string after = example.substr(example.find(command) + command.size());
      const std::string own = after.substr(0, after.find_first_of("|&"));
      std::smatch m;
      std::string rest = own;
      while (std::regex_search(rest, m, std::regex(R"((^|\s)(--[a-z][a-z-]*))"))) {
        if (listed_subcommands(r.out).empty()) {
          EXPECT_TRUE(has(r.out, m[2].str())) << path << ": " << example << " names " << m[2];
        }
        rest = m.suffix();
      }
    }
    for (const auto& sub : listed_subcommands(r.out)) todo.push_back(path + " " + sub);
    ++checked;
  }
  EXPECT_GE(checked, 60);
}

TEST(Help, RunAndServeGroupTheirFlags) {
  for (const char* command : {"run", "serve"}) {
    const std::string help = werkbank(std::string(command) + " --help").out;
    for (const char* group :
         {"Sources:", "Person camera:", "Table camera:", "Action recognition:", "Workbench:"})
      EXPECT_TRUE(has(help, std::string("\n") + group + "\n")) << command << ": " << group;
  }
  EXPECT_TRUE(has(werkbank("serve --help").out, "\nServer:\n"));
  EXPECT_TRUE(has(werkbank("run --help").out, "\nOutput:\n"));
}

// --- whole-file parsers ---------------------------------------------------------------

class CleanParseMessage : public testing::TestWithParam<std::string> {};

// An empty file, one of blanks and a binary one as a scene, a catalogue, a cluster, a
// gesture model and a recognition options file: the file, what is wrong, exit 1, never the
// JSON library's "[json.exception.parse_error.101]".
TEST_P(CleanParseMessage, ForEmptyAndBinaryFiles) {
  const auto dir = scratch("parse_" + GetParam());
  const std::vector<std::pair<std::string, std::string>> files = {
      {"empty.json", ""}, {"blank.json", "  \n\n"}, {"binary.json", std::string("\x00\x01PK", 4)}};
  const std::vector<std::string> expected = {
      "the file is empty (it must hold a JSON object)",
      "the file holds only blanks (it must hold a JSON object)",
      "not a text file (byte 1 is \\x00; it must hold a JSON object)"};
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path file = dir / files[i].first;
    std::ofstream(file, std::ios::binary) << files[i].second;
    const std::string f = "'" + file.string() + "'";
    const std::map<std::string, std::string> commands = {
        {"scene", "dialog --db " + (dir / "w.db").string() + " --scene " + f + " </dev/null"},
        {"catalogue", "catalogue --file " + f},
        {"cluster", "assembly recognise " + f},
        {"models", "gestures recognise " + session + " --models " + f},
        {"options", "assembly recognise --layout '(bolt bar3 cube)' --options " + f}};
    const CommandRun r = werkbank(commands.at(GetParam()));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(has(r.err, file.string() + ": " + expected[i])) << r.err;
    EXPECT_FALSE(has(r.err, "json.exception")) << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Parsers, CleanParseMessage,
                         testing::Values("scene", "catalogue", "cluster", "models", "options"));

TEST(CleanParseMessage, InvalidJsonSaysWhereWithoutTheLibrarysTag) {
  const auto dir = scratch("invalid");
  const fs::path file = dir / "scene.json";
  std::ofstream(file) << "{\"table\": [}\n";
  const CommandRun r =
      werkbank("dialog --db " + (dir / "w.db").string() + " --scene " + file.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, file.string() + ": not valid JSON: line 1, column 12: ")) << r.err;
  EXPECT_FALSE(has(r.err, "json.exception")) << r.err;
}

// --- run ------------------------------------------------------------------------------

TEST(Run, WithoutASourceIsAUsageError) {
  const CommandRun r = werkbank("run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(has(r.err, "werkbank run: no source given: name one with --observations FILE"))
      << r.err;
  EXPECT_TRUE(has(r.err, "Run 'werkbank run --help'")) << r.err;
}

TEST(Run, PrintsASummaryForAPersonOnStandardError) {
  const CommandRun r = werkbank("run --observations " + session);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto err = lines_of(r.err);
  ASSERT_EQ(err.size(), 2u) << r.err;
  EXPECT_TRUE(
      std::regex_match(err[0], std::regex(R"(werkbank run: [0-9.]+ s of session, [0-9]+ actions )"
                                          R"(\([0-9]+ new, [0-9]+ pick, .*\).*)")))
      << err[0];
  EXPECT_TRUE(std::regex_match(
      err[1], std::regex(R"(werkbank run: the table: [0-9]+ parts?, [0-9]+ assembl(y|ies); )"
                         R"(left: .* \| right: .*)")))
      << err[1];
  // Standard output stays JSON Lines; with --summary the summary follows them there.
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_TRUE(has(lines_of(r.out).back(), "{\"scene\":"));
  const CommandRun on_out = werkbank("run --summary --observations " + session);
  EXPECT_EQ(on_out.err, "");
  EXPECT_EQ(on_out.out, r.out + r.err);
}

TEST(Run, ANewUsersFirstTryWithAMissingFileExits1) {
  const CommandRun r = werkbank("run --observations no-such-session.jsonl");
  EXPECT_EQ(r.exit_code, 1);
  const CommandRun person = werkbank("run --person no-such-video.mp4");
  EXPECT_EQ(person.exit_code, 1) << person.err;
}

// Ctrl-C in the middle of a run: the events so far and the scene on stdout, the recording's
// scene.json and timings.json, a message, exit 130; what came after is not taken.
TEST(Run, InterruptedItKeepsWhatItMade) {
  // The run may have closed the pipe when the lines after Ctrl-C are written: that write
  // fails, it must not kill the test (SIGPIPE).
  signal(SIGPIPE, SIG_IGN);
  const auto dir = scratch("interrupt");
  const fs::path fifo = dir / "observations.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const fs::path out = dir / "out", err = dir / "err", record = dir / "record";
  const pid_t pid = spawn_werkbank(
      {"run", "--observations", fifo.string(), "--record", record.string()}, out, err);
  ASSERT_GT(pid, 0);
  const auto lines = lines_of(slurp(session));
  ASSERT_GT(lines.size(), 20u);
  std::ofstream feed(fifo);
  const std::size_t half = lines.size() / 2;
  for (std::size_t i = 0; i < half; ++i) feed << lines[i] << "\n";
  feed.flush();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // The lines after Ctrl-C: the run stops before the first of them.
  for (std::size_t i = half; i < lines.size(); ++i) feed << lines[i] << "\n";
  feed.close();
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string printed = slurp(out), said = slurp(err);
  EXPECT_TRUE(has(said, "werkbank run: interrupted (Ctrl-C) at t = ")) << said;
  EXPECT_TRUE(has(lines_of(printed).back(), "{\"scene\":")) << printed;
  EXPECT_TRUE(fs::exists(record / "scene.json"));
  EXPECT_TRUE(fs::exists(record / "timings.json"));
  // Fewer events than the whole session gives.
  const CommandRun whole = werkbank("run --observations " + session);
  EXPECT_LT(lines_of(printed).size(), lines_of(whole.out).size());
  EXPECT_GT(lines_of(printed).size(), 1u);
}

// --- report ---------------------------------------------------------------------------

TEST(Report, ARunWithoutEventsIsReported) {
  const auto dir = scratch("no_events");
  const fs::path text = dir / "hello.jsonl";
  std::ofstream(text) << "{\"t\":1.0,\"stream\":\"text\",\"text\":\"hello\"}\n";
  const CommandRun run =
      werkbank("run --observations " + text.string() + " --record " + (dir / "rec").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(fs::exists(dir / "rec" / "events.jsonl"));
  EXPECT_TRUE(has(run.err, "werkbank run: no events")) << run.err;
  const CommandRun report =
      werkbank("report " + (dir / "rec").string() + " --out " + (dir / "report.html").string());
  EXPECT_EQ(report.exit_code, 0) << report.err;
  EXPECT_TRUE(has(report.out, "the run had no events")) << report.out;
  EXPECT_TRUE(has(slurp(dir / "report.html"), "The run inferred no events"));
  // A folder that is no recording at all is still refused.
  fs::create_directories(dir / "empty");
  const CommandRun none = werkbank("report " + (dir / "empty").string());
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_TRUE(has(none.err, "not a recording of `werkbank run --record`")) << none.err;
}

// A hand holds a partial assembly with a long notation for two seconds of a 60-second run:
// its bar is too short for the label, which is then numbered and written out below, never cut.
TEST(Report, LabelsAreNeverCut) {
  const auto dir = scratch("labels");
  const fs::path rec = dir / "rec";
  fs::create_directories(rec);
  const std::string held = "[red-hexagon-bolt#1 wood-bar5#2]";
  {
    std::ofstream events(rec / "events.jsonl");
    const std::string bolt = R"({"kind":"part","id":"p1","part":"red-hexagon-bolt#1"})";
    const std::string partial = R"({"id":"p1","assembly":")" + held + R"("})";
    events << R"({"t":1.0,"event":"new","id":"p1","part":"red-hexagon-bolt#1","hands":{}})"
           << "\n"
           << R"({"t":2.0,"event":"pick","hand":"left","id":"p1","part":"red-hexagon-bolt#1",)"
           << R"("hands":{"left":)" << bolt << "}}\n"
           << R"({"t":3.0,"event":"put","hand":"left","id":"p1","part":"wood-bar5#2","result":")"
           << held << R"(","hands":{"left":)" << partial << "}}\n"
           << R"({"t":5.0,"event":"place","hand":"left","id":"a1","assembly":")" << held
           << R"(","hands":{}})"
           << "\n";
    std::ofstream observations(rec / "observations.jsonl");
    observations << R"({"t":60.0,"stream":"table","objects":[]})"
                 << "\n";
    std::ofstream(rec / "timings.json")
        << R"({"stages":[{"stage":"symbolic layer","seconds":1.26,"calls":100}]})"
        << "\n";
  }
  const CommandRun r = werkbank("report " + rec.string() + " --out " + (dir / "r.html").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = slurp(dir / "r.html");
  // Every text drawn in a bar is a whole label or a number; never a prefix of the label.
  const std::regex text(R"(<text[^>]*>([^<]*)</text>)");
  int whole_or_numbered = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), text); it != std::sregex_iterator();
       ++it) {
    const std::string shown = (*it)[1];
    if (shown.size() >= 4 && held.rfind(shown, 0) == 0 && shown != held)
      ADD_FAILURE() << "a cut label: " << shown;
    if (shown == held) ++whole_or_numbered;
  }
  EXPECT_TRUE(whole_or_numbered > 0 || has(html, "<li>" + held + "</li>")) << html;
  // The real-time factor says what it is.
  EXPECT_TRUE(has(html, "real-time factor 0.021")) << html;
  EXPECT_TRUE(has(html, "0.021 s of computing per second of session")) << html;
}

// --- serve, demo ----------------------------------------------------------------------

TEST(Serve, SimWithoutModelsSaysRecognitionIsOffOnStandardOutput) {
  const auto dir = scratch("serve");
  const fs::path out = dir / "out", err = dir / "err";
  const std::string command = "exec " + std::string(WERKBANK_BINARY) +
                              " serve --sim --port 0 --speed 0 >" + out.string() + " 2>" +
                              err.string();
  std::vector<std::string> args = {"/bin/sh", "-c", command};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  std::string first;
  for (int i = 0; i < 300 && !has(first = slurp(out), "\n"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(has(first, "activity recognition is off: no --models given")) << first << slurp(err);
}

TEST(Demo, WritesOnlyIntoTheTemporaryFolderItNames) {
  const auto dir = scratch("demo");
  fs::create_directories(dir / "tmp");
  const CommandRun r = werkbank("--version >/dev/null; HOME='" + dir.string() + "' TMPDIR='" +
                                (dir / "tmp").string() + "' " + WERKBANK_BINARY + " demo");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / ".local" / "share" / "werkbank")) << "the default database";
  std::vector<fs::path> made;
  for (const auto& e : fs::directory_iterator(dir / "tmp")) made.push_back(e.path());
  ASSERT_EQ(made.size(), 1u) << "the demo wrote more than its folder into the temporary folder";
  const auto first = lines_of(r.out).front();
  EXPECT_EQ(first, "The demo writes its files into " + made[0].string() +
                       " (remove it when you are done).");
  EXPECT_TRUE(fs::exists(made[0] / "werkbank.db"));
  EXPECT_TRUE(fs::exists(made[0] / "office-areas.svg"));
  // The skin section: a few lines, not one per skin-coloured speck.
  const auto lines = lines_of(r.out);
  std::size_t from = 0, to = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] == "== Skin colour segmentation ==") from = i;
    if (from > 0 && i > from && lines[i].rfind("== ", 0) == 0 && to == lines.size()) to = i;
  }
  ASSERT_GT(from, 0u);
  EXPECT_LE(to - from, 14u) << "the skin section has " << to - from << " lines";
  fs::remove_all(made[0]);
}

}  // namespace
}  // namespace werkbank
