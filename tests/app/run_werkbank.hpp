#pragma once
// Runs the werkbank binary of this build as a user would, for the app's tests.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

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

}  // namespace werkbank::testing_support
