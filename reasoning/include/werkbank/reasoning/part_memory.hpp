#pragma once
// PartMemory: stable table contents from noisy per-image recognition results (thesis
// p. 42-44, Fig. 2.10/2.11).
//
// Input: one TableFrame per processed table image. Output: the scene changes the action
// detector needs — "X new", "X disappeared" and "several new parts at once" (a placed
// assembly, p. 137) as one cluster event. The three kinds of variation of p. 43 are handled:
//   1. parts briefly occluded (a hand passing): a stored object is reported disappeared only
//      after it has been missing for more than T_skip seconds;
//   2. parts briefly detected (a hand's shade): a new region is reported only after N_rec
//      recognitions; a candidate missing for more than candidate_timeout is forgotten;
//   3. varying labels: the labels of a new region are accumulated over its first N_rec
//      recognitions and the dominant one is taken; afterwards a differing label of the same
//      colour at about the same position is replaced with the stored one.
// Together 1 and 2 are the low-pass filter of p. 43 (in time); the position of a stored
// object is low-pass filtered too (exponential smoothing).
//
//   PartMemory
//   memory(PartMemoryOptions::load_file(data_file("reasoning/part-memory.json")).value()); for
//   (const auto& frame : frames)
//     for (const auto& change : memory.process(frame)) detector.apply(change);

#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::reasoning {

// Defaults are those of data/reasoning/part-memory.json; positions in table units (the
// bundled streams and the generator use millimetres).
// One documented default per field (CONVENTIONS.md 3); `duplicates` pairs such option
// structs across modules by their shape alone.
struct PartMemoryOptions {
  // N_rec (p. 43): recognitions of a new region accumulated before it is reported; the
  // dominant label among them is its label. >= 1.
  int n_rec = 6;
  // T_skip (p. 43), seconds: a stored object missing longer than this is "disappeared". >= 0.
  double t_skip = 1.2;
  // A candidate (not yet N_rec recognitions) missing longer than this, in seconds, is
  // dropped as a spurious detection. >= 0.
  double candidate_timeout = 0.4;
  // A detection this close (table units) to an object of the same colour is that object. > 0.
  double position_tolerance = 25;
  // Weight of a new measurement in the low-pass filtered position, in (0,1].
  double position_smoothing = 0.3;
  // Replace a differing label of a stored object with its stored label (p. 43). When false,
  // a detection matches only an object with the same label.
  bool replace_labels = true;
  // New objects first seen within cluster_window seconds of each other and within
  // cluster_radius of one another (single linkage) are reported together as one cluster.
  double cluster_radius = 90;
  double cluster_window = 0.6;

  // The constraint that is violated, e.g. "part_memory.n_rec must be >= 1, got 0".
  Status validate() const;
  static Result<PartMemoryOptions> parse(std::string_view json_text, std::string_view source);
  static Result<PartMemoryOptions> load_file(const std::filesystem::path& path);
  // No filtering at all: N_rec 1, T_skip 0, candidate timeout 0, no label replacement —
  // every frame-to-frame difference becomes a scene change (the evaluation's baseline).
  static PartMemoryOptions unfiltered();
};

class PartMemory {
 public:
  explicit PartMemory(PartMemoryOptions options = {});

  // Takes one table image's recognition results (frames in time order) and returns the
  // scene changes they cause; the reference is valid until the next call.
  const std::vector<SceneChange>& process(const TableFrame& frame);

  // The stable objects currently stored (with stabilised labels, filtered positions).
  std::vector<StableObject> stable_objects() const;
  const PartMemoryOptions& options() const { return options_; }

  // Counters for reports and tests.
  struct Statistics {
    long frames = 0;
    long detections = 0;
    long replaced_labels = 0;     // differing labels replaced with the stored one
    long dropped_candidates = 0;  // regions seen fewer than N_rec times (spurious)
    long bridged_gaps = 0;        // stored objects that came back within T_skip
  };
  const Statistics& statistics() const { return statistics_; }

 private:
  struct Vote {
    int label = 0;
    int count = 0;
  };
  struct Track {
    int id = 0;
    int colour = 0;
    int label = 0;  // stored (stable) label, or the current dominant one for candidates
    double x = 0, y = 0;
    double first_seen = 0;
    double last_seen = 0;
    double confidence = 1;
    bool stable = false;
    bool missing = false;  // stable, not seen in the last frame
    int recognitions = 0;
    std::vector<Vote> votes;  // candidates only
    bool matched = false;     // scratch, per frame
    int group = -1;           // scratch, clustering
  };

  int intern(std::string_view text);
  int intern_colour(std::string_view text);
  TableObject object_of(const Track& track) const;
  void promote_candidates(double t);

  PartMemoryOptions options_;
  std::vector<Track> tracks_;
  std::unordered_map<std::string, int> label_ids_;
  std::vector<std::string> labels_;      // label id -> "colour-type" or notation
  std::vector<std::string> label_type_;  // label id -> type ("" for assemblies)
  std::vector<std::string> label_assembly_;
  std::unordered_map<std::string, int> colour_ids_;
  std::vector<std::string> colours_;
  std::vector<SceneChange> changes_;
  std::string key_;  // scratch
  int next_track_ = 1;
  Statistics statistics_;
};

}  // namespace werkbank::reasoning
