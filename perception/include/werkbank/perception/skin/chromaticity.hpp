#pragma once
// Normalised r-g chromaticity (thesis Ch. 4.1, Eq. 4.1): the colour space of the skin models,
// independent of brightness.
//
//   Chromaticity c = chromaticity(200, 150, 120);   // R, G, B -> r = 0.426, g = 0.319

namespace werkbank::perception {

// A colour in normalised r-g space (Eq. 4.1); b = 1 - r - g is implied.
struct Chromaticity {
  double r = 1.0 / 3.0;
  double g = 1.0 / 3.0;
};

// Eq. 4.1: r = R/(R+G+B), g = G/(R+G+B). Black (R+G+B = 0) has no chromaticity; it maps to
// the white point (1/3, 1/3), which the locus excludes (Eq. 4.8).
Chromaticity chromaticity(double red, double green, double blue);

}  // namespace werkbank::perception
