// Trajectory example files (perception/trajectory_io.hpp, data/gestures/*.jsonl), gesture
// model files (gesture_model.hpp) and recognition domains (domain.hpp): an example prints
// to a line that reads back the same.
#include <sstream>

#include "../fuzz_target.hpp"
#include "werkbank/perception/domain.hpp"
#include "werkbank/perception/gesture_model.hpp"
#include "werkbank/perception/trajectory_io.hpp"

using namespace werkbank::perception;

WERKBANK_FUZZ_TARGET(examples) {
  std::istringstream in{std::string(input)};
  for (std::string line; std::getline(in, line);) {
    auto example = parse_example_line(line, "fuzz.jsonl:1");
    if (!example) continue;
    const std::string printed = to_json_line(*example);
    auto again = parse_example_line(printed, "printed");
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(to_json_line(*again) == printed);
  }
  const std::string text(input);
  (void)GestureModelSet::parse(text, "fuzz.json");
  (void)Domain::parse(text, "domain.json", "/nonexistent");
}
