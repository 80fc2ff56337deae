// Condensation trajectory recogniser (thesis Eq. 5.6-5.11, Fig. 5.4).
#include "werkbank/perception/condensation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace werkbank::perception {

CondensationRecogniser::CondensationRecogniser(GestureModelSet models)
    : models_(std::move(models)) {
  assert(models_.trained() && "CondensationRecogniser needs trained child models");
  const size_t m = models_.features.size();
  const size_t nc = models_.children.size();
  log_norm_.assign(nc, 0.0);
  inv_two_var_.assign(nc * m, 0.0);
  for (size_t c = 0; c < nc; ++c)
    for (size_t j = 0; j < m; ++j) {
      const double s = models_.children[c].sigma[j];
      // Eq. 5.9: the factor 1 / (√(2π) σ_j), one per feature (Eq. 5.8: product over j).
      log_norm_[c] -= std::log(std::sqrt(2.0 * std::numbers::pi) * s);
      inv_two_var_[c * m + j] = 1.0 / (2.0 * s * s);
    }
  child_is_last_.assign(nc, false);
  for (const auto& p : models_.parents) child_is_last_[p.children.back()] = true;
  // A stage with no transition out ends its parent (the last child under Eq. 5.5; both ends
  // of a branching parent, p. 114).
  terminal_.clear();
  for (const auto& p : models_.parents) {
    std::vector<bool> t;
    for (const auto& row : p.transitions) {
      double total = 0;
      for (double a : row) total += a;
      t.push_back(total <= 0);
    }
    terminal_.push_back(std::move(t));
  }
  threshold_ = models_.recognition_threshold();
  reset(models_.parameters.seed);
}

void CondensationRecogniser::reset(std::uint64_t seed) {
  rng_.seed(seed);
  samples_.clear();
  weights_.clear();
  history_.assign(static_cast<size_t>(models_.parameters.window) * models_.features.size(), 0.0);
  window_rows_.clear();
  frames_ = 0;
  parent_end_.assign(models_.parents.size(), 0.0);
  child_end_.assign(models_.children.size(), 0.0);
  parent_above_.assign(models_.parents.size(), false);
  child_above_.assign(models_.children.size(), false);
}

Sample CondensationRecogniser::initial_sample() {
  const auto& p = models_.parameters;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Sample s;
  // ν uniform over the parents, µ uniform over the children (p. 102). A child belongs to
  // one or more parents; we draw µ uniformly and then ν uniformly among its parents. With
  // symbolic context µ is uniform over the children whose precondition holds (p. 99).
  const int nc = static_cast<int>(models_.children.size());
  if (context_ && !startable_.empty()) {
    s.child = startable_[std::uniform_int_distribution<size_t>(0, startable_.size() - 1)(rng_)];
  } else {
    s.child = std::uniform_int_distribution<int>(0, nc - 1)(rng_);
  }
  int count = 0;
  for (const auto& par : models_.parents)
    for (int c : par.children) count += (c == s.child);
  int pick = count > 0 ? std::uniform_int_distribution<int>(0, count - 1)(rng_) : 0;
  for (size_t v = 0; v < models_.parents.size(); ++v) {
    const auto& ch = models_.parents[v].children;
    for (size_t k = 0; k < ch.size(); ++k)
      if (ch[k] == s.child && pick-- == 0) {
        s.parent = static_cast<int>(v);
        s.stage = static_cast<int>(k);
      }
  }
  // φ = (1 - √y) / √y, y ~ U[0, 1]: biased towards small values; redrawn when >= φ_max.
  const double phi_max = models_.children[s.child].phi_max();
  for (int tries = 0;; ++tries) {
    const double y = std::max(unit(rng_), 1e-12);
    s.phi = (1.0 - std::sqrt(y)) / std::sqrt(y);
    if (s.phi < phi_max || tries > 100) break;
  }
  s.phi = std::min(s.phi, phi_max);
  s.alpha = std::uniform_real_distribution<double>(p.alpha_min, p.alpha_max)(rng_);
  s.rho = std::uniform_real_distribution<double>(p.rho_min, p.rho_max)(rng_);
  s.violations = 0;
  if (context_) context_->initialise(s);
  return s;
}

