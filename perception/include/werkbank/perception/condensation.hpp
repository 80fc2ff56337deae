#pragma once
// Condensation trajectory recogniser (thesis Ch. 5.3, Eq. 5.6-5.11, Fig. 5.4; after Black &
// Jepson 1998). Samples s = (ν, µ, α, ρ, φ) match parameterised child models to the last w
// observations; parent models chain child models; a parent is recognised when the end
// probability of its last child model (Eq. 5.10) exceeds D_rec (Eq. 5.11).

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "werkbank/perception/gesture_model.hpp"

namespace werkbank::perception {

// Eq. 5.6: s_t = (ν, µ, α, ρ, φ). `stage` is the position of µ within parent ν.
struct Sample {
  int parent = 0;
  int stage = 0;
  int child = 0;  // global child index = parents[parent].children[stage]
  double alpha = 1.0;
  double rho = 1.0;
  double phi = 0.0;
  int violations = 0;  // consecutive α/ρ bound violations
};

// A recognised model: a parent (or a child) whose end probability rose above D_rec.
struct Recognition {
  int frame = 0;
  double t = 0.0;
  bool is_parent = true;
  int index = 0;  // parent or child index
  std::string name;
  double end_probability = 0.0;
  double alpha = 0.0;  // mean parameters of the samples counted in Eq. 5.10
  double rho = 0.0;
  double phi = 0.0;
};

class CondensationRecogniser {
 public:
  explicit CondensationRecogniser(GestureModelSet models);

  // Starts over: no observations, RNG reseeded with `seed`.
  void reset(std::uint64_t seed);
  void reset() { reset(models_.parameters.seed); }

  // One time step (Fig. 5.4: select, predict, update) with observation z (m features).
  // Returns the parents and children recognised at this step.
  std::vector<Recognition> step(std::span<const double> z, double t);

  const GestureModelSet& models() const { return models_; }
  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<double>& weights() const { return weights_; }
  // Eq. 5.10 per parent (of its last child) and per child, after the last step.
  const std::vector<double>& parent_end_probabilities() const { return parent_end_; }
  const std::vector<double>& child_end_probabilities() const { return child_end_; }
  double threshold() const { return threshold_; }
  int frames_seen() const { return frames_; }

  // Initialisation of one sample (p. 102): ν, µ uniform, φ = (1-√y)/√y biased to small
  // values (redrawn when ≥ φ_max), α and ρ uniform in their intervals.
  Sample initial_sample();
  // Fig. 5.4 "predict" for one sample; returns false when the sample must be initialised anew
  // (three consecutive α/ρ violations, or the end of the last child model of its parent).
  bool predict(Sample& s);

  // Eq. 5.8/5.9: log p(z_t | s) over the stored observation window.
  double log_observation_density(const Sample& s) const;

  // Linear interpolation of the model trajectory of `child` at position p, feature j.
  static double interpolate(const ChildModel& child, double p, int j);

 private:
  void update_weights();
  void end_probabilities(std::vector<Recognition>& out, double t);

  GestureModelSet models_;
  std::mt19937_64 rng_;
  std::vector<Sample> samples_;
  std::vector<Sample> scratch_;
  std::vector<double> weights_;
  std::vector<double> log_weights_;
  std::vector<double> history_;  // ring buffer, window x m
  int frames_ = 0;
  double threshold_ = 0.0;
  std::vector<double> log_norm_;     // per child: Σ_j -log(√(2π) σ_j)
  std::vector<double> inv_two_var_;  // per child x m: 1 / (2 σ_j²)
  std::vector<double> parent_end_, child_end_;
  std::vector<bool> parent_above_, child_above_;
  std::vector<bool> child_is_last_;
};

// Runs the recogniser over a whole isolated example and returns the parent with the highest
// end probability seen in the last `tail` frames (classification of segmented gestures), or
// -1 when the example is empty. `best_probability` receives that end probability.
int classify_sequence(CondensationRecogniser& recogniser,
                      const std::vector<std::vector<double>>& frames, int tail,
                      double* best_probability = nullptr);

}  // namespace werkbank::perception
