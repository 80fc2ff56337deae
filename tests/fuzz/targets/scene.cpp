// Scene files (reasoning/scene_io.hpp, `werkbank dialog --scene`): a scene prints to JSON
// that reads back to the same scene.
#include "../fuzz_target.hpp"
#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/reasoning/scene_state.hpp"

using namespace werkbank::reasoning;

WERKBANK_FUZZ_TARGET(scene) {
  auto scene = parse_scene(input, "fuzz.json");
  if (!scene) return;
  const std::string printed = to_json(*scene);
  auto again = parse_scene(printed, "printed");
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(to_json(*again) == printed);
}
