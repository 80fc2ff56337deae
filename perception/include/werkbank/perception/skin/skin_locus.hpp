#pragma once
// The skin locus (thesis p. 78-81, Eq. 4.3-4.9): the area of r-g chromaticity space skin
// occupies under any light of a setup.
//
//   auto locus = SkinLocus::load_file(data_file("skin/locus-uci.json"));
//   Chromaticity c = chromaticity(200, 150, 120);   // R, G, B
//   bool skin_like = locus->contains(c.r, c.g);      // Eq. 4.9
//
// The thesis's locus (Eq. 4.3/4.4, minus signs restored, docs/methods.md) was fitted to its own
// camera; fit_skin_locus() does what the thesis did to get it: two quadratic curves that enclose a
// given fraction (95 %) of labelled skin pixels.

#include <filesystem>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/chromaticity.hpp"

namespace werkbank::perception {

// F(r) = a r^2 + b r + c (Eq. 4.5, 4.6). A plain struct of numbers with defaults, like the
// option structs that `duplicates` pairs it with by shape.
struct QuadraticCurve {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double operator()(double r) const { return (a * r + b) * r + c; }
};

// The box around the white point that Eq. 4.8 removes: r_min < r < r_max and
// g_min < g < g_max (thesis: 0.327 and 0.339 for both).
struct WhiteBox {
  double r_min = 0.327;
  double r_max = 0.339;
  double g_min = 0.327;
  double g_max = 0.339;
};

// The area of r-g space that skin of any person under any light of a setup occupies.
class SkinLocus {
 public:
  SkinLocus() = default;
  SkinLocus(QuadraticCurve upper, QuadraticCurve lower, WhiteBox white, std::string about = "");

  // The thesis's locus (Eq. 4.3, 4.4 with the minus signs restored), for tests and comparison.
  static SkinLocus thesis();

  // Reads a locus file (data/skin/locus-*.json): {"upper":{"a","b","c"}, "lower":{...},
  // "white":{"r_min","r_max","g_min","g_max"}, "about": "..."}.
  static Result<SkinLocus> load_file(const std::filesystem::path& path);
  static Result<SkinLocus> from_json_text(const std::string& text, const std::string& where);
  std::string to_json_text() const;
  Status save_file(const std::filesystem::path& path) const;

  // Eq. 4.7: F_d(r) < g < F_u(r).
  bool in_locus(double r, double g) const { return g < upper_(r) && g > lower_(r); }
  // Eq. 4.8.
  bool is_white(double r, double g) const {
    return r > white_.r_min && r < white_.r_max && g > white_.g_min && g < white_.g_max;
  }
  // Eq. 4.9: PixelIsSkin = PixelInSkinlocus AND NOT PixelIsWhite.
  bool contains(double r, double g) const { return in_locus(r, g) && !is_white(r, g); }
  bool contains(Chromaticity c) const { return contains(c.r, c.g); }

  const QuadraticCurve& upper() const { return upper_; }
  const QuadraticCurve& lower() const { return lower_; }
  const WhiteBox& white() const { return white_; }
  const std::string& about() const { return about_; }

  // The r values where the two curves meet (the ends of the shell), when they do.
  std::vector<double> crossings() const;

 private:
  QuadraticCurve upper_{-5.05, 3.71, -0.32};
  QuadraticCurve lower_{-0.65, 0.05, 0.36};
  WhiteBox white_;
  std::string about_;
};

// How fit_skin_locus() works (p. 78-80: "two quadratic functions that enclose 95 % of the
// pixels"). The r axis between the 0.1 % and 99.9 % quantiles of r is cut into `bins`
// columns; in each, the g quantiles at t and 1-t are taken and a quadratic is fitted to the
// upper and to the lower quantiles (least squares, weighted by the column's pixel count).
// t is found by bisection so that the fitted locus (Eq. 4.7, without the white box)
// encloses `fraction` of the pixels.
struct LocusFitOptions {
  double fraction = 0.95;  // share of the skin pixels inside the fitted locus, in (0,1)
  int bins = 40;           // columns along r, >= 4
  Status validate() const;
};

struct LocusFit {
  SkinLocus locus;
  double enclosed = 0.0;  // share of the fitting pixels inside (Eq. 4.7)
  double tail = 0.0;      // the quantile t the bisection settled on
  std::size_t pixel_count = 0;
};

Result<LocusFit> fit_skin_locus(const std::vector<Chromaticity>& skin,
                                const LocusFitOptions& options, WhiteBox white = {});

}  // namespace werkbank::perception
