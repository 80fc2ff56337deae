// Condensation trajectory recogniser (thesis Eq. 5.6-5.11, Fig. 5.4).
#include "werkbank/perception/activities/condensation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "cpu_features.hpp"

#ifdef WERKBANK_HAVE_AVX2_PATHS
#include <immintrin.h>
#endif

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
  // The child models' mean trajectories in one array, row after row (the AVX2 update reads
  // four samples' rows from it); only when every row has the m features.
  flat_means_.clear();
  mean_row0_.assign(nc, 0);
  bool rows_complete = true;
  for (size_t c = 0; c < nc; ++c) {
    mean_row0_[c] = static_cast<std::int64_t>(flat_means_.size());
    for (const auto& row : models_.children[c].mean) {
      rows_complete = rows_complete && row.size() == m;
      flat_means_.insert(flat_means_.end(), row.begin(), row.end());
    }
    rows_complete = rows_complete && !models_.children[c].mean.empty();
  }
  if (!rows_complete) flat_means_.clear();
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

#ifdef WERKBANK_HAVE_AVX2_PATHS
// window_sum for four samples at once, one per lane of AVX2 (M = 5 or 2 features): the same
// operations in the same order (no fused multiply-add; a lane whose window has ended keeps its
// sum), so each lane's sum and count are window_sum's to the bit. The four samples' additions
// run side by side instead of one long chain after the other. `means` holds every child's rows
// one after the other, `row0` the index of each lane's child's first row.
template <int M>
__attribute__((target("avx2"))) void window_sums4(const Sample* const s[4], const double* means,
                                                  const std::int64_t row0[4], const int last[4],
                                                  const double* const inv[4],
                                                  const std::vector<const double*>& rows,
                                                  int n_avail, double sums[4], int used[4]) {
  const __m256d phi = _mm256_setr_pd(s[0]->phi, s[1]->phi, s[2]->phi, s[3]->phi);
  const __m256d rho = _mm256_setr_pd(s[0]->rho, s[1]->rho, s[2]->rho, s[3]->rho);
  const __m256d alpha = _mm256_setr_pd(s[0]->alpha, s[1]->alpha, s[2]->alpha, s[3]->alpha);
  const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
  __m256d inv_j[M];
  for (int j = 0; j < M; ++j) inv_j[j] = _mm256_setr_pd(inv[0][j], inv[1][j], inv[2][j], inv[3][j]);
  const __m128i last_row = _mm_setr_epi32(last[0], last[1], last[2], last[3]);
  const __m128i no_row = _mm_setzero_si128(), one_row = _mm_set1_epi32(1);
  const __m256i first = _mm256_setr_epi64x(row0[0], row0[1], row0[2], row0[3]);
  __m256d sum = zero;
  __m256d active = _mm256_cmp_pd(zero, zero, _CMP_EQ_OQ);  // all lanes
  for (int k = 0; k < 4; ++k) used[k] = 0;
  for (int u = 0; u < n_avail; ++u) {
    const __m256d pos = _mm256_sub_pd(phi, _mm256_mul_pd(rho, _mm256_set1_pd(u)));
    active = _mm256_and_pd(active, _mm256_cmp_pd(pos, zero, _CMP_NLT_UQ));  // not pos < 0
    const int live = _mm256_movemask_pd(active);
    if (live == 0) break;
    // a = (int) pos, f = pos - a; from the last row on a = last, f = 0. A lane that has
    // ended reads a valid row (a >= 0) and keeps its sum.
    __m128i a = _mm256_cvttpd_epi32(pos);
    __m256d f = _mm256_sub_pd(pos, _mm256_cvtepi32_pd(a));
    const __m128i at_end = _mm_cmpgt_epi32(a, _mm_sub_epi32(last_row, one_row));
    f = _mm256_andnot_pd(_mm256_castsi256_pd(_mm256_cvtepi32_epi64(at_end)), f);
    a = _mm_max_epi32(_mm_min_epi32(a, last_row), no_row);
    const __m128i a1 = _mm_min_epi32(_mm_add_epi32(a, one_row), last_row);
    const __m256i i0 =
        _mm256_add_epi64(first, _mm256_mul_epu32(_mm256_cvtepi32_epi64(a), _mm256_set1_epi64x(M)));
    const __m256i i1 =
        _mm256_add_epi64(first, _mm256_mul_epu32(_mm256_cvtepi32_epi64(a1), _mm256_set1_epi64x(M)));
    const __m256d keep_f = _mm256_sub_pd(one, f);
    const double* z = rows[static_cast<size_t>(u)];
    __m256d lane_sum = sum;
    for (int j = 0; j < M; ++j) {
      const __m256d m0 = _mm256_i64gather_pd(means + j, i0, 8);
      const __m256d m1 = _mm256_i64gather_pd(means + j, i1, 8);
      const __m256d model = _mm256_add_pd(_mm256_mul_pd(keep_f, m0), _mm256_mul_pd(f, m1));
      const __m256d d = _mm256_sub_pd(_mm256_set1_pd(z[j]), _mm256_mul_pd(alpha, model));
      lane_sum = _mm256_add_pd(lane_sum, _mm256_mul_pd(_mm256_mul_pd(d, d), inv_j[j]));
    }
    sum = _mm256_blendv_pd(sum, lane_sum, active);
    for (int k = 0; k < 4; ++k) used[k] += (live >> k) & 1;
  }
  _mm256_storeu_pd(sums, sum);
}
#endif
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

void CondensationRecogniser::log_densities_avx2(size_t n, size_t& done) {
  done = 0;
#ifdef WERKBANK_HAVE_AVX2_PATHS
  const int m = models_.feature_count();
  if (flat_means_.empty() || (m != 5 && m != 2) || !detail::cpu_has_avx2()) return;
  const int n_avail =
      std::min({models_.parameters.window, frames_, static_cast<int>(window_rows_.size())});
  for (; done + 4 <= n; done += 4) {
    const Sample* s[4];
    std::int64_t row0[4];
    int last[4];
    const double* inv[4];
    for (size_t k = 0; k < 4; ++k) {
      s[k] = &samples_[done + k];
      const auto c = static_cast<size_t>(s[k]->child);
      row0[k] = mean_row0_[c];
      last[k] = models_.children[c].length() - 1;
      inv[k] = &inv_two_var_[c * static_cast<size_t>(m)];
    }
    double sums[4];
    int used[4];
    if (m == 5)
      window_sums4<5>(s, flat_means_.data(), row0, last, inv, window_rows_, n_avail, sums, used);
    else
      window_sums4<2>(s, flat_means_.data(), row0, last, inv, window_rows_, n_avail, sums, used);
    for (size_t k = 0; k < 4; ++k) {
      const double denom = std::max(used[k] - 1, 1);
      log_weights_[done + k] = log_norm_[static_cast<size_t>(s[k]->child)] - sums[k] / denom;
    }
  }
#else
  (void)n;
#endif
}

void CondensationRecogniser::update_weights() {
  const size_t n = samples_.size();
  log_weights_.resize(n);
  weights_.resize(n);
  // Eq. 5.9 for four samples at a time where the CPU allows, the rest one by one.
  size_t vectorised = 0;
  log_densities_avx2(n, vectorised);
  double best = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    if (i >= vectorised) log_weights_[i] = log_observation_density(samples_[i]);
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
