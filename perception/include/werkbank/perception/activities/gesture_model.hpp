#pragma once
// Gesture models for the Condensation recogniser (thesis Ch. 5.3, Eq. 5.1-5.5, 5.11): child
// models M^(µ) (mean trajectory + per-feature deviation), parent models R^(ν) (ordered child
// models with transition probabilities a_ij), and the recogniser's parameters — including the
// values the thesis's extraction lost (window w, α/ρ intervals, σ_φ/σ_α/σ_ρ, σ_min/σ_max),
// which live in the model file (data/gestures/*.json), never in code.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::perception {

// Recogniser parameters. Defaults are the values of data/gestures/construction.json.
struct RecogniserParameters {
  int samples = 3500;      // N (thesis p. 105)
  int window = 10;         // w of Eq. 5.9, frames (lost in print; docs/methods.md)
  double alpha_min = 0.7;  // α interval (lost; Black & Jepson use a similar range)
  double alpha_max = 1.3;
  double rho_min = 0.7;  // ρ interval (lost)
  double rho_max = 1.3;
  double sigma_phi = 0.1;         // σ_φ of the prediction (Fig. 5.4), in model frames
  double sigma_alpha = 0.02;      // σ_α
  double sigma_rho = 0.02;        // σ_ρ
  double reinit_fraction = 0.1;   // M = 0.1 N initialised anew every step (p. 103)
  double end_fraction = 0.9;      // Eq. 5.10: φ > 0.9 φ_max
  double threshold_factor = 0.2;  // Eq. 5.11: D_rec = 0.2 R / S
  int max_violations = 3;         // re-initialise after 3 consecutive α/ρ bound violations
  double sigma_min = 0.8;         // clamp of a trained σ_j (lost in print; docs/methods.md)
  double sigma_max = 20.0;
  std::uint64_t seed = 1;  // the RNG seed: same input, same output

  Status validate() const;
};

// One child model: T frames of m features (Eq. 5.1) and the deviation σ_j of each feature.
struct ChildModel {
  std::string name;
  std::vector<std::vector<double>> mean;  // T x m
  std::vector<double> sigma;              // m
  int examples = 0;                       // how many examples trained it
  int length() const { return static_cast<int>(mean.size()); }
  double phi_max() const { return mean.empty() ? 0.0 : static_cast<double>(mean.size() - 1); }
};

// One parent model: its child models in order and a_ij (Eq. 5.4/5.5).
struct ParentModel {
  std::string name;
  std::vector<int> children;                     // indices into GestureModelSet::children
  std::vector<std::vector<double>> transitions;  // k x k, a_ij; Eq. 5.5 by default
};

// Put/Screw references of the Connect post-processing (p. 106-107).
struct ConnectReference {
  std::string label;         // Put, Screw L, Screw R, Screw LR
  std::vector<double> mean;  // (left amplitude, right amplitude, duration s)
  int examples = 0;
};
struct ConnectClassifierModel {
  std::vector<ConnectReference> references;
  std::vector<double> scale{1.0, 1.0, 1.0};  // per-feature divisor before the distance
  double reject_distance = 0.0;              // larger distance: no Connect (0: never reject)
  bool empty() const { return references.empty(); }
};

struct GestureModelSet {
  std::string name;
  std::vector<std::string> features;  // e.g. vx_L vy_L vx_R vy_R d (Eq. 5.2)
  double frame_rate = 25.0;
  int resample = 0;  // >0: one-hand examples resampled to this many points
  RecogniserParameters parameters;
  std::vector<ChildModel> children;
  std::vector<ParentModel> parents;
  bool from_labels = false;  // "children": "labels": one parent of one child per label
  // With "children": "labels", "clusters": K > 1 divides each label's examples into up to K
  // clusters by k-means on their resampled frames and trains one child model (and one parent
  // of it, named as the label) per cluster: a mixture of mean trajectories for a gesture
  // drawn in more than one way. Clusters of fewer than 2 examples join their nearest.
  int clusters = 1;
  // The trained Put/Screw references (p. 106-107). Which parent triggers them, and their
  // rejection factor, are the domain's (perception/domain.hpp), not the model file's.
  ConnectClassifierModel connect;
  // The model file's "context" section as JSON text ("" when it has none): the context areas
  // and F factors learned with the models from labelled recordings. The action layer writes and
  // applies it (actions/learned_context.hpp, apply_context_section); this layer keeps it as read.
  std::string context;

  int feature_count() const { return static_cast<int>(features.size()); }
  int child_index(const std::string& child_name) const;
  int parent_index(const std::string& parent_name) const;
  // Eq. 5.11: D_rec = factor * R / S, R parents with different final child models, S children.
  double recognition_threshold() const;
  bool trained() const;  // every child has a mean trajectory

  Status validate() const;
  static Result<GestureModelSet> parse(const std::string& json_text, const std::string& where);
  static Result<GestureModelSet> load_file(const std::filesystem::path& path);
  std::string to_json() const;
};

// A labelled, segmented example as feature frames (the label names a child model).
struct FeatureExample {
  std::string label;
  std::string subject;
  std::vector<std::vector<double>> frames;  // n x m
};

// Resamples a trajectory of frames to `length` frames by linear interpolation in time.
std::vector<std::vector<double>> resample_frames(const std::vector<std::vector<double>>& frames,
                                                 int length);

// p. 100: mean trajectory and deviation per child model from labelled examples. The model
// length is the mean example length; σ_j is the root mean over frames of the per-frame
// variance of feature j, clamped to [σ_min, σ_max].
Result<GestureModelSet> train_models(const GestureModelSet& spec,
                                     const std::vector<FeatureExample>& examples);

// A spec with one parent of one child per label (isolated one-hand gestures).
GestureModelSet one_child_per_label_spec(const std::vector<std::string>& labels,
                                         const RecogniserParameters& parameters, int resample);

}  // namespace werkbank::perception
