#pragma once
// Runs the werkbank binary of this build as a user would, for the app's tests.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace werkbank::testing_support {

struct CommandRun {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) text.append(buf.data(), n);
    std::fclose(f);
  }
  return text;
}

// Runs `werkbank ARGS` (ARGS is shell-quoted by the caller) and captures stdout and stderr.
inline CommandRun werkbank(const std::string& args) {
  // ctest runs tests in parallel: one pair of files per test.
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : name)
    if (c == '/') c = '_';  // parameterised tests: "Test/case"
  const std::string out_file = ::testing::TempDir() + "werkbank_cli_" + name + ".out";
  const std::string err_file = ::testing::TempDir() + "werkbank_cli_" + name + ".err";
  const std::string command =
      std::string(WERKBANK_BINARY) + " " + args + " >" + out_file + " 2>" + err_file;
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out_file), slurp(err_file)};
}

// Starts `werkbank ARGS…` with stdout and stderr into files (not waiting for it); its pid.
inline pid_t spawn_werkbank(const std::vector<std::string>& args, const std::string& out,
                            const std::string& err) {
  std::vector<std::string> argv_text{WERKBANK_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(failed, 0) << "cannot start " << argv[0];
  return failed ? -1 : pid;
}

// The subcommand names listed under "Subcommands:" in a help text ("  recognise, recognize
// …": the name without its aliases).
inline std::vector<std::string> listed_subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  bool in_list = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_list = true;
    } else if (in_list && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find_first_of(" ,", 2) - 2));
    } else if (in_list && !line.empty() && line[0] != ' ') {
      in_list = false;
    }
  }
  return names;
}

}  // namespace werkbank::testing_support
