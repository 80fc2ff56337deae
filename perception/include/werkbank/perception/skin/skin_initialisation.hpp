#pragma once
// How a skin segmentation starts, by the word `werkbank skin run --init` takes (thesis
// p. 82-84): "global" (the global skin model), "face" (a face the detector finds; the global
// model as the prior that keeps only faces of skin), "patch:X,Y,W,H" (the pixels of a patch)
// or "wave" (waving hands over several frames: initialise_wave, not here). And the pictures
// `--out` writes: the skin mask tinted over the frame with the regions, and the mask.
//
//   if (auto s = initialise_by_word(segmenter, "patch:10,20,30,30", first, nullptr, global); !s)
//     std::cerr << s.error().message;   // "no skin-like pixels …", or a malformed word

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/face_detector.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace werkbank::perception {

// Initialises `segmenter` on the first frame by `init` (global, face or patch:X,Y,W,H); face
// needs `detector`. Fails with the initialisation's reason or on a word that is none of them
// ("--init must be face, patch:X,Y,W,H, wave or global, got '…'").
Status initialise_by_word(SkinSegmenter& segmenter, const std::string& init, const cv::Mat& first,
                          const FaceDetector* detector, const SkinModel& global);

// The frame with the skin mask tinted magenta, each region's polygon (red for a face, yellow
// otherwise) and centre.
cv::Mat skin_overlay(const cv::Mat& bgr, const SkinFrame& frame);
// Writes dir/NAME-overlay.png (skin_overlay) and dir/NAME-label.png (the mask).
Status write_skin_pictures(const std::filesystem::path& dir, const std::string& name,
                           const cv::Mat& bgr, const SkinFrame& frame);

}  // namespace werkbank::perception