bool CondensationRecogniser::predict(Sample& s) {
  const auto& p = models_.parameters;
  std::normal_distribution<double> normal(0.0, 1.0);
  // α_t = α_{t-1} + N(σ_α), ρ_t = ρ_{t-1} + N(σ_ρ), limited to their intervals; a sample
  // whose new α or ρ falls outside its interval max_violations (3) consecutive times is
  // initialised anew. A violating value is clamped to the interval's bound.
  const double a = s.alpha + p.sigma_alpha * normal(rng_);
  const double r = s.rho + p.sigma_rho * normal(rng_);
  const bool violated = a < p.alpha_min || a > p.alpha_max || r < p.rho_min || r > p.rho_max;
  s.alpha = std::clamp(a, p.alpha_min, p.alpha_max);
  s.rho = std::clamp(r, p.rho_min, p.rho_max);
  if (violated) {
    if (++s.violations >= p.max_violations) return false;
  } else {
    s.violations = 0;
  }
  // φ_t = φ_{t-1} + ρ_t + N(σ_φ)
  s.phi = std::max(0.0, s.phi + s.rho + p.sigma_phi * normal(rng_));
  double phi_max = models_.children[s.child].phi_max();
  if (s.phi >= phi_max) {
    // End of the child model: the next child by a_ij (Eq. 5.4/5.5), or a new sample when
    // µ is the last child model of ν.
    const auto& parent = models_.parents[s.parent];
    const auto& row = parent.transitions[s.stage];
    double total = 0;
    for (double x : row) total += x;
    if (total <= 0) return false;
    double u = std::uniform_real_distribution<double>(0.0, total)(rng_);
    int next = static_cast<int>(row.size()) - 1;
    for (size_t j = 0; j < row.size(); ++j) {
      if (u < row[j]) {
        next = static_cast<int>(j);
        break;
      }
      u -= row[j];
    }
    s.phi -= phi_max;
    const int finished = s.child;
    s.stage = next;
    s.child = parent.children[next];
    s.phi = std::min(s.phi, models_.children[s.child].phi_max());
    // Eq. 6.16: the finished child's effect on this sample's hand contents; the next child
    // is kept only when its precondition holds.
    if (context_ && !context_->transition(s, finished)) return false;
  }
  return true;
}

double CondensationRecogniser::interpolate(const ChildModel& child, double p, int j) {
  const int last = child.length() - 1;
  if (p <= 0) return child.mean[0][j];
  if (p >= last) return child.mean[last][j];
  const int a = static_cast<int>(p);
  const double f = p - a;
  return (1 - f) * child.mean[a][j] + f * child.mean[a + 1][j];
}

namespace {
// Σ_u Σ_j (z_(t-u),j - α m_(φ-ρu),j)² / (2 σ_j²) of Eq. 5.9 over the window terms with
// φ - ρu >= 0, and their number. M > 0 is the feature count known at compile time (the
// construction domain's 5 two-hand and 2 one-hand features: the inner loop unrolled), M = 0
// any count m; the additions run in the same order either way (the same result to the bit).
template <int M>
double window_sum(const Sample& s, const ChildModel& child, const double* inv,
                  const std::vector<const double*>& rows, int n_avail, int m, int& used) {
  if constexpr (M > 0) m = M;
  const int last = child.length() - 1;
  double sum = 0;
  used = 0;
  for (int u = 0; u < n_avail; ++u) {
    const double pos = s.phi - s.rho * u;
    if (pos < 0) break;
    const double* z = rows[static_cast<size_t>(u)];
    int a = static_cast<int>(pos);
    double f = pos - a;
    if (a >= last) {
      a = last;
      f = 0;
    }
    const double* m0 = child.mean[static_cast<size_t>(a)].data();
    const double* m1 = child.mean[static_cast<size_t>(std::min(a + 1, last))].data();
    for (int j = 0; j < m; ++j) {
      const double model = (1 - f) * m0[j] + f * m1[j];
      const double d = z[j] - s.alpha * model;
      sum += d * d * inv[j];
    }
    ++used;
  }
  return sum;
}
}  // namespace

