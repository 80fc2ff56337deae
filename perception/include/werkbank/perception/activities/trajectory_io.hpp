#pragma once
// werkbank's trajectory file: JSON Lines, one example per line,
//   {"label":"circle","subject":"s02","t":[0.0,0.016,…],"hands":{"right":[[x,y],…]}}
// (both "left" and "right" for two-hand examples; extra fields such as "speed" or "split"
// are kept). Importers for the shared $1 logs and the mid-air fingertip set, and the feature
// frames of Eq. 5.2.

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"

namespace werkbank::perception {

struct TrajectoryExample {
  std::string label;
  std::string subject;
  std::map<std::string, std::string> extra;  // e.g. speed, split
  std::vector<double> t;                     // seconds
  std::vector<std::array<double, 2>> right;  // the one hand of one-hand examples
  std::vector<std::array<double, 2>> left;   // empty for one-hand examples
};

std::string to_json_line(const TrajectoryExample& example);
Result<TrajectoryExample> parse_example_line(const std::string& line, const std::string& where);
// Reads a trajectory file; a bad line is an error naming the file and line.
Result<std::vector<TrajectoryExample>> read_examples(const std::filesystem::path& path);
Status write_examples(const std::filesystem::path& path,
                      const std::vector<TrajectoryExample>& examples);

// $1 logs: DIR/<subject>/<speed>/<name><nn>.xml with <Point X= Y= T=(ms)>.
Result<std::vector<TrajectoryExample>> import_dollar1(const std::filesystem::path& dir);
// Mid-air set: DIR/<subject>/<gesture>.csv with "x y z t_ms"; projected to x-y (y up, so the
// image y is -y); extra "split" = train/test from train_gestures.txt / test_gestures.txt.
Result<std::vector<TrajectoryExample>> import_midair(const std::filesystem::path& dir);

// One-hand features (vx, vy) per frame. With resample > 0 the stroke is first resampled to
// `resample` points equidistant along its path and scaled so its bounding box's larger side
// is 100 (speed and size invariance for isolated gestures); else raw frame differences.
std::vector<std::vector<double>> one_hand_features(const std::vector<std::array<double, 2>>& p,
                                                   int resample);

// Eq. 5.2: x_t = (vx_L, vy_L, vx_R, vy_R, d) per frame, velocities as frame differences
// (frame 0 gets zero velocity), d the distance between the hands.
std::vector<std::vector<double>> two_hand_features(const std::vector<std::array<double, 2>>& left,
                                                   const std::vector<std::array<double, 2>>& right);

}  // namespace werkbank::perception
