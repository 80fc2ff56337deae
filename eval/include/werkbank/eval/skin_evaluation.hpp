#pragma once
// Measuring skin segmentation on labelled data: UCI-format pixel files (B G R label),
// ground-truth masks (Pratheepan); the lighting ramps made from photos are sim/person_camera.hpp's.
//
//   auto pixels = load_uci_pixels(shared_data_directory() / "skin/uci/Skin_NonSkin.txt");
//   auto [train, test] = split_pixels(*pixels, 0.5, 7);
//   PixelRates rates = rate(test, [&](const LabelledPixel& p) { return model_says_skin(p); });

#include <cstdint>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/skin_locus.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace werkbank::eval {

using perception::Chromaticity;

struct LabelledPixel {
  std::uint8_t b = 0, g = 0, r = 0;
  bool skin = false;
  Chromaticity chroma() const { return perception::chromaticity(r, g, b); }
};

// Reads a UCI "Skin Segmentation" file: one `B G R label` row per line (tabs or spaces,
// CRLF allowed), label 1 = skin, 2 = non-skin. A malformed line is an error naming its line.
Result<std::vector<LabelledPixel>> load_uci_pixels(const std::filesystem::path& path);
Result<std::vector<LabelledPixel>> parse_uci_pixels(const std::string& text,
                                                    const std::string& where);

// A fixed random split (seeded): `train_share` of the pixels to the first half.
std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> split_pixels(
    const std::vector<LabelledPixel>& pixels, double train_share, std::uint64_t seed);

// The split without twins: repeated rows (the same B G R and label) are kept once, and each
// colour (B G R) goes wholly to one half, so no test row has an exact twin - nor its colour
// with the other label - in the training half. `train_share` of the distinct rows, in whole
// colours, goes to the first half; the colours' order is a seeded shuffle.
std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> split_distinct_pixels(
    const std::vector<LabelledPixel>& pixels, double train_share, std::uint64_t seed);

struct PixelRates {
  std::size_t skin = 0, non_skin = 0;
  std::size_t true_positives = 0, false_positives = 0;
  double true_positive_rate() const { return skin ? double(true_positives) / skin : 0.0; }
  double false_positive_rate() const { return non_skin ? double(false_positives) / non_skin : 0.0; }
};
PixelRates rate_pixels(const std::vector<LabelledPixel>& pixels,
                       const std::function<bool(const LabelledPixel&)>& says_skin);

// The score threshold that lets at most `fpr` of the non-skin pixels through (scores >= it
// are skin): the operating point "skin found at <= 1 % false positives".
double threshold_at_false_positive_rate(std::vector<double> non_skin_scores, double fpr);

struct MaskScore {
  std::size_t true_positives = 0, false_positives = 0, false_negatives = 0;
  double precision() const;
  double recall() const;
  double f1() const;
};
// Pixel precision / recall / F1 of `predicted` against `truth` (both CV_8U, != 0 is skin;
// truth may be larger than 127 only where marked: values > 127 count as skin).
MaskScore score_mask(const cv::Mat& predicted, const cv::Mat& truth);

// ---------------------------------------------------------------------------------------
// The tables of docs/results.md: `werkbank skin eval` (photos with masks, single or as a lighting
// ramp) and `werkbank skin pixels` (pixel models on a UCI-format file).

inline constexpr std::uint64_t kPixelSplitSeed = 7;  // the fixed train/test split (half/half)
inline constexpr double kPixelTrainShare = 0.5;

// Image files of a folder (.jpg .jpeg .png .bmp .ppm .tif .tiff), sorted by name.
std::vector<std::filesystem::path> image_files(const std::filesystem::path& folder);

// Which photos of a folder an evaluation uses, by their position in name order: the
// validation half (positions 0, 2, 4, ...) chooses options, the test half (1, 3, 5, ...) is
// reported.
enum class PhotoSplit { all, validation, test };
Result<PhotoSplit> parse_photo_split(const std::string& word);
std::string_view to_string(PhotoSplit split);

struct PhotoEvaluationOptions {
  std::filesystem::path images, masks;  // photos; masks of the same base names
  std::string init = "face";            // face (adaptive, face-initialised) or global (static)
  int ramp = 0;                         // frames of a lighting ramp per photo (0 = off)
  int max_images = 0;                   // only the first N photos of the split (0 = all)
  int max_side = 0;                     // photos (and masks) scaled down to this side (0 = as is)
  PhotoSplit split = PhotoSplit::all;
  perception::SkinOptions options;
  perception::SkinModel global;  // the static model, and the fallback without a face
  // The baseline scored in the same run: this model static, its own S_class, the median of
  // `options`, no locus, no adaptation (a single Gaussian fitted on the UCI training half).
  std::optional<perception::SkinModel> baseline;
};