double CondensationRecogniser::log_observation_density(const Sample& s) const {
  // Eq. 5.9: p(z_t,j | s) = 1/(√(2π) σ_j) exp(-Σ_{u=0}^{w-1} (z_(t-u),j - α m_(φ-ρu),j)²
  //                                            / (2 σ_j² (w-1)))
  // and Eq. 5.8: the product over the m features. Window terms before the start of the
  // observations or of the model (φ - ρu < 0) are left out, and (w-1) becomes (n-1) for the
  // n terms used (at least 1), so that a full window is exactly Eq. 5.9.
  const int m = models_.feature_count();
  const int w = models_.parameters.window;
  const ChildModel& child = models_.children[s.child];
  const double* inv = &inv_two_var_[static_cast<size_t>(s.child) * m];
  const int n_avail = std::min({w, frames_, static_cast<int>(window_rows_.size())});
  int used = 0;
  const double sum = m == 5   ? window_sum<5>(s, child, inv, window_rows_, n_avail, m, used)
                     : m == 2 ? window_sum<2>(s, child, inv, window_rows_, n_avail, m, used)
                              : window_sum<0>(s, child, inv, window_rows_, n_avail, m, used);
  const double denom = std::max(used - 1, 1);
  return log_norm_[s.child] - sum / denom;
}

void CondensationRecogniser::update_weights() {
  const size_t n = samples_.size();
  log_weights_.resize(n);
  weights_.resize(n);
  double best = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    log_weights_[i] = log_observation_density(samples_[i]);
    // Eq. 6.4/6.5: π_t ∝ p(z_t | s_t) · p_symb(Θ_t | s_t).
    if (context_) log_weights_[i] += std::log(context_->factor(samples_[i]));
    best = std::max(best, log_weights_[i]);
  }
  // Eq. 5.8: π_t ∝ p(z_t | s_t), normalised to sum 1.
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    weights_[i] = std::exp(log_weights_[i] - best);
    total += weights_[i];
  }
  for (auto& w : weights_) w /= total;
}

void CondensationRecogniser::end_probabilities(std::vector<Recognition>& out, double t) {
  // Eq. 5.10: P_end,t(µ_k) = Σ_i π_i over the samples of µ_k with φ > 0.9 φ_max.
  const double frac = models_.parameters.end_fraction;
  std::fill(child_end_.begin(), child_end_.end(), 0.0);
  const size_t nc = models_.children.size();
  std::vector<double> sa(nc, 0.0), sr(nc, 0.0), sp(nc, 0.0);
  // A parent's end probability: Eq. 5.10 over its own samples in a terminal stage (for a
  // chain whose last child is in no other parent this is P_end of that child).
  const size_t np = models_.parents.size();
  std::vector<double> pe_sum(np, 0.0), pa(np, 0.0), pr(np, 0.0), pp(np, 0.0);
  for (size_t i = 0; i < samples_.size(); ++i) {
    const Sample& s = samples_[i];
    if (s.phi > frac * models_.children[s.child].phi_max()) {
      child_end_[s.child] += weights_[i];
      sa[s.child] += weights_[i] * s.alpha;
      sr[s.child] += weights_[i] * s.rho;
      sp[s.child] += weights_[i] * s.phi;
      if (terminal_[s.parent][s.stage]) {
        pe_sum[s.parent] += weights_[i];
        pa[s.parent] += weights_[i] * s.alpha;
        pr[s.parent] += weights_[i] * s.rho;
        pp[s.parent] += weights_[i] * s.phi;
      }
    }
  }
  auto report = [&](bool is_parent, int index, int child, const std::string& name, double pe) {
    Recognition r;
    r.frame = frames_ - 1;
    r.t = t;
    r.is_parent = is_parent;
    r.index = index;
    r.name = name;
    r.end_probability = pe;
    r.alpha = pe > 0 ? sa[child] / pe : 0;
    r.rho = pe > 0 ? sr[child] / pe : 0;
    r.phi = pe > 0 ? sp[child] / pe : 0;
    out.push_back(r);
  };
  // A model is recognised when its end probability rises above D_rec (Eq. 5.11); it can be
  // recognised again once the probability has fallen below D_rec / 2.
  for (size_t c = 0; c < nc; ++c) {
    const double pe = child_end_[c];
    if (!child_above_[c] && pe > threshold_) {
      child_above_[c] = true;
      report(false, static_cast<int>(c), static_cast<int>(c), models_.children[c].name, pe);
    } else if (child_above_[c] && pe < 0.5 * threshold_) {
      child_above_[c] = false;
    }
  }
  for (size_t v = 0; v < np; ++v) {
    const int last = models_.parents[v].children.back();
    const double pe = pe_sum[v];
    parent_end_[v] = pe;
    if (!parent_above_[v] && pe > threshold_) {
      parent_above_[v] = true;
      report(true, static_cast<int>(v), last, models_.parents[v].name, pe);
      out.back().alpha = pa[v] / pe;
      out.back().rho = pr[v] / pe;
      out.back().phi = pp[v] / pe;
    } else if (parent_above_[v] && pe < 0.5 * threshold_) {
      parent_above_[v] = false;
    }
  }
}

