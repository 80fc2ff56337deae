// Every seed (corpus/<target>/) and every input the fuzzer once broke a parser with
// (regressions/<target>/) through its fuzz target, in every build: a crash, a sanitizer
// report or a broken FUZZ_CHECK fails the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_target.hpp"

namespace werkbank::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_of(const std::string& folder, const std::string& target) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(WERKBANK_FUZZ_DIR) / folder / target;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class FuzzCorpus : public testing::TestWithParam<std::string> {};

TEST_P(FuzzCorpus, EverySeedAndRegressionRunsThroughItsTarget) {
  const auto& name = GetParam();
  const Target target = targets().at(name);
  const auto seeds = inputs_of("corpus", name);
  EXPECT_GE(seeds.size(), 3u) << "tests/fuzz/corpus/" << name << " needs seeds";
  for (const auto& file : seeds) {
    SCOPED_TRACE(file.string());
    target(contents(file));
  }
  for (const auto& file : inputs_of("regressions", name)) {
    SCOPED_TRACE(file.string());
    target(contents(file));
  }
}

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const auto& [name, target] : targets()) names.push_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, testing::ValuesIn(target_names()),
                         [](const auto& info) { return info.param; });

TEST(FuzzTargets, EveryParserHasOne) {
  EXPECT_EQ(target_names(),
            (std::vector<std::string>{"catalogue", "cluster", "db_import", "dialog", "events",
                                      "examples", "labels", "liaison", "notation", "observations",
                                      "plan", "regions", "scene", "skin_files"}));
}

}  // namespace
}  // namespace werkbank::fuzz
