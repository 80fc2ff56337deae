// Fitting the skin colour models on labelled pixels (skin_fitting.hpp).
#include "werkbank/eval/skin_fitting.hpp"

#include <iomanip>
#include <sstream>

namespace werkbank::eval {

using namespace werkbank::perception;

Result<SkinModel> fit_global_skin_model(const std::vector<LabelledPixel>& training,
                                        const SkinOptions& options, const std::string& kind,
                                        int components, const std::string& file_name) {
  ModelTrainOptions train = options.model;
  if (kind == "unimodal") train.kind = ModelKind::unimodal;
  if (kind == "mixture") train.kind = ModelKind::mixture;
  if (components > 0) train.mixture_components = components;
  const auto skin = skin_chromaticities(training);
  auto m = train_skin_model(skin, train);
  if (!m) return m.error();
  SkinModel model = *m;
  std::ostringstream about;
  about << "Global skin model ("
        << (model.kind == ModelKind::unimodal
                ? std::string("a single Gaussian, Eq. 4.14/4.15")
                : "mixture of " + std::to_string(model.components.size()) +
                      " components, online k-means p. 89, Eq. 4.14/4.15")
        << ", S_class at " << options.model.classification_fraction * 100
        << " % (Eq. 4.12)) fitted by 'werkbank skin fit " << file_name << "' on the " << skin.size()
        << " skin pixels of the training half (seed " << kPixelSplitSeed
        << ") of the UCI Skin Segmentation data set (Bhatt & Dhall, UCI ML Repository, CC BY 4.0): "
           "numbers only, no pixels.";
  model.about = about.str();
  return model;
}

Result<FittedLocus> fit_skin_locus_on(const std::vector<LabelledPixel>& training, double fraction,
                                      const std::string& file_name) {
  const auto skin = skin_chromaticities(training);
  LocusFitOptions o;
  o.fraction = fraction;
  auto fit = fit_skin_locus(skin, o);
  if (!fit) return fit.error();
  std::ostringstream about;
  about << "Skin locus fitted by 'werkbank skin locus --fit " << file_name << " --fraction "
        << fraction << "' (thesis p. 78-80): two quadratics enclosing " << std::fixed
        << std::setprecision(4) << fit->enclosed << " of the " << skin.size()
        << " skin pixels of the training half (seed " << kPixelSplitSeed
        << ") of the UCI Skin Segmentation data set (CC BY 4.0); white box of Eq. 4.8.";
  return FittedLocus{
      SkinLocus(fit->locus.upper(), fit->locus.lower(), fit->locus.white(), about.str()),
      fit->enclosed, fit->tail, skin.size()};
}

std::string describe_locus(const SkinLocus& locus) {
  const auto& u = locus.upper();
  const auto& d = locus.lower();
  std::ostringstream out;
  out << std::setprecision(4) << "F_u(r) = " << u.a << " r^2 + " << u.b << " r + " << u.c
      << "\nF_d(r) = " << d.a << " r^2 + " << d.b << " r + " << d.c << "\ncurves meet at r =";
  for (double r : locus.crossings()) out << " " << r;
  out << "\n";
  return out.str();
}

std::string locus_test_line(const SkinLocus& locus, const std::vector<LabelledPixel>& pixels) {
  const PixelRates r =
      rate_pixels(pixels, [&](const LabelledPixel& p) { return locus.contains(p.chroma()); });
  std::ostringstream out;
  out << std::setprecision(4) << "skin inside: " << r.true_positive_rate()
      << ", non-skin inside: " << r.false_positive_rate() << " (" << pixels.size() << " pixels)\n";
  return out.str();
}

}  // namespace werkbank::eval
