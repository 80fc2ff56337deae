// The table camera's stage (table_camera.hpp).
#include "werkbank/pipeline/table_camera.hpp"

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/object_recogniser.hpp"

namespace werkbank::pipeline {

struct TableObjectStage::Impl {
  perception::ObjectRecogniser recogniser;
  double mm_per_pixel;
  std::vector<perception::Expectation> expected;
  std::vector<perception::Expectation> held;  // what the hands hold (expect_from_hands)
  std::size_t previous = 0;                   // objects recognised in the previous image
  int used_hands = 0;
};

TableObjectStage::TableObjectStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TableObjectStage::TableObjectStage(TableObjectStage&&) noexcept = default;
TableObjectStage& TableObjectStage::operator=(TableObjectStage&&) noexcept = default;
TableObjectStage::~TableObjectStage() = default;

Result<TableObjectStage> TableObjectStage::create(const TableCameraOptions& options) {
  auto recogniser = perception::ObjectRecogniser::load(
      options.model.empty() ? data_file("objects/baufix/model.yml.gz") : options.model);
  if (!recogniser) return recogniser.error();
  return TableObjectStage(std::make_unique<Impl>(
      Impl{std::move(recogniser.value()), options.mm_per_pixel, {}, {}, 0, 0}));
}

StageContract TableObjectStage::contract() const {
  return {"table object recognition", StreamType::image, StreamType::observations};
}

std::vector<reasoning::Observation> TableObjectStage::process(const Image& image, double t) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::table;
  auto found = impl_->recogniser.recognise(image.bgr, impl_->expected);
  // §7.3: several new objects at once (an assembly was put down) while the hands hold parts:
  // those parts are expectations in the voting of this image.
  if (impl_->expected.empty() && !impl_->held.empty() && found.size() >= impl_->previous + 2) {
    found = impl_->recogniser.recognise(image.bgr, impl_->held);
    ++impl_->used_hands;
  }
  impl_->previous = found.size();
  o.table = perception::table_frame(found, t, image.bgr.size(), impl_->mm_per_pixel);
  impl_->expected.clear();
  return {o};
}

void TableObjectStage::expect_from_hands(const reasoning::HandStates& hands) {
  impl_->held.clear();
  for (const auto& hand : hands) {
    if (hand.empty() || hand.notation.empty()) continue;
    // A notation the recogniser's parser refuses (an unknown hand content) gives nothing.
    if (auto parts = perception::expectations_from_assembly(hand.notation))
      impl_->held.insert(impl_->held.end(), parts->begin(), parts->end());
  }
}

int TableObjectStage::images_with_hand_expectations() const { return impl_->used_hands; }

Status TableObjectStage::expect_assembly(const std::string& notation) {
  auto parts = perception::expectations_from_assembly(notation);
  if (!parts) return parts.error();
  impl_->expected = std::move(parts.value());
  return ok_status();
}

}  // namespace werkbank::pipeline
