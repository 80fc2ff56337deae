#pragma once
// Condensation trajectory recogniser (thesis Ch. 5.3, Eq. 5.6-5.11, Fig. 5.4; after Black &
// Jepson 1998). Samples s = (ν, µ, α, ρ, φ) match parameterised child models to the last w
// observations; parent models chain child models; a parent is recognised when the end
// probability of its last child model (Eq. 5.10) exceeds D_rec (Eq. 5.11).
//
// With a SymbolicContext (thesis Ch. 6.2-6.4) the same engine recognises actions: samples
// carry symbolic data Ψ (Eq. 6.3), new samples start only in child models whose precondition
// holds (the select step, p. 99), a finished child model applies its effect to the sample's
// hand contents (Eq. 6.16), and the weight is π ∝ p(z|s) · p_symb (Eq. 6.4/6.5). Without one
// it is exactly the Ch. 5 recogniser.

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "werkbank/perception/activities/gesture_model.hpp"

namespace werkbank::perception {

// Eq. 6.3/6.16: the symbolic sample data Ψ = (ID, HC). The engine only carries it; a
// SymbolicContext gives it meaning. Ids are the context's interned object ids, 0 = none
// (Algorithm 1's Ψ_ID = 0: not yet bound).
struct SymbolicSampleData {
  int object = 0;    // ID: the context object bound to this sample's model
  int contents = 0;  // HC: the context's hand-contents code
  int held = 0;      // the object the hand holds (when HC says it holds one)
};

// Eq. 5.6: s_t = (ν, µ, α, ρ, φ); Eq. 6.3 adds Ψ. `stage` is the position of µ within ν.
struct Sample {
  int parent = 0;
  int stage = 0;
  int child = 0;  // global child index = parents[parent].children[stage]
  double alpha = 1.0;
  double rho = 1.0;
  double phi = 0.0;
  int violations = 0;  // consecutive α/ρ bound violations
  SymbolicSampleData psi;
};

// The application-dependent part of integrated action recognition (Eq. 6.10-6.12). The engine
// calls it from its select, predict and update steps; the construction domain's
// implementation is perception/action_recogniser.hpp.
class SymbolicContext {
 public:
  virtual ~SymbolicContext() = default;
  // Select, initialisation (p. 99): whether a new sample may start in `child` in the current
  // situation (the precondition against the global hand contents).
  virtual bool may_start(int child) const = 0;
  // Fills Ψ of a new sample of `s.child` from the current situation.
  virtual void initialise(Sample& s) const = 0;
  // Predict, end of child model `finished` (Eq. 6.16): applies its effect to s.psi; returns
  // whether the precondition of the next child model s.child holds (false: initialise anew).
  virtual bool transition(Sample& s, int finished) const = 0;
  // Update: Eq. 6.11 (Ψ_t = f(Θ_t, ν, C(µ), Ψ_{t-1})) and Eq. 6.12 (the returned p_symb).
  virtual double factor(Sample& s) = 0;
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

  // Integrated recognition with symbolic context (nullptr: the context-free Ch. 5 engine).
  // The context must outlive the recogniser's steps.
  void set_context(SymbolicContext* context) { context_ = context; }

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
  // log p(z_t | s) of samples [0, done) into log_weights_, four at a time with AVX2 (the same
  // values as log_observation_density, bit for bit); done = 0 without AVX2.
  void log_densities_avx2(size_t n, size_t& done);
  void end_probabilities(std::vector<Recognition>& out, double t);

  GestureModelSet models_;
  SymbolicContext* context_ = nullptr;
  std::vector<int> startable_;  // children a new sample may start in (all without context)
  std::mt19937_64 rng_;
  std::vector<Sample> samples_;
  std::vector<Sample> scratch_;
  std::vector<double> weights_;
  std::vector<double> log_weights_;
  std::vector<double> history_;             // ring buffer, window x m
  std::vector<const double*> window_rows_;  // the window's rows of history_, newest first
  int frames_ = 0;
  double threshold_ = 0.0;
  std::vector<double> log_norm_;     // per child: Σ_j -log(√(2π) σ_j)
  std::vector<double> inv_two_var_;  // per child x m: 1 / (2 σ_j²)
  std::vector<double> flat_means_;   // every child's mean rows in order (empty: rows not m long)
  std::vector<std::int64_t> mean_row0_;  // per child: index of its first row in flat_means_
  std::vector<double> parent_end_, child_end_;
  std::vector<bool> parent_above_, child_above_;
  std::vector<bool> child_is_last_;
  std::vector<std::vector<bool>> terminal_;  // per parent and stage: no transition out
};

// Runs the recogniser over a whole isolated example and returns the parent with the highest
// end probability seen in the last `tail` frames (classification of segmented gestures), or
// -1 when the example is empty. `best_probability` receives that end probability.
int classify_sequence(CondensationRecogniser& recogniser,
                      const std::vector<std::vector<double>>& frames, int tail,
                      double* best_probability = nullptr);

}  // namespace werkbank::perception
