// The table camera's stage (table_camera.hpp).
#include "werkbank/pipeline/table_camera.hpp"

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/object_recogniser.hpp"

namespace werkbank::pipeline {

struct TableObjectStage::Impl {
  perception::ObjectRecogniser recogniser;
  double mm_per_pixel;
  std::vector<perception::Expectation> expected;
};

TableObjectStage::TableObjectStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TableObjectStage::TableObjectStage(TableObjectStage&&) noexcept = default;
TableObjectStage& TableObjectStage::operator=(TableObjectStage&&) noexcept = default;
TableObjectStage::~TableObjectStage() = default;

Result<TableObjectStage> TableObjectStage::create(const TableCameraOptions& options) {
  auto recogniser = perception::ObjectRecogniser::load(
      options.model.empty() ? data_file("objects/baufix/model.yml.gz") : options.model);
  if (!recogniser) return recogniser.error();
  return TableObjectStage(
      std::make_unique<Impl>(Impl{std::move(recogniser.value()), options.mm_per_pixel, {}}));
}

StageContract TableObjectStage::contract() const {
  return {"table object recognition", StreamType::image, StreamType::observations};
}

std::vector<reasoning::Observation> TableObjectStage::process(const Image& image, double t) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::table;
  o.table = perception::table_frame(impl_->recogniser.recognise(image.bgr, impl_->expected), t,
                                    image.bgr.size(), impl_->mm_per_pixel);
  impl_->expected.clear();
  return {o};
}

Status TableObjectStage::expect_assembly(const std::string& notation) {
  auto parts = perception::expectations_from_assembly(notation);
  if (!parts) return parts.error();
  impl_->expected = std::move(parts.value());
  return ok_status();
}

}  // namespace werkbank::pipeline
