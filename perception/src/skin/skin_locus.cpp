// The skin locus: thesis locus, files, Eq. 4.7-4.9 and the fit of p. 78-80 (skin_locus.hpp).
#include "werkbank/perception/skin/skin_locus.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace werkbank::perception {

using nlohmann::json;

SkinLocus::SkinLocus(QuadraticCurve upper, QuadraticCurve lower, WhiteBox white, std::string about)
    : upper_(upper), lower_(lower), white_(white), about_(std::move(about)) {}

SkinLocus SkinLocus::thesis() {
  // Eq. 4.3, 4.4 with their minus signs restored (docs/methods.md).
  return SkinLocus({-5.05, 3.71, -0.32}, {-0.65, 0.05, 0.36}, WhiteBox{},
                   "Fritsch 2003, Eq. 4.3/4.4 (Sony EVI-D31 camera)");
}

namespace {

Result<double> number(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number())
    return Error{where + ": '" + key + "' must be a number"};
  const double v = j.at(key).get<double>();
  if (!std::isfinite(v)) return Error{where + ": '" + key + "' must be finite"};
  return v;
}

Result<QuadraticCurve> curve(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_object())
    return Error{where + ": '" + std::string(key) + "' must be an object {\"a\",\"b\",\"c\"}"};
  const std::string w = where + ": " + key;
  auto a = number(j.at(key), "a", w);
  if (!a) return a.error();
  auto b = number(j.at(key), "b", w);
  if (!b) return b.error();
  auto c = number(j.at(key), "c", w);
  if (!c) return c.error();
  return QuadraticCurve{*a, *b, *c};
}

Result<std::string> slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open " + path.string()};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Status write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{"cannot write " + path.string()};
  out << text;
  if (!out) return Error{"writing " + path.string() + " failed"};
  return ok_status();
}

}  // namespace

Result<SkinLocus> SkinLocus::from_json_text(const std::string& text, const std::string& where) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Error{where + ": not a JSON object (expected {\"upper\":…, \"lower\":…, \"white\":…})"};
  auto upper = curve(j, "upper", where);
  if (!upper) return upper.error();
  auto lower = curve(j, "lower", where);
  if (!lower) return lower.error();
  WhiteBox white;
  if (j.contains("white")) {
    const std::string w = where + ": white";
    auto r0 = number(j["white"], "r_min", w);
    if (!r0) return r0.error();
    auto r1 = number(j["white"], "r_max", w);
    if (!r1) return r1.error();
    auto g0 = number(j["white"], "g_min", w);
    if (!g0) return g0.error();
    auto g1 = number(j["white"], "g_max", w);
    if (!g1) return g1.error();
    if (!(*r0 < *r1) || !(*g0 < *g1)) return Error{w + ": need r_min < r_max and g_min < g_max"};
    white = {*r0, *r1, *g0, *g1};
  }
  std::string about;
  if (j.contains("about") && j["about"].is_string()) about = j["about"].get<std::string>();
  return SkinLocus(*upper, *lower, white, about);
}

Result<SkinLocus> SkinLocus::load_file(const std::filesystem::path& path) {
  auto text = slurp(path);
  if (!text) return text.error();
  return from_json_text(*text, path.string());
}

std::string SkinLocus::to_json_text() const {
  json j;
  j["about"] = about_;
  j["upper"] = {{"a", upper_.a}, {"b", upper_.b}, {"c", upper_.c}};
  j["lower"] = {{"a", lower_.a}, {"b", lower_.b}, {"c", lower_.c}};
  j["white"] = {{"r_min", white_.r_min},
                {"r_max", white_.r_max},
                {"g_min", white_.g_min},
                {"g_max", white_.g_max}};
  return j.dump(2) + "\n";
}

Status SkinLocus::save_file(const std::filesystem::path& path) const {
  return write_text(path, to_json_text());
}