std::vector<Recognition> CondensationRecogniser::step(std::span<const double> z, double t) {
  const auto& p = models_.parameters;
  const int m = models_.feature_count();
  assert(static_cast<int>(z.size()) == m);
  const size_t n = static_cast<size_t>(p.samples);
  startable_.clear();
  if (context_)
    for (int c = 0; c < static_cast<int>(models_.children.size()); ++c)
      if (context_->may_start(c)) startable_.push_back(c);
  if (frames_ == 0) {
    samples_.resize(n);
    for (auto& s : samples_) s = initial_sample();
  } else {
    // Select: N - M samples by their weights (systematic resampling), M = 0.1 N new ones.
    const size_t fresh = static_cast<size_t>(std::lround(p.reinit_fraction * n));
    const size_t keep = n - fresh;
    scratch_.resize(n);
    const double step_size = 1.0 / static_cast<double>(keep);
    double u = std::uniform_real_distribution<double>(0.0, step_size)(rng_);
    double cumulative = weights_.empty() ? 0.0 : weights_[0];
    size_t i = 0;
    for (size_t k = 0; k < keep; ++k) {
      while (u > cumulative && i + 1 < samples_.size()) cumulative += weights_[++i];
      scratch_[k] = samples_[i];
      u += step_size;
    }
    // Predict the selected samples (Fig. 5.4); the failed ones are initialised anew.
    for (size_t k = 0; k < keep; ++k)
      if (!predict(scratch_[k])) scratch_[k] = initial_sample();
    for (size_t k = keep; k < n; ++k) scratch_[k] = initial_sample();
    samples_.swap(scratch_);
  }
  // Store z_t in the observation window.
  const int slot = frames_ % p.window;
  std::copy(z.begin(), z.end(), history_.begin() + static_cast<std::ptrdiff_t>(slot) * m);
  ++frames_;
  // The window's observations, newest first (z_t, z_(t-1), …), for every sample's Eq. 5.9.
  window_rows_.clear();
  for (int u = 0; u < std::min(p.window, frames_); ++u)
    window_rows_.push_back(&history_[static_cast<size_t>((frames_ - 1 - u) % p.window) * m]);
  // Update: π_t ∝ p(z_t | s_t) (Eq. 5.8, 5.9).
  update_weights();
  std::vector<Recognition> out;
  end_probabilities(out, t);
  return out;
}

int classify_sequence(CondensationRecogniser& recogniser,
                      const std::vector<std::vector<double>>& frames, int tail,
                      double* best_probability) {
  recogniser.reset();
  if (frames.empty()) return -1;
  const size_t np = recogniser.models().parents.size();
  std::vector<double> best(np, 0.0);
  const int n = static_cast<int>(frames.size());
  for (int f = 0; f < n; ++f) {
    recogniser.step(frames[f], f / recogniser.models().frame_rate);
    if (f >= n - tail)
      for (size_t v = 0; v < np; ++v)
        best[v] = std::max(best[v], recogniser.parent_end_probabilities()[v]);
  }
  const auto it = std::max_element(best.begin(), best.end());
  if (best_probability) *best_probability = *it;
  return static_cast<int>(it - best.begin());
}

}  // namespace werkbank::perception
