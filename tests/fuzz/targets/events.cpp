// Action event lines (reasoning/events.hpp) and observed-action lines (scene_io.hpp), as the
// dialog and `werkbank replay` read them: an event prints to a line that reads back the same.
#include "werkbank/reasoning/events.hpp"
#include "../fuzz_target.hpp"
#include "werkbank/reasoning/scene_io.hpp"

using namespace werkbank::reasoning;

WERKBANK_FUZZ_TARGET(events) {
  if (auto event = parse_action_event(input)) {
    const std::string line = to_json_line(*event);
    auto again = parse_action_event(line);
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(to_json_line(*again) == line);
  }
  (void)parse_observed_action(input);
}
