#include "werkbank/perception/skin/skin_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace werkbank::perception {

using nlohmann::json;

double Gaussian2::mahalanobis2(double r, double g) const {
  const double dr = r - mean_r, dg = g - mean_g;
  const double det = determinant();
  // Sigma^-1 = 1/det [gg -rg; -rg rr]
  return (var_gg * dr * dr - 2.0 * var_rg * dr * dg + var_rr * dg * dg) / det;
}

double Gaussian2::peak() const { return 1.0 / (2.0 * std::numbers::pi * std::sqrt(determinant())); }

double Gaussian2::density(double r, double g) const {
  return peak() * std::exp(-0.5 * mahalanobis2(r, g));  // Eq. 4.2
}

Status VarianceClamp::validate() const {
  if (!(sigma_min > 0.0 && sigma_min < sigma_max && sigma_max < 1.0))
    return Error{"skin.sigma_min/sigma_max must satisfy 0 < sigma_min < sigma_max < 1, got " +
                 std::to_string(sigma_min) + " and " + std::to_string(sigma_max)};
  if (!(max_correlation > 0.0 && max_correlation < 1.0))
    return Error{"skin.max_correlation must be in (0,1), got " + std::to_string(max_correlation)};
  return ok_status();
}

Gaussian2 clamp_variances(Gaussian2 g, const VarianceClamp& clamp) {
  const double lo = clamp.sigma_min * clamp.sigma_min, hi = clamp.sigma_max * clamp.sigma_max;
  const double rr = std::clamp(g.var_rr, lo, hi), gg = std::clamp(g.var_gg, lo, hi);
  // Keep the correlation coefficient, rescaled to the clamped variances.
  double rho = 0.0;
  if (g.var_rr > 0.0 && g.var_gg > 0.0) rho = g.var_rg / std::sqrt(g.var_rr * g.var_gg);
  rho = std::clamp(rho, -clamp.max_correlation, clamp.max_correlation);
  g.var_rr = rr;
  g.var_gg = gg;
  g.var_rg = rho * std::sqrt(rr * gg);
  return g;
}

Gaussian2 fit_gaussian(std::span<const Chromaticity> pixels, const VarianceClamp& clamp) {
  Gaussian2 g;
  if (pixels.empty()) return clamp_variances(g, clamp);
  const double n = static_cast<double>(pixels.size());
  double sr = 0, sg = 0;
  for (const auto& p : pixels) {
    sr += p.r;
    sg += p.g;
  }
  g.mean_r = sr / n;  // Eq. 4.14
  g.mean_g = sg / n;
  double rr = 0, rg = 0, gg = 0;
  for (const auto& p : pixels) {
    const double dr = p.r - g.mean_r, dg = p.g - g.mean_g;
    rr += dr * dr;
    rg += dr * dg;
    gg += dg * dg;
  }
  g.var_rr = rr / n;  // Eq. 4.15 (1/N, as in the thesis)
  g.var_rg = rg / n;
  g.var_gg = gg / n;
  return clamp_variances(g, clamp);
}

namespace {
double distance2(const Chromaticity& a, const Chromaticity& b) {
  return (a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g);
}
int closest(const std::vector<Chromaticity>& centres, const Chromaticity& x) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double d = distance2(centres[k], x);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}
}  // namespace

std::vector<int> online_kmeans(std::span<const Chromaticity> pixels, int clusters,
                               std::vector<Chromaticity>& centres) {
  centres.clear();
  std::vector<double> counts;
  for (const auto& x : pixels) {
    // Initial centres: the first `clusters` distinct colour values (p. 89).
    if (static_cast<int>(centres.size()) < clusters) {
      bool seen = false;
      for (const auto& c : centres) seen = seen || distance2(c, x) < 1e-18;
      if (!seen) {
        centres.push_back(x);
        counts.push_back(1.0);
        continue;
      }
    }
    // Every further pixel: 1. assign it to the closest centre, 2. compute the new centre of
    // mass of that cluster, 3. move the centre there.
    const int k = closest(centres, x);
    counts[k] += 1.0;
    centres[k].r += (x.r - centres[k].r) / counts[k];
    centres[k].g += (x.g - centres[k].g) / counts[k];
  }
  std::vector<int> assignment(pixels.size());
  for (std::size_t j = 0; j < pixels.size(); ++j) assignment[j] = closest(centres, pixels[j]);
  return assignment;
}

