#pragma once
// `werkbank objects train|detect` and `objects eval --placements` end to end: a model trained
// on a labelled folder and written, a model's table stream over images or a video, and the
// placed-assembly report of a model file.
//
//   auto line = train_object_model("scenes/", "", "model.yml.gz", {}, {});
//   detect_objects({"scenes/", "model.yml.gz", "-"}, {}, {}, std::cout, std::cerr);

#include <functional>
#include <iosfwd>
#include <string>

#include "werkbank/eval/detection_pictures.hpp"
#include "werkbank/eval/object_reports.hpp"

namespace werkbank::eval {

// Trains on the folder `images` (labels in `labels`, "" = the same), writes the model to
// `out` (its folder created) and returns "trained on N images: C colours, T types; wrote OUT".
Result<std::string> train_object_model(const std::string& images, const std::string& labels,
                                       const std::string& out,
                                       const perception::ObjectRecogniserOptions& options,
                                       const std::function<void(int, int)>& progress);

// Where `objects detect` reads and writes: `input` an image, a folder or a video; `out` the
// table stream's file ("-" = `standard_out`).
struct DetectionFiles {
  std::string input, model, out = "-";
};
// The table stream of `files.input` by the model of `files.model`; the frame source's
// problems go to `problems` one per line.
Status detect_objects(const DetectionFiles& files, const DetectionOutput& output,
                      const perception::ObjectRecogniserOptions& options,
                      std::ostream& standard_out, std::ostream& problems);

// The placed-assembly run of the model file `model` as the report (or the JSON object and a
// newline); `evaluated` false when no placement could be evaluated.
struct PlacedAssemblyText {
  std::string text;
  bool evaluated = false;
};
Result<PlacedAssemblyText> placed_assembly_text(const std::string& model,
                                                const PlacedAssemblyOptions& run,
                                                const std::string& level,
                                                const perception::ObjectRecogniserOptions& options,
                                                bool json, const EvaluationProgress& progress);

}  // namespace werkbank::eval
