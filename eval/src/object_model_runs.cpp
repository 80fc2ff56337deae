#include "werkbank/eval/object_model_runs.hpp"

#include <fstream>
#include <iostream>

namespace werkbank::eval {

Result<std::string> train_object_model(const std::string& images, const std::string& labels,
                                       const std::string& out,
                                       const perception::ObjectRecogniserOptions& options,
                                       const std::function<void(int, int)>& progress) {
  auto set = read_labelled_folder(images, labels);
  if (!set) return set.error();
  auto model = perception::ObjectRecogniser::train(*set, options, progress);
  if (!model) return model.error();
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(out).parent_path(), ec);
  if (auto ok = model->save(out); !ok) return ok.error();
  return "trained on " + std::to_string(set->size()) +
         " images: " + std::to_string(model->colours().size()) + " colours, " +
         std::to_string(model->types().size()) + " types; wrote " + out;
}

Status detect_objects(const DetectionFiles& files, const DetectionOutput& output,
                      const perception::ObjectRecogniserOptions& options,
                      std::ostream& standard_out, std::ostream& problems) {
  auto model = perception::ObjectRecogniser::load(files.model, options);
  if (!model) return model.error();
  auto source = perception::FrameSource::open(files.input);
  if (!source) return source.error();
  std::ofstream file;
  if (files.out != "-") file.open(files.out);
  recognise_frames(*model, source.value(), output, files.out == "-" ? standard_out : file);
  for (const auto& p : source.value().take_problems()) problems << p << "\n";
  return ok_status();
}

Result<PlacedAssemblyText> placed_assembly_text(const std::string& model_file,
                                                const PlacedAssemblyOptions& o,
                                                const std::string& level,
                                                const perception::ObjectRecogniserOptions& options,
                                                bool json, const EvaluationProgress& progress) {
  auto model = perception::ObjectRecogniser::load(model_file, options);
  if (!model) return model.error();
  const auto run = evaluate_placed_assemblies(*model, o, progress);
  return PlacedAssemblyText{
      json ? placed_assemblies_json(run, options) + "\n"
           : format_placed_assembly_report(run, level, o.seed, model_file, options),
      run.placements > 0};
}

}  // namespace werkbank::eval
