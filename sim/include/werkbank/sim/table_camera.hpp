#pragma once
// The table camera drawn from a generated scene: a top-down 640 x 480 image of a table with
// baufix parts (thesis p. 34-38, Fig. 2.7) drawn to the catalogue's hole counts, colours and
// thread lengths, lying alone, touching, or built into assemblies (a bolt through a bar's
// hole into a cube under it, a cube screwed onto a lying bolt), with ground truth per object
// and the camera's calibration. The input of the object recogniser when no real table camera
// is at hand (`werkbank objects train|detect|eval`):
//
//   werkbank sim table --out /tmp/table --level medium --count 20
//
//   TableCameraOptions o;  o.difficulty = TableDifficulty::hard;
//   TableScene s = render_table_scene(o, 3);   // image, per-pixel part ids, truth, calibration
//
// Difficulty levels (what each adds is listed at `TableDifficulty`): easy, medium, hard.
// Everything is drawn from (seed, index): the same pair gives the same image.

#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::sim {

// easy:   3-6 isolated parts on a plain cloth, even light, sensor noise σ 1.5.
// medium: 5-10 parts, some touching, one in three scenes an assembly; a woven cloth or wood
//         table; light falling off by up to 20 %, white balance ±8 %, soft shadows, noise σ 3,
//         blur σ 0.6, JPEG quality 85.
// hard:   7-12 parts, touching, one or two assemblies (parts hidden under each other), a hand
//         and arm covering parts in half the scenes, light ±30 %, white balance ±15 %, noise
//         σ 5, blur σ 1.0, JPEG quality 60.
enum class TableDifficulty { easy, medium, hard };
std::string_view to_string(TableDifficulty difficulty);
std::optional<TableDifficulty> table_difficulty_from_string(std::string_view word);
// The same for a --level option: the error is "--level must be easy, medium or hard, got 'W'".
Result<TableDifficulty> table_difficulty_option(std::string_view word);

// BGR of a catalogue colour word ("red", "wood", …) under the reference light; grey for an
// unknown word. The table camera's colours, also the person camera's held parts.
cv::Vec3d part_colour_bgr(std::string_view colour);

// Image pixels (u right, v down) to table coordinates in mm (docs/streams.md: x to the person's
// right, y away from the person; the person sits at the image's bottom edge, the origin is
// the middle of that edge). A 3 x 3 homography, row-major.
struct TableCalibration {
  std::array<double, 9> image_to_table{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 2> to_table(double u, double v) const;
};

struct TableCameraOptions {
  int width = 640, height = 480;
  double mm_per_pixel = 0.8;  // the table seen is 512 x 384 mm
  TableDifficulty difficulty = TableDifficulty::medium;
  std::uint64_t seed = 1;  // with the scene index, of everything random
};

// One part in the image (ground truth).
struct TablePartTruth {
  int id = 0;                        // 1, 2, … within the image; the value in TableScene::labels
  std::string type, colour;          // catalogue words: "round-bolt", "red"
  std::vector<cv::Point2f> polygon;  // the whole part's outline, image pixels
  cv::Rect box;                      // the box of its visible pixels
  double visible = 1.0;              // share of its pixels not covered by other parts or a hand
  int assembly = -1;                 // index into TableScene::assemblies, -1 when lying alone
  std::array<double, 2> table_xy{0, 0};  // its centre in table coordinates (mm)
};

struct TableAssemblyTruth {
  std::string notation;    // assembly notation, e.g. "(red-round-bolt#1 wood-bar3#2 blue-cube#3)"
  std::vector<int> parts;  // ids of its parts
};

struct TableScene {
  cv::Mat image;   // CV_8UC3 BGR, after lighting, noise, blur and JPEG
  cv::Mat labels;  // CV_16U, the id of the part seen at each pixel; 0 table, 65535 a hand
  std::vector<TablePartTruth> parts;
  std::vector<TableAssemblyTruth> assemblies;
  TableCalibration calibration;
  bool hand = false;  // a hand and arm are in the image
};

// Scene `index` of the options' level.
TableScene render_table_scene(const TableCameraOptions& options, int index);

// One part to draw where a scene says it lies (render_table_parts).
struct TablePartPlacement {
  std::string type, colour;              // catalogue words; an unknown type is not drawn
  std::array<double, 2> table_xy{0, 0};  // its centre, table coordinates (mm)
  double angle = 0;                      // in the image, radians
  // A bolt standing in the holes of the parts drawn before it, seen from above as its head
  // only (a placed assembly drawn assembled; two_camera_session.hpp).
  bool standing = false;
};

// An arm over the table (table coordinates, mm): from the shoulder, off the table at the
// person's side (y < 0), to the hand; drawn as the hard level's arm (a 56 mm wide arm ending in
// a 88 x 64 mm hand), over the parts, its pixels 65535 in TableScene::labels.
struct TableArm {
  std::array<double, 2> shoulder_xy{0, -60}, hand_xy{0, 0};
  bool operator==(const TableArm&) const = default;
};

// The table camera's image of exactly `parts`, drawn in their order, a later part over an
// earlier one (no random parts, assemblies or hand; the
// level's cloth, light and noise), seeing the table from `origin`: the table point at the
// middle of the image's bottom edge. The truth's ids follow `parts` (1, 2, …; a part outside
// the image has an empty box). For a scene known elsewhere, e.g. `werkbank serve --sim`'s
// table session.
// `arms` are drawn over the parts (a part under one is less visible).
TableScene render_table_parts(const TableCameraOptions& options,
                              const std::vector<TablePartPlacement>& parts,
                              std::array<double, 2> origin = {0, 0},
                              const std::vector<TableArm>& arms = {});

// Writes `count` scenes as DIR/NNNN.png, DIR/NNNN.xml (Pascal VOC: one <object> per part with
// <name>TYPE COLOUR</name>, the visible box, <difficult>1</difficult> when less than a quarter
// of it is visible) and DIR/NNNN.json (the truth: parts with polygons, assemblies,
// calibration). Returns the number of parts written.
Result<int> write_table_scenes(const TableCameraOptions& options, int first, int count,
                               const std::filesystem::path& dir);

// The VOC XML and truth JSON of one scene (what write_table_scenes writes beside NNNN.png).
std::string table_scene_voc_xml(const TableScene& scene, const std::string& image_name);
std::string table_scene_truth_json(const TableScene& scene, const std::string& image_name);

}  // namespace werkbank::sim