std::vector<double> SkinLocus::crossings() const {
  // (a_u - a_d) r^2 + (b_u - b_d) r + (c_u - c_d) = 0
  const double a = upper_.a - lower_.a, b = upper_.b - lower_.b, c = upper_.c - lower_.c;
  std::vector<double> out;
  if (std::abs(a) < 1e-12) {
    if (std::abs(b) > 1e-12) out.push_back(-c / b);
    return out;
  }
  const double d = b * b - 4 * a * c;
  if (d < 0) return out;
  const double s = std::sqrt(d);
  out = {(-b - s) / (2 * a), (-b + s) / (2 * a)};
  std::sort(out.begin(), out.end());
  return out;
}

Status LocusFitOptions::validate() const {
  if (!(fraction > 0.0 && fraction < 1.0))
    return Error{"locus fit: fraction must be in (0,1), got " + std::to_string(fraction)};
  if (bins < 4) return Error{"locus fit: bins must be >= 4, got " + std::to_string(bins)};
  return ok_status();
}

namespace {

// Weighted least squares for g = a r^2 + b r + c.
QuadraticCurve fit_quadratic(const std::vector<double>& r, const std::vector<double>& g,
                             const std::vector<double>& w) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Eigen::Vector3d x(r[i] * r[i], r[i], 1.0);
    A += w[i] * x * x.transpose();
    y += w[i] * g[i] * x;
  }
  const Eigen::Vector3d p = A.ldlt().solve(y);
  return {p(0), p(1), p(2)};
}

double quantile_sorted(const std::vector<double>& v, double q) {
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

}  // namespace

Result<LocusFit> fit_skin_locus(const std::vector<Chromaticity>& skin,
                                const LocusFitOptions& options, WhiteBox white) {
  if (auto s = options.validate(); !s) return s.error();
  if (skin.size() < static_cast<std::size_t>(options.bins) * 10)
    return Error{"locus fit: need at least " + std::to_string(options.bins * 10) +
                 " skin pixels, got " + std::to_string(skin.size())};
  std::vector<double> rs;
  rs.reserve(skin.size());
  for (const auto& c : skin) rs.push_back(c.r);
  std::sort(rs.begin(), rs.end());
  const double r_lo = quantile_sorted(rs, 0.001), r_hi = quantile_sorted(rs, 0.999);
  if (!(r_hi > r_lo)) return Error{"locus fit: all skin pixels have the same r"};
  const double width = (r_hi - r_lo) / options.bins;
  std::vector<std::vector<double>> columns(static_cast<std::size_t>(options.bins));
  for (const auto& c : skin) {
    if (c.r < r_lo || c.r > r_hi) continue;
    auto k = static_cast<std::size_t>((c.r - r_lo) / width);
    k = std::min(k, columns.size() - 1);
    columns[k].push_back(c.g);
  }
  for (auto& col : columns) std::sort(col.begin(), col.end());

  auto fit_at = [&](double t) {
    std::vector<double> r, gu, gd, w;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (columns[k].size() < 5) continue;
      r.push_back(r_lo + (static_cast<double>(k) + 0.5) * width);
      gu.push_back(quantile_sorted(columns[k], 1.0 - t));
      gd.push_back(quantile_sorted(columns[k], t));
      w.push_back(static_cast<double>(columns[k].size()));
    }
    SkinLocus locus(fit_quadratic(r, gu, w), fit_quadratic(r, gd, w), white);
    std::size_t inside = 0;
    for (const auto& c : skin) inside += locus.in_locus(c.r, c.g) ? 1 : 0;
    return std::make_pair(locus, static_cast<double>(inside) / static_cast<double>(skin.size()));
  };

  // The enclosed share falls as t grows; find the largest t that still encloses `fraction`.
  double lo = 0.0, hi = 0.25;
  auto best = fit_at(lo);
  if (best.second < options.fraction)
    return Error{"locus fit: even the widest quadratic locus encloses only " +
                 std::to_string(best.second) + " of the pixels (wanted " +
                 std::to_string(options.fraction) + ")"};
  double best_t = lo;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    auto f = fit_at(mid);
    if (f.second >= options.fraction) {
      best = f;
      best_t = mid;
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return LocusFit{best.first, best.second, best_t, skin.size()};
}

}  // namespace werkbank::perception