struct RampScores {
  double first = 0, last = 0, min = 1;  // F1 at frame 0, at the last frame, the lowest
  void add(int frame, double f1);
};

struct PhotoRow {
  std::string image;
  MaskScore score;            // single photo
  RampScores ramp;            // lighting ramp
  double fresh_last = 0;      // ramp, init face: F1 of a model face-initialised on the last frame
  bool without_face = false;  // face init found no face: global model
  MaskScore baseline;         // the baseline, when given
  RampScores baseline_ramp;
};

struct PhotoReport {
  std::string init;
  int ramp = 0;
  bool has_baseline = false;
  std::vector<PhotoRow> rows;
  std::vector<std::string> skipped;  // "NAME: no mask in DIR", "NAME: unreadable image"
  int without_face() const;
  double mean_precision() const;
  double mean_recall() const;
  double mean_f1() const;  // single photos; with a ramp: of the last frame
  double mean_f1_first() const;
  double mean_f1_min() const;
  double mean_fresh_last() const;
  // The same for the baseline.
  double baseline_precision() const;
  double baseline_recall() const;
  double baseline_f1() const;
  double baseline_f1_first() const;
  double baseline_f1_min() const;
};

// Segments every photo (a fresh segmenter each) and scores it against its mask. `on_row` is
// called after each photo (row, photos done, photos in all), for progress and streaming.
// Fails when the folder has no images, the face detector cannot be loaded, or no photo has a
// mask.
Result<PhotoReport> evaluate_photos(
    const PhotoEvaluationOptions& options,
    const std::function<void(const PhotoRow&, int, int)>& on_row = {});
// The table's header line, one row, and the summary lines (3 decimals); one JSON object for
// the summary ({"images", "init", "split", "mean": {...}, "baseline": {...}}).
std::string format_photo_header(const std::string& init, int ramp, bool baseline = false);
std::string format_photo_row(const PhotoRow& row, int ramp, bool baseline = false);
std::string format_photo_summary(const PhotoReport& report);
std::string photo_summary_json(const PhotoReport& report, PhotoSplit split);

struct PixelTableOptions {
  std::filesystem::path file;  // UCI-format pixel file
  // A locus file to score; without one the table fits the locus on its own training half
  // (p. 78-80, 95 % of the skin pixels), as it fits the models.
  std::optional<perception::SkinLocus> fitted;
  std::string fitted_name;
  perception::SkinOptions options;              // model training options (M, S_class, clamps)
  std::optional<perception::SkinModel> global;  // the global model file's row, when loaded
};

struct PixelRow {
  std::string model;
  PixelRates rates;
  bool has_operating_point = false;  // TPR at <= 1 % FPR, threshold from the train half
  PixelRates at_operating_point;
};

struct PixelTable {
  std::size_t pixels = 0, train = 0, test = 0;  // distinct rows (split_distinct_pixels)
  std::string file;
  std::vector<PixelRow> rows;
};

// The rows of `werkbank skin pixels`, on the split without twins: the thesis's locus, the
// fitted locus, Gaussian and mixture with S_class and with the fitted locus, and the global
// model file (fitted elsewhere: its row is a clean test only if it was fitted on this split's
// training half).
Result<PixelTable> evaluate_pixel_models(const PixelTableOptions& options);
std::string format_pixel_table(const PixelTable& table);
// One JSON object per row ({"model","tpr","fpr"}), one per line.
std::string pixel_table_json_lines(const PixelTable& table);

// The UCI file split with the fixed seed; fails on an empty file. `random` is the split the
// shipped files were fitted on (`skin fit`, `skin locus --fit`); `distinct` is the split
// without twins that `skin pixels` scores on.
enum class PixelSplit { random, distinct };
Result<std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>>> load_pixel_split(
    const std::filesystem::path& file, PixelSplit kind = PixelSplit::random);
// The chromaticities of the skin pixels.
std::vector<Chromaticity> skin_chromaticities(const std::vector<LabelledPixel>& pixels);

}  // namespace werkbank::eval
