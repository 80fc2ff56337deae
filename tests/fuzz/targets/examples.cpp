// Trajectory example files (perception/trajectory_io.hpp, data/gestures/*.jsonl), gesture
// model files (gesture_model.hpp), recognition domains (domain.hpp) and labelled example
// streams of the construction domain (action_examples.hpp): an example prints to a line that
// reads back the same; an accepted labelled stream's label lines print and read back to the
// same segments, and every segment holds a hands frame.
#include <sstream>

#include "../fuzz_target.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"

using namespace werkbank::perception;

namespace {

const ActionDomain& construction() {
  static const ActionDomain d =
      *ActionDomain::load(werkbank::data_file("domains/construction/actions.json"));
  return d;
}

void labelled(std::string_view input) {
  std::istringstream in{std::string(input)};
  auto stream = read_labelled_stream(in, "fuzz.jsonl", construction());
  if (!stream) return;
  FUZZ_CHECK(!stream->t.empty());
  std::string printed, hands;
  for (const auto* list : {&stream->children, &stream->parents})
    for (const auto& s : *list) {
      FUZZ_CHECK(s.end > s.start);
      printed += to_label_line(s) + "\n";
    }
  for (size_t f = 0; f < stream->t.size(); ++f) {
    std::ostringstream line;
    line.precision(17);
    line << "{\"t\":" << stream->t[f]
         << ",\"stream\":\"hands\",\"hands\":[{\"hand\":\"left\",\"x\":" << stream->left[f][0]
         << ",\"y\":" << stream->left[f][1] << "},{\"hand\":\"right\",\"x\":" << stream->right[f][0]
         << ",\"y\":" << stream->right[f][1] << "}]}\n";
    hands += line.str();
  }
  std::istringstream again_in{printed + hands};
  auto again = read_labelled_stream(again_in, "printed", construction());
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(again->children.size() == stream->children.size());
  FUZZ_CHECK(again->parents.size() == stream->parents.size());
  static const auto spec = GestureModelSet::load_file(construction().trajectories_file);
  if (spec) (void)action_examples(*stream, construction(), *spec);
}

}  // namespace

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
  labelled(input);
}
