#pragma once
// `werkbank sim person|table|session` end to end: the generated frames written to a folder,
// and the text the command prints about them (the truth, the files, the commands that run the
// pipeline on a session).
//
//   PersonFolder person{"frames/", "", 7, 1};
//   std::cout << *write_person_folder(person);   // "wrote 400 frames …\ntruth: …\n"

#include <cstdint>
#include <string>

#include "werkbank/sim/table_camera.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::sim {

// A person camera of generated person `person` performing the test sequence.
struct PersonFolder {
  std::string out, screw;  // screw: "Screw L", "Screw R", "Screw LR" or "" (drawn)
  int person = 7;
  std::uint64_t seed = 1;
  // 1: the earlier simulator (skin {110, 140, 200}, discs, minimum-jerk lines); 2: issue 28's
  // (a skin tone of data/skin/skin-tones.json, palm and fingers, white balance, skin-coloured
  // things, via-point movements: PersonCameraOptions::of_person, SimPerson::Motion).
  int world = 1;
};
// Writes frameNNNN.png and hands-truth.jsonl (per frame {"frame", "left": [x, y], "right"})
// to `folder.out`; "wrote N frames … truth: PARENT START-END s; …".
Result<std::string> write_person_folder(const PersonFolder& folder);

// Writes `count` table scenes from index `first` to `out`; "wrote N table images (… level
// LEVEL …) to OUT: …", `level` the difficulty's word.
Result<std::string> write_table_folder(const TableCameraOptions& options, int first, int count,
                                       const std::string& out, const std::string& level);

// One scripted construction session of the plan file `plan` seen by both cameras.
struct SessionFolder {
  std::string plan, out, level = "medium";  // level: the difficulty's word, for the summary
  int person = 301;
  std::uint64_t seed = 1;
};
// Writes the session's folder (write_two_camera_session); "wrote N frames of each camera …",
// the files, the last assembly placed and the commands that train and run the pipeline on it.
Result<std::string> write_session_folder(const SessionFolder& folder,
                                         const TwoCameraSessionOptions& options);

}  // namespace werkbank::sim
