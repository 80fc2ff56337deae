// The regions stream (perception/regions_io.hpp, what `werkbank track` reads), line by line
// through core's reader: a frame prints to a line that reads back to the same line.
#include <sstream>

#include "../fuzz_target.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"

using namespace werkbank;

WERKBANK_FUZZ_TARGET(regions) {
  std::istringstream in{std::string(input)};
  core::JsonLinesReader reader(in, "fuzz.jsonl");
  std::string line;
  while (reader.next(line)) {
    auto parsed = perception::parse_regions_line(line);
    if (!parsed) {
      reader.report(parsed.error().message);
      continue;
    }
    if (!*parsed) continue;
    const std::string printed = perception::to_json_line(**parsed);
    auto again = perception::parse_regions_line(printed);
    FUZZ_CHECK(again.ok() && again->has_value());
    FUZZ_CHECK(perception::to_json_line(**again) == printed);
  }
}
