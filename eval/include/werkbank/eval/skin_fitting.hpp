#pragma once
// Fitting the skin colour models of thesis Ch. 4 on labelled pixels (`werkbank skin fit`,
// `werkbank skin locus`): a global skin model (Eq. 4.14/4.15) and a skin locus (p. 78-80),
// each with an `about` text saying what it was fitted on; and the locus in words.
//
//   auto split = load_pixel_split("Skin_NonSkin.txt").value();
//   auto model = fit_global_skin_model(split.first, options, "mixture", 0, "Skin_NonSkin.txt");

#include <cstddef>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/skin_evaluation.hpp"
#include "werkbank/perception/skin/skin_locus.hpp"
#include "werkbank/perception/skin/skin_model.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace werkbank::eval {

// The global model of the skin pixels of `training` (the training half of `file_name`'s
// pixels): `kind` mixture or unimodal, `components` M (0 = the options').
Result<perception::SkinModel> fit_global_skin_model(const std::vector<LabelledPixel>& training,
                                                    const perception::SkinOptions& options,
                                                    const std::string& kind, int components,
                                                    const std::string& file_name);

struct FittedLocus {
  perception::SkinLocus locus;
  double enclosed = 0, tail = 0;  // share of the skin pixels inside; the quantile t found
  std::size_t pixels = 0;         // skin pixels fitted on
};
// The locus enclosing `fraction` of the skin pixels of `training`.
Result<FittedLocus> fit_skin_locus_on(const std::vector<LabelledPixel>& training, double fraction,
                                      const std::string& file_name);

// "F_u(r) = … r^2 + … r + …", the same for F_d, and where the curves meet (three lines).
std::string describe_locus(const perception::SkinLocus& locus);
// "skin inside: …, non-skin inside: … (N pixels)": the locus as a classifier of `pixels`.
std::string locus_test_line(const perception::SkinLocus& locus,
                            const std::vector<LabelledPixel>& pixels);

}  // namespace werkbank::eval
