// Eq. 4.1 (chromaticity.hpp).
#include "werkbank/perception/skin/chromaticity.hpp"

namespace werkbank::perception {

Chromaticity chromaticity(double red, double green, double blue) {
  const double sum = red + green + blue;
  if (sum <= 0.0) return {};
  return {red / sum, green / sum};  // Eq. 4.1
}

}  // namespace werkbank::perception
