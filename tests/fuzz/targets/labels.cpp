// Label files of table images (perception/object_labels.hpp, what `werkbank objects train|eval`
// read): a Pascal VOC annotation and a YOLO txt file of the same bytes. Whatever they accept
// has classes of non-empty words and boxes of a non-negative size.
#include "../fuzz_target.hpp"
#include "werkbank/perception/objects/object_labels.hpp"

using namespace werkbank;

namespace {

bool well_formed(const std::vector<perception::LabelledObject>& objects) {
  for (const auto& o : objects)
    if (o.type.empty() || o.colour.empty() || o.box.width < 0 || o.box.height < 0) return false;
  return true;
}

}  // namespace

WERKBANK_FUZZ_TARGET(labels) {
  if (auto voc = perception::parse_voc_xml(input, "fuzz.xml")) FUZZ_CHECK(well_formed(*voc));
  if (auto voc = perception::parse_voc_xml(input, "fuzz.xml", {"red", "blue"}))
    FUZZ_CHECK(well_formed(*voc));
  const std::vector<std::string> classes{"2x4 red", "red-round-bolt", "cube blue"};
  if (auto yolo = perception::parse_yolo_txt(input, "fuzz.txt", classes, {640, 480}))
    FUZZ_CHECK(well_formed(*yolo));
  if (auto yolo = perception::parse_yolo_txt(input, "fuzz.txt", classes, {4000, 3000}, {"red"}))
    FUZZ_CHECK(well_formed(*yolo));
  FUZZ_CHECK(!perception::parse_object_class(input) ||
             !perception::parse_object_class(input)->type.empty());
}
