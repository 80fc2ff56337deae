#pragma once
// The table camera's stage (docs/streams.md data flow, thesis p. 36-38, §7.3):
//
//   image ─[TableObjectStage]─> table observation (the per-frame part list the part memory reads)
//
// It wraps perception::ObjectRecogniser behind the uniform Stage interface; overlapping objects
// that the 2.5D mapping (perception/objects/table_assembly.hpp) explains as one assembly are
// one table object, that assembly (`assemblies`). When an assembly
// has just been placed (several new objects at once), `expect_assembly` hands the recogniser
// the parts the hand states say it holds; they enter the voting of the next image only.
//
//   auto stage = TableObjectStage::create({}).value();   // data/objects/baufix/model.yml.gz
//   stage.expect_assembly("(yellow-round-bolt#1 blue-cube#1)");
//   for (auto& table : stage.process(image, t)) session.process(table);
//   stage.expect_from_hands(session.scene().hands);   // §7.3 when several parts appear at once
//
// Task-based recognition (thesis §6.7, p. 130-131; `recognition = task_based`): the integrated
// recogniser's unified context areas (ActionStage::last_areas, person-camera pixels) say where
// the current actions expect objects. `look_in` hands them to the stage before an image; their
// classifier-specific areas (p. 117: one recogniser extracts every label at once) are mapped
// to table-image pixels (person_to_table, then the table camera's calibration), each piece to
// its bounding box widened by `area_margin`, overlapping boxes merged. Only those boxes are
// recognised (ObjectRecogniser::recognise_in); what is kept and why:
//   - an object of the previous frame is kept unless its whole box lies inside a box looked
//     at: outside the areas no action expects a change, and an object only partly inside was
//     not seen whole, so the crop cannot say it is gone;
//   - of the objects found in a box, those touching the box's edge inside the image are
//     dropped: they are cut by the box (a bar half in it would be read as a short bar); the
//     next whole image sees them;
//   - the whole image is recognised on the first image, when there are no areas (no action
//     recognition, or before its first frame), when §7.3 expectations are pending (an
//     assembly was placed), and every `whole_image_every` images: the areas cover only what the
//     actions expect, so a change no action model explains (a part pushed aside, a miss of the
//     action recogniser) would otherwise stay unseen for ever. Areas with no pieces (no action
//     expects an object) look at nothing: the previous frame is kept as it is.
//
//   TableCameraOptions o;  o.recognition = TableRecognition::task_based;
//   stage.look_in(workbench.snapshot().areas);   // the Workbench does this before every image
//
// Change-based recognition (`recognition = changed`): the whole image, but only when it changed
// since the image last recognised (the reference). Both are scaled down 4x (which averages
// sensor noise away) and the image has changed when a pixel's largest channel difference exceeds
// `change_threshold`; otherwise the reference's objects are the table again. The reference is
// renewed only by a recognition, so a slow change (a part nudged a pixel per image, the light
// drifting) adds up until it is seen. (Recognising only the changed boxes lost objects next to
// a change, crops not being seen as the whole image is: docs/results.md, "Real time".)

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/stage.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::pipeline {

// Whole image every frame, task-based (§6.7, above), or task-based's baseline `interval`: the
// whole image every whole_image_every images and nothing in between (as task-based with areas
// that never have a piece), which shows what the areas themselves add; or the whole image only
// when it changed (above).
enum class TableRecognition { whole, task_based, interval, changed };
std::string_view to_string(TableRecognition recognition);
std::optional<TableRecognition> table_recognition_from_string(std::string_view word);

struct TableCameraOptions {
  // The object model; "" = data/objects/baufix/model.yml.gz.
  std::filesystem::path model;
  // Scale of the top-down table camera (table coordinates in mm, sim/table_camera.hpp).
  double mm_per_pixel = 0.8;
  TableRecognition recognition = TableRecognition::whole;
  // §7.2's visual structure: objects whose hulls overlap, explained by the 2.5D mapping as one
  // assembly (perception::table_frame_with_assemblies), are one table object, that assembly;
  // the part memory then sees it placed as a whole and fusion gets it as the visual structure.
  // false = parts only (the table stream before the mapping was in the Workbench).
  bool assemblies = true;
  // Task-based: the whole image every this many images (0 = only on the first image and when
  // there are no areas). Chosen on validation sessions (medium, persons 201-206, seed 1): the
  // largest of 100, 25, 10 whose action precision and recall stay within 0.02 of the whole
  // image's (docs/results.md, "Task-based vs whole image").
  int whole_image_every = 10;
  // Task-based: table-image pixels added around each piece's box (a part whose centre is in an
  // area reaches this far out of it: half a 5-hole bar at 0.8 mm/px).
  int area_margin = 40;
  // Changed: the largest channel difference (grey levels, of the 4x smaller images) above which
  // the image has changed. Well above sensor noise (σ 2-4 grey levels is σ 0.5-1 after the 4x
  // averaging), below what a part taken, put down or moved does to its pixels.
  int change_threshold = 24;
  // Person-camera pixels to table coordinates in mm (3 x 3 homography, row-major), for the
  // areas. Default: the 192 x 144 person camera's table region (x 0-192, y 70-144, where the
  // generated sessions' objects lie, sim/action_scene.hpp) onto the table camera's 512 x 384 mm
  // (x -256..256, y 0..384): x = (u - 96) * 512/192, y = (v - 70) * 384/74.
  std::array<double, 9> person_to_table{512.0 / 192,      0, -256, 0, 384.0 / 74,
                                        -70 * 384.0 / 74, 0, 0,    1};
  Status validate() const;
};

// A person-camera pixel in table coordinates (mm) by `person_to_table`: where the Workbench's
// symbolic layer sees a tracked hand (reasoning::ActionDetector's hand-to-object association).
reasoning::TablePosition person_to_table_position(const TableCameraOptions& options, double u,
                                                  double v);

// The movable pimpl shape of the person camera's stages, on purpose (`duplicates` pairs them): it
// keeps the recogniser and its OpenCV types out of this header.
class TableObjectStage : public Stage<Image, reasoning::Observation> {
 public:
  static Result<TableObjectStage> create(const TableCameraOptions& options);
  TableObjectStage(TableObjectStage&&) noexcept;
  TableObjectStage& operator=(TableObjectStage&&) noexcept;
  ~TableObjectStage() override;
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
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
  // Task-based: the unified context areas for the next image (nullopt: none, the whole image).
  // The Workbench calls this before every table image. Ignored when recognition is whole;
  // `interval` takes every areas frame as one without pieces.
  void look_in(const std::optional<UnifiedAreasFrame>& areas);
  // What the stage looked at so far: images, those recognised whole, the share of the image's
  // pixels recognised (summed: 1 per whole image, the boxes' share per task-based one), and the
  // CPU seconds of process() (this thread's CPU clock).
  struct Looked {
    int images = 0, whole_images = 0;
    double pixel_share = 0, cpu_seconds = 0;
  };
  const Looked& looked() const;
  // The boxes (table-image pixels: x, y, width, height) `areas` opens in an image of
  // width x height under `options` (what look_in + process recognise).
  static std::vector<std::array<int, 4>> boxes_of(const perception::UnifiedAreas& areas,
                                                  const TableCameraOptions& options, int width,
                                                  int height);

 private:
  struct Impl;
  explicit TableObjectStage(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::pipeline