std::vector<MixtureComponent> fit_mixture(std::span<const Chromaticity> pixels, int components,
                                          const VarianceClamp& clamp) {
  std::vector<Chromaticity> centres;
  const auto assignment = online_kmeans(pixels, components, centres);
  std::vector<std::vector<Chromaticity>> members(centres.size());
  for (std::size_t j = 0; j < pixels.size(); ++j) members[assignment[j]].push_back(pixels[j]);
  std::vector<MixtureComponent> out;
  for (const auto& m : members) {
    if (m.size() < 2) continue;
    out.push_back({static_cast<double>(m.size()) / static_cast<double>(pixels.size()),
                   fit_gaussian(m, clamp)});
  }
  double total = 0;
  for (const auto& c : out) total += c.weight;
  for (auto& c : out) c.weight /= total;
  return out;
}

double probability_threshold(std::span<const double> probabilities, double fraction) {
  if (probabilities.empty() || !(fraction > 0.0)) return 0.0;
  // Eq. 4.12: the largest S with more than `fraction` of the N_train values at or above it,
  // i.e. the (floor(fraction N) + 1)-th largest value; fraction 1 gives the smallest value, so
  // that every training pixel lies at or above S_train (Eq. 4.13). Exact: the values are
  // partially sorted, not binned (equal bins over [0, max p] put whole tails of a narrow
  // mixture into the lowest bin and returned 0).
  const double n = static_cast<double>(probabilities.size());
  const auto k = static_cast<std::size_t>(
      std::min(std::floor(fraction * n + 1e-9), n - 1.0));  // 1e-9: 0.985 * 200 is 197
  std::vector<double> p(probabilities.begin(), probabilities.end());
  std::nth_element(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k), p.end(),
                   std::greater<>());
  return std::max(0.0, p[k]);
}

const char* to_string(ModelKind kind) {
  return kind == ModelKind::unimodal ? "unimodal" : "mixture";
}

double SkinModel::probability(double r, double g) const {
  double p = 0.0;
  if (kind == ModelKind::unimodal) {
    for (const auto& c : components) p = std::max(p, c.gaussian.density(r, g));  // Eq. 4.10
  } else {
    for (const auto& c : components) p += c.weight * c.gaussian.density(r, g);  // Eq. 4.11
  }
  return p;
}

namespace {
Result<double> get_number(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number())
    return Error{where + ": '" + key + "' must be a number"};
  const double v = j.at(key).get<double>();
  if (!std::isfinite(v)) return Error{where + ": '" + key + "' must be finite"};
  return v;
}
}  // namespace

