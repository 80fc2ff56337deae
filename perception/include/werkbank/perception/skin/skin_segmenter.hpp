#pragma once
// Adaptive skin colour segmentation (thesis Fig. 4.4, p. 72-90).
//
//   auto options = SkinOptions::load_file(data_file("skin/options.json"));
//   auto seg = SkinSegmenter::create(*options);
//   seg->initialise_face(first_frame, detector);          // p. 83, initialisation 3
//   for (frame, t : video) {
//     SkinFrame out = seg->process(frame, t);               // regions, label image
//   }
//
// Per frame: r-g chromaticity (Eq. 4.1) and the skin probability (Eq. 4.2, 4.10/4.11)
// through a lookup table over quantised chromaticity, the classification threshold S_class
// (Eq. 4.12), a 5x5 median, connected components and region features (p. 85); then the
// model update (p. 87-89) from update regions (moving regions stretched to twice their
// area, face ellipses), skin-locus filtering (Eq. 4.9), the training threshold S_train
// (Eq. 4.13) and Eq. 4.14/4.15 (unimodal) or online k-means (mixture).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/chromaticity_lut.hpp"
#include "werkbank/perception/skin/face_detector.hpp"
#include "werkbank/perception/skin/skin_locus.hpp"
#include "werkbank/perception/skin/skin_model.hpp"
#include "werkbank/perception/skin/skin_regions.hpp"

namespace werkbank::perception {

// Every option of the segmenter; defaults here are the ones in data/skin/options.json.
struct SkinOptions {
  // Locus file for skin-locus filtering, relative to data/ unless absolute.
  std::string locus_file = "skin/locus-uci.json";
  ModelTrainOptions model;          // kind, M, 98.5 % (Eq. 4.12), S_train, variance clamps
  int median_size = 5;              // p. 85: median of size 5x5 (odd, >= 1; 1 = none)
  int min_region_area = 50;         // smaller connected components are not regions (pixels)
  int min_intensity = 30;           // R+G+B below this is too dark for chromaticity: non-skin
  bool adapt = true;                // update the model every frame (p. 87); false = static
  double update_area_factor = 2.0;  // p. 87: moving regions stretched to twice their area
  double motion_threshold = 1.5;    // centre-of-mass motion (pixels/frame) of a moving region
  int min_training_pixels = 100;    // fewer pixels after filtering: the model stays as it is
  int max_training_pixels = 4000;   // the training set is thinned evenly to at most this
  double face_ellipse_scale = 0.2;  // face ellipse semi-axes = scale * detected box size
  int face_interval = 0;            // run the face detector every N frames (0 = never)
  int roi_margin = -1;              // p. 89: ROI segmentation, bounding boxes enlarged by this
                                    // many pixels; -1 = classify the whole frame
  int wave_difference = 25;         // waving-hand init: |I_t - I_{t-1}| summed over B,G,R
  bool classify_in_locus = true;    // a skin pixel must also lie in the locus (Eq. 4.9)
  double face_skin_share = 0.5;     // a detected face is used when this share of its
                                    // ellipse is skin under the prior model (0 = every face)
  std::string about;

  Status validate() const;
  static Result<SkinOptions> load_file(const std::filesystem::path& path);
  static Result<SkinOptions> from_json_text(const std::string& text, const std::string& where);
};

struct SkinFrame {
  double t = 0.0;
  std::vector<SkinRegion> regions;
  cv::Mat mask;             // CV_8U, 255 = skin after the median
  int training_pixels = 0;  // pixels the model was updated with this frame (0 = no update)
};

class SkinSegmenter {
 public:
  static Result<SkinSegmenter> create(const SkinOptions& options);
  static Result<SkinSegmenter> create(const SkinOptions& options, const SkinLocus& locus);

  // Initialisation (p. 82-84). Each fails when too few skin-like pixels are found.
  // 1. A fixed patch: the pixels of `patch` inside the locus.
  Status initialise_patch(const cv::Mat& bgr, const cv::Rect& patch);
  // 2. Waving hands: frames with motion (difference of consecutive frames > wave_difference)
  //    over a few seconds; the moving pixels inside the locus.
  Status initialise_wave(const std::vector<cv::Mat>& frames);
  // 3. A detected face: the pixels in the face ellipse inside the locus. Also remembers the
  //    face as an update region for the first frame.
  // With a prior (the global model), only faces where at least face_skin_share of the face
  // ellipse is skin under the prior are used: p. 87 looks for faces in skin-coloured regions,
  // which keeps the detector's false faces on background out of the model.
  Status initialise_face(const cv::Mat& bgr, const FaceDetector& detector,
                         const SkinModel* prior = nullptr);
  // The faces where at least face_skin_share of the face ellipse is skin under `prior` (its
  // S_class, and the locus when classify_in_locus); all of them when the share is 0.
  std::vector<cv::Rect> skin_coloured_faces(const cv::Mat& bgr, std::vector<cv::Rect> faces,
                                            const SkinModel& prior) const;
  Status initialise_face(const cv::Mat& bgr, const cv::Rect& face);
  Status initialise_faces(const cv::Mat& bgr, const std::vector<cv::Rect>& faces);
  // 4. A global model fitted offline on labelled pixels (data/skin/global-model.json).
  void initialise_model(const SkinModel& model);
  // 5. The pixels under `region_mask` (!= 0) inside the locus, e.g. the first moving skin
  //    region (moving_skin.hpp); `how` names the source in the model's `about`.
  Status initialise_mask(const cv::Mat& bgr, const cv::Mat& region_mask, const char* how);

  // Segments one frame at time t and (when adapt) updates the model for the next frame.
  // `faces`: face boxes found in this frame by the caller (optional); with face_interval > 0
  // and a detector given to set_face_detector(), the segmenter looks for faces itself.
  SkinFrame process(const cv::Mat& bgr, double t, const std::vector<cv::Rect>& faces = {});

  void set_face_detector(const FaceDetector* detector) { detector_ = detector; }
  const SkinModel& model() const { return model_; }
  const SkinLocus& locus() const { return locus_; }
  const SkinOptions& options() const { return options_; }
  bool initialised() const { return !model_.empty(); }

 private:
  SkinSegmenter(const SkinOptions& options, const SkinLocus& locus);
  Status train_from(const std::vector<Chromaticity>& pixels, const char* how);
  void update(const cv::Mat& bgr, const std::vector<UpdateRegion>& regions, SkinFrame& out);
  void set_model(SkinModel model);

  SkinOptions options_;
  SkinLocus locus_;
  SkinModel model_;
  ChromaticityLut lut_;
  const FaceDetector* detector_ = nullptr;
  std::vector<SkinRegion> previous_;
  std::vector<cv::Rect> faces_;  // last faces seen (kept until a detection replaces them)
  long frame_index_ = 0;
  cv::Mat mask_, region_mask_;
};

}  // namespace werkbank::perception
