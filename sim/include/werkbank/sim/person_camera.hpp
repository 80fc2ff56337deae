#pragma once
// A person camera drawn from a generated construction sequence (activity_generator.hpp): the
// two hands and the face as shaded skin-coloured discs/ellipses on a non-skin background,
// moving along the sequence's hand and face trajectories, in the thesis's 192 x 144 image at
// 25 Hz. The input of the whole person-camera chain when no real video is at hand:
//
//   werkbank sim person --out /tmp/person && werkbank skin run /tmp/person --init global --jsonl
//
//   const auto seq = generate_construction_sequence(SimPerson::random(7, 1), 1);
//   cv::Mat frame = render_person_frame(seq, 40, {});   // CV_8UC3, BGR
//
// Also the lighting ramp made from photos for the skin evaluation (docs/results.md, "Skin colour
// segmentation").

#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::sim {

// What a real person camera sees besides the skin of hands and face (issue 15): forearms
// (skin from the wrist to the sleeve), a textured and shaded skin, a face with hair, eyes and
// mouth, clothing, a cluttered shelf behind the person, a wooden table with grain in front,
// the parts held in the hands drawn over them, and a slow lighting drift. Off by default:
// `werkbank sim person` and the chain tests keep the plain discs.
struct PersonSceneLook {
  bool enabled = false;
  cv::Scalar wood{165, 170, 175};    // table colour, B, G, R (a pale grey ash)
  double wood_grain = 0.08;          // relative brightness change of the grain stripes
  cv::Scalar wall{175, 180, 170};    // the room behind the person
  int clutter = 10;                  // objects on the shelf behind the person
  cv::Scalar clothing{140, 80, 40};  // shirt and sleeves
  double sleeve = 0.7;               // share of the forearm (from the elbow) under the sleeve
  double forearm_width = 8;          // pixels at 192 x 144
  double skin_texture = 0.06;        // relative brightness change of the skin pattern
  double lighting_drift = 0.06;      // amplitude of the brightness drift (period 20 s)
  std::uint64_t seed = 1;            // of the clutter, the clothing colour and the drift phase

  // The look of a level (the table camera's words, table_camera.hpp):
  //   easy:   a blue-grey table, little clutter, long sleeves, drift 3 %;
  //   medium: a grey-blue stained table, clutter, three-quarter sleeves, drift 6 %;
  //   hard:   a skin-coloured beech table, much clutter (some skin-coloured), short sleeves,
  //           drift 12 %.
  static PersonSceneLook at(std::string_view level, std::uint64_t seed);
};

// One skin tone of real skin pixels (data/skin/skin-tones.json, derived from the UCI skin rows
// by scripts/derive-skin-tones.py): a cluster centre, its per-channel spread and its share of
// the pixels, B, G, R.
struct SkinTone {
  cv::Scalar bgr;
  cv::Scalar sigma;
  double share = 0;
};
// Reads the table (default data/skin/skin-tones.json); an error names the file and what is wrong.
Result<std::vector<SkinTone>> load_skin_tones(const std::filesystem::path& path = {});

// The hands' shape in the image.
enum class HandShape {
  disc,          // a shaded disc of hand_radius (the earlier simulator)
  palm_fingers,  // a palm and four fingers and a thumb that turn with the hand (issue 28)
};

struct PersonCameraOptions {
  int width = 192, height = 144;  // must hold the sequence's positions (192 x 144)
  double hand_radius = 9.0;       // pixels, as render_regions()
  double face_radius_x = 11.0;    // face ellipse semi-axes, pixels
  double face_radius_y = 14.0;
  cv::Scalar skin{110, 140, 200};       // B, G, R at the brightest point
  cv::Scalar background{150, 125, 95};  // a blue-grey table and wall: outside the skin locus
  double shading = 0.3;                 // brightness falls by this share toward a disc's rim
  double noise = 2.0;                   // σ of the per-pixel camera noise, grey levels
  std::uint64_t seed = 1;               // of the noise
  PersonSceneLook look;                 // off: the plain discs
  // Issue 28's person camera (all off by default: the earlier simulator's images).
  HandShape hand_shape = HandShape::disc;
  // σ of the skin's per-pixel variation, grey levels per channel (fixed in the image, like
  // the blotches of a skin; 0: none).
  cv::Scalar skin_variation{0, 0, 0};
  // The session's light: every pixel's channels multiplied by these gains (a colour
  // temperature other than the camera's white balance; 1, 1, 1: none).
  cv::Scalar white_balance{1, 1, 1};
  // Skin-coloured things (boxes, a wooden tool, a cardboard tube) at the image's left and right
  // sides, one of each colour, B, G, R; placed from `seed`.
  std::vector<cv::Scalar> skin_things;

  // The person camera of issue 28's world for `person` in session `seed`: a skin tone drawn
  // from `tones` by their shares plus half its spread (so two persons of the same cluster
  // still differ), per-pixel variation of half the cluster's spread, a white balance of
  // warm tungsten to cool daylight (gains B 0.8-1.15, G 0.95-1.03, R 0.9-1.1, drawn together),
  // 2-4 skin-coloured things of other tones, palm-and-finger hands. `tones` empty: the
  // earlier skin {110, 140, 200}.
  static PersonCameraOptions of_person(const std::vector<SkinTone>& tones, int person,
                                       std::uint64_t seed);
};

// What each hand holds in a frame, as the catalogue colours of its parts (left, right): drawn
// over the hand as small parts when the look is enabled.
using HeldColours = std::array<std::vector<std::string>, 2>;

// Frame `f` of the sequence (0 <= f < sequence.frames()), CV_8UC3 BGR.
// With the look enabled the image may be larger than 192 x 144 (640 x 480): positions scale.
cv::Mat render_person_frame(const ActivitySequence& sequence, int f,
                            const PersonCameraOptions& options, const HeldColours& held = {});

// Writes every frame as DIR/frameNNNN.png (created when missing); returns the frame count.
Result<int> write_person_frames(const ActivitySequence& sequence,
                                const PersonCameraOptions& options,
                                const std::filesystem::path& dir);

// One frame of a lighting ramp (docs/results.md, "Skin colour segmentation"): the colour
// temperature moves from the photo's own towards warm tungsten light and the brightness falls,
// linearly in s in [0,1]: gains B = 1 - 0.5 s, G = 1 - 0.25 s, R = 1; brightness 1 - 0.45 s.
cv::Mat lighting_ramp_frame(const cv::Mat& bgr, double s);

}  // namespace werkbank::sim
