// The skin data files (data/skin/: options, models, loci), each read from JSON text: a
// value or an error naming the file and the field.
#include "../fuzz_target.hpp"
#include "werkbank/perception/skin/skin_locus.hpp"
#include "werkbank/perception/skin/skin_model.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"

using namespace werkbank::perception;

WERKBANK_FUZZ_TARGET(skin_files) {
  const std::string text(input);
  (void)SkinOptions::from_json_text(text, "options.json");
  (void)SkinModel::from_json_text(text, "model.json");
  (void)SkinLocus::from_json_text(text, "locus.json");
}
