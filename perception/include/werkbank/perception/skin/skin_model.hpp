#pragma once
// Gaussian skin colour models in r-g space (thesis p. 75-77, 84-89).
//
//   SkinModel m = train_skin_model(pixels, ModelKind::mixture, options);
//   double p = m.probability(0.45, 0.31);   // Eq. 4.11
//   bool skin = p >= m.s_class;             // Eq. 4.12
//
// Two kinds (p. 77): a unimodal Gaussian per region, combined by the maximum (Eq. 4.10),
// or one mixture of M Gaussians for the image (Eq. 4.11). Both carry the classification
// threshold S_class (Eq. 4.12) and the training threshold S_train (Eq. 4.13) computed from
// the probabilities of their own training pixels.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/chromaticity.hpp"

namespace werkbank::perception {

// A 2-d Gaussian over (r, g).
struct Gaussian2 {
  double mean_r = 0.0;
  double mean_g = 0.0;
  double var_rr = 1e-3;
  double var_rg = 0.0;
  double var_gg = 1e-3;

  double determinant() const { return var_rr * var_gg - var_rg * var_rg; }
  // [x - mu]^T Sigma^-1 [x - mu]
  double mahalanobis2(double r, double g) const;
  // Eq. 4.2: p(x) = 1 / (2 pi sqrt(det Sigma)) exp(-1/2 [x-mu]^T Sigma^-1 [x-mu]).
  double density(double r, double g) const;
  double peak() const;  // density at the mean
};

// Bounds on the standard deviations sqrt(Sigma_rr), sqrt(Sigma_gg) (p. 89; the thesis's
// values were lost in the extraction — ours are in data/skin/options.json). The correlation
// is kept within +-max_correlation so that Sigma stays invertible.
struct VarianceClamp {
  double sigma_min = 0.004;
  double sigma_max = 0.06;
  double max_correlation = 0.95;
  Status validate() const;
};

Gaussian2 clamp_variances(Gaussian2 g, const VarianceClamp& clamp);

// Eq. 4.14, 4.15: mean and covariance of the training pixels, then clamped.
Gaussian2 fit_gaussian(std::span<const Chromaticity> pixels, const VarianceClamp& clamp);

struct MixtureComponent {
  double weight = 1.0;  // c_i of Eq. 4.11; ignored (treated as 1) in a per-region model
  Gaussian2 gaussian;
};

// p. 89: the online k-means of ESMERALDA. The first M distinct colours are the initial
// centres; every further pixel is assigned to the closest centre, whose centre of mass is
// updated. Returns the cluster index of every pixel after a final assignment pass, and the
// centres in `centres` (one per cluster).
std::vector<int> online_kmeans(std::span<const Chromaticity> pixels, int clusters,
                               std::vector<Chromaticity>& centres);

// A mixture of M Gaussians from online k-means: each cluster's mean and covariance (Eq. 4.14,
// 4.15) and its share of the pixels as weight. Empty clusters are dropped.
std::vector<MixtureComponent> fit_mixture(std::span<const Chromaticity> pixels, int components,
                                          const VarianceClamp& clamp);

// Eq. 4.12 / 4.13, exactly: the largest threshold S such that more than `fraction` of the
// `probabilities` are >= S (the thesis's histogram summed from the top, with one bin per
// value). fraction = 0.985 gives S_class; fraction = 1.0 gives S_train, the smallest value
// (every training pixel lies at or above it). 0 for no values.
double probability_threshold(std::span<const double> probabilities, double fraction);

enum class ModelKind { unimodal, mixture };
const char* to_string(ModelKind kind);

class SkinModel {
 public:
  ModelKind kind = ModelKind::mixture;
  std::vector<MixtureComponent> components;
  double s_class = 0.0;  // Eq. 4.12
  double s_train = 0.0;  // Eq. 4.13
  std::string about;     // where the numbers came from

  // Eq. 4.10 (unimodal: the maximum over the region Gaussians) or Eq. 4.11 (mixture: the
  // weighted sum).
  double probability(double r, double g) const;
  bool empty() const { return components.empty(); }

  static Result<SkinModel> load_file(const std::filesystem::path& path);
  static Result<SkinModel> from_json_text(const std::string& text, const std::string& where);
  std::string to_json_text() const;
  Status save_file(const std::filesystem::path& path) const;
};

struct ModelTrainOptions {
  ModelKind kind = ModelKind::mixture;
  int mixture_components = 3;              // M (p. 77)
  double classification_fraction = 0.985;  // Eq. 4.12
  double training_fraction = 1.0;          // Eq. 4.13
  VarianceClamp clamp;
};

// Fits the model to `pixels` (one Gaussian when unimodal) and sets S_class and S_train from
// the probabilities of the same pixels (p. 85). Fails on fewer than 3 pixels.
Result<SkinModel> train_skin_model(std::span<const Chromaticity> pixels,
                                   const ModelTrainOptions& options);

// Sets S_class / S_train of `model` from the probabilities of `pixels`.
void set_thresholds(SkinModel& model, std::span<const Chromaticity> pixels,
                    const ModelTrainOptions& options);

}  // namespace werkbank::perception
