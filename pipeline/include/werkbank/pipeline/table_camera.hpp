#pragma once
// The table camera's stage (DESIGN.md data flow, thesis p. 36-38, §7.3):
//
//   image ─[TableObjectStage]─> table observation (the per-frame part list the part memory reads)
//
// It wraps perception::ObjectRecogniser behind the uniform Stage interface. When an assembly
// has just been placed (several new objects at once), `expect_assembly` hands the recogniser
// the parts the hand states say it holds; they enter the voting of the next image only.
//
//   auto stage = TableObjectStage::create({}).value();   // data/objects/baufix/model.yml.gz
//   stage.expect_assembly("(yellow-round-bolt#1 blue-cube#1)");
//   for (auto& table : stage.process(image, t)) session.process(table);
//   stage.expect_from_hands(session.scene().hands);   // §7.3 when several parts appear at once

#include <filesystem>
#include <memory>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/stage.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::pipeline {

struct TableCameraOptions {
  // The object model; "" = data/objects/baufix/model.yml.gz.
  std::filesystem::path model;
  // Scale of the top-down table camera (table coordinates in mm, sim/table_camera.hpp).
  double mm_per_pixel = 0.8;
};

// The movable pimpl shape of the person camera's stages, on purpose (`duplicates` pairs them): it
// keeps the recogniser and its OpenCV types out of this header.
class TableObjectStage : public Stage<Image, reasoning::Observation> {
 public:
  static Result<TableObjectStage> create(const TableCameraOptions& options);
  TableObjectStage(TableObjectStage&&) noexcept;
  TableObjectStage& operator=(TableObjectStage&&) noexcept;
  ~TableObjectStage() override;
  StageContract contract() const override;
  // One `table` observation per image.
  std::vector<reasoning::Observation> process(const Image& image, double t) override;
  // §7.3: the parts of an assembly just placed, for the next image. Fails on a broken notation.
  Status expect_assembly(const std::string& notation);
  // §7.3 from the two-hand model: what the hands hold now. When an image shows at least two
  // objects more than the one before (several new objects at once: an assembly was put
  // down), it is recognised again with the held parts as expectations, and that result
  // counts. The Workbench calls this before every table image.
  void expect_from_hands(const reasoning::HandStates& hands);
  // How many images were recognised with the hands' expectations.
  int images_with_hand_expectations() const;

 private:
  struct Impl;
  explicit TableObjectStage(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::pipeline