Result<SkinModel> SkinModel::from_json_text(const std::string& text, const std::string& where) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Error{where + ": not a JSON object (expected {\"kind\", \"components\", ...})"};
  SkinModel m;
  if (!j.contains("kind") || !j["kind"].is_string())
    return Error{where + ": 'kind' must be \"unimodal\" or \"mixture\""};
  const auto kind = j["kind"].get<std::string>();
  if (kind == "unimodal")
    m.kind = ModelKind::unimodal;
  else if (kind == "mixture")
    m.kind = ModelKind::mixture;
  else
    return Error{where + ": 'kind' must be \"unimodal\" or \"mixture\", got \"" + kind + "\""};
  if (!j.contains("components") || !j["components"].is_array() || j["components"].empty())
    return Error{where + ": 'components' must be a non-empty array"};
  for (std::size_t i = 0; i < j["components"].size(); ++i) {
    const json& c = j["components"][i];
    const std::string w = where + ": components[" + std::to_string(i) + "]";
    MixtureComponent comp;
    auto weight = get_number(c, "weight", w);
    if (!weight) return weight.error();
    if (!c.contains("mean") || !c["mean"].is_array() || c["mean"].size() != 2 ||
        !c["mean"][0].is_number() || !c["mean"][1].is_number())
      return Error{w + ": 'mean' must be [r, g]"};
    if (!c.contains("covariance") || !c["covariance"].is_array() || c["covariance"].size() != 3 ||
        !c["covariance"][0].is_number() || !c["covariance"][1].is_number() ||
        !c["covariance"][2].is_number())
      return Error{w + ": 'covariance' must be [var_rr, var_rg, var_gg]"};
    comp.weight = *weight;
    comp.gaussian.mean_r = c["mean"][0].get<double>();
    comp.gaussian.mean_g = c["mean"][1].get<double>();
    comp.gaussian.var_rr = c["covariance"][0].get<double>();
    comp.gaussian.var_rg = c["covariance"][1].get<double>();
    comp.gaussian.var_gg = c["covariance"][2].get<double>();
    const auto& g = comp.gaussian;
    if (!(comp.weight > 0.0) || !std::isfinite(comp.weight))
      return Error{w + ": 'weight' must be > 0"};
    if (!std::isfinite(g.mean_r) || !std::isfinite(g.mean_g) || !std::isfinite(g.var_rg) ||
        !(g.var_rr > 0.0) || !(g.var_gg > 0.0) || !(g.determinant() > 0.0) ||
        !std::isfinite(g.determinant()))
      return Error{w +
                   ": covariance must be positive definite (var_rr, var_gg > 0 and "
                   "var_rr*var_gg > var_rg^2)"};
    m.components.push_back(comp);
  }
  auto s_class = get_number(j, "s_class", where);
  if (!s_class) return s_class.error();
  auto s_train = get_number(j, "s_train", where);
  if (!s_train) return s_train.error();
  if (*s_class < 0 || *s_train < 0) return Error{where + ": s_class and s_train must be >= 0"};
  m.s_class = *s_class;
  m.s_train = *s_train;
  if (j.contains("about") && j["about"].is_string()) m.about = j["about"].get<std::string>();
  return m;
}

Result<SkinModel> SkinModel::load_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open skin model " + path.string()};
  std::ostringstream s;
  s << in.rdbuf();
  return from_json_text(s.str(), path.string());
}

std::string SkinModel::to_json_text() const {
  json j;
  j["about"] = about;
  j["kind"] = to_string(kind);
  j["s_class"] = s_class;
  j["s_train"] = s_train;
  j["components"] = json::array();
  for (const auto& c : components) {
    j["components"].push_back(
        {{"weight", c.weight},
         {"mean", {c.gaussian.mean_r, c.gaussian.mean_g}},
         {"covariance", {c.gaussian.var_rr, c.gaussian.var_rg, c.gaussian.var_gg}}});
  }
  return j.dump(2) + "\n";
}

Status SkinModel::save_file(const std::filesystem::path& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{"cannot write " + path.string()};
  out << to_json_text();
  return out ? ok_status() : Status(Error{"writing " + path.string() + " failed"});
}

void set_thresholds(SkinModel& model, std::span<const Chromaticity> pixels,
                    const ModelTrainOptions& options) {
  std::vector<double> p;
  p.reserve(pixels.size());
  for (const auto& x : pixels) p.push_back(model.probability(x.r, x.g));
  model.s_class = probability_threshold(p, options.classification_fraction);
  model.s_train = probability_threshold(p, options.training_fraction);
}

Result<SkinModel> train_skin_model(std::span<const Chromaticity> pixels,
                                   const ModelTrainOptions& options) {
  if (pixels.size() < 3)
    return Error{"skin model: need at least 3 training pixels, got " +
                 std::to_string(pixels.size())};
  SkinModel m;
  m.kind = options.kind;
  if (options.kind == ModelKind::unimodal) {
    m.components.push_back({1.0, fit_gaussian(pixels, options.clamp)});
  } else {
    m.components = fit_mixture(pixels, options.mixture_components, options.clamp);
    if (m.components.empty()) m.components.push_back({1.0, fit_gaussian(pixels, options.clamp)});
  }
  set_thresholds(m, pixels, options);
  return m;
}

}  // namespace werkbank::perception
