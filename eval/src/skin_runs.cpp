// The skin tables and fits of `werkbank skin eval|pixels|fit|locus`.
#include "werkbank/eval/skin_runs.hpp"

#include <filesystem>
#include <ostream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/skin_evaluation.hpp"
#include "werkbank/eval/skin_fitting.hpp"

namespace werkbank::eval {

namespace fs = std::filesystem;
using perception::SkinLocus;
using perception::SkinModel;
using perception::SkinOptions;

namespace {

Result<SkinOptions> load_options(const std::string& file) {
  return SkinOptions::load_file(file.empty() ? data_file("skin/options.json") : fs::path(file));
}

Result<SkinModel> load_model(const std::string& file) {
  return SkinModel::load_file(file.empty() ? data_file("skin/global-model.json") : fs::path(file));
}

// Tells `note` a failed result's error; true when it failed.
template <typename T>
bool failed(const Result<T>& result, const Progress& note) {
  if (result) return false;
  note(result.error().message);
  return true;
}

}  // namespace

int evaluate_skin_photos(const SkinPhotoRun& a, std::ostream& out, std::ostream& log,
                         const Progress& note, const Advance& advance) {
  auto options = load_options(a.options);
  if (failed(options, note)) return 1;
  if (a.init != "face" && a.init != "global") {
    note("--init must be face or global, got '" + a.init + "'");
    return 2;
  }
  auto split = parse_photo_split(a.split);
  if (failed(split, note)) return 2;
  auto global = load_model(a.model);
  if (failed(global, note)) return 1;
  PhotoEvaluationOptions o;
  if (a.baseline != "none") {
    auto baseline = SkinModel::load_file(a.baseline.empty() ? data_file("skin/gaussian-uci.json")
                                                            : fs::path(a.baseline));
    if (failed(baseline, note)) return 1;
    o.baseline = *baseline;
  }
  o.images = a.images;
  o.masks = a.masks;
  o.init = a.init;
  o.ramp = a.ramp;
  o.max_images = a.max_images;
  o.max_side = a.max_side;
  o.split = *split;
  o.options = *options;
  o.global = *global;
  std::ostream& table = a.json ? log : out;
  table << format_photo_header(a.init, a.ramp, o.baseline.has_value()) << std::flush;
  auto report = evaluate_photos(o, [&](const PhotoRow& row, int done, int total) {
    table << format_photo_row(row, a.ramp, o.baseline.has_value()) << std::flush;
    if (advance) advance(done, total);
  });
  if (failed(report, note)) return 1;
  for (const auto& s : report->skipped) note(s + ", skipped");
  table << format_photo_summary(*report);
  if (a.json) out << photo_summary_json(*report, *split);
  return 0;
}

int evaluate_skin_pixels(const SkinPixelRun& a, std::ostream& out, std::ostream& log,
                         const Progress& note) {
  auto options = load_options(a.options);
  if (failed(options, note)) return 1;
  PixelTableOptions o;
  o.file = a.file;
  if (!a.locus.empty()) {
    auto fitted = SkinLocus::load_file(a.locus);
    if (failed(fitted, note)) return 1;
    o.fitted = *fitted;
    o.fitted_name = fs::path(a.locus).filename().string();
  }
  o.options = *options;
  if (auto g = load_model(a.model); g)
    o.global = *g;
  else
    note(g.error().message + " (row skipped)");
  auto table = evaluate_pixel_models(o);
  if (failed(table, note)) return 1;
  out << format_pixel_table(*table);
  log << pixel_table_json_lines(*table);
  return 0;
}

int fit_skin_model(const SkinModelFit& a, std::ostream& out, std::ostream& log,
                   const Progress& note) {
  auto split = load_pixel_split(a.file);
  auto options = load_options(a.options);
  if (!split || !options) {
    note(!split ? split.error().message : options.error().message);
    return 1;
  }
  if (a.kind != "mixture" && a.kind != "unimodal") {
    note("--kind must be mixture or unimodal");
    return 2;
  }
  auto model = fit_global_skin_model(split->first, *options, a.kind, a.components,
                                     fs::path(a.file).filename().string());
  if (failed(model, note)) return 1;
  if (a.out.empty()) {
    out << model->to_json_text();
  } else if (auto s = model->save_file(a.out); !s) {
    note(s.error().message);
    return 1;
  } else {
    log << "wrote " << a.out << "\n";
  }
  return 0;
}

namespace {

int fit_locus(const SkinLocusRun& a, std::ostream& out, const Progress& note) {
  auto split = load_pixel_split(a.fit);
  if (failed(split, note)) return 1;
  auto fit = fit_skin_locus_on(split->first, a.fraction, fs::path(a.fit).filename().string());
  if (failed(fit, note)) return 1;
  out << "enclosed: " << fit->enclosed << " of " << fit->pixels << " skin pixels (tail "
      << fit->tail << ")\n";
  if (a.out.empty()) {
    out << fit->locus.to_json_text();
  } else if (auto s = fit->locus.save_file(a.out); !s) {
    note(s.error().message);
    return 1;
  } else {
    out << "wrote " << a.out << "\n";
  }
  return 0;
}

}  // namespace

int run_skin_locus(const SkinLocusRun& a, std::ostream& out, const Progress& note) {
  if (!a.fit.empty()) return fit_locus(a, out, note);
  auto locus = a.locus == "thesis"
                   ? Result<SkinLocus>(SkinLocus::thesis())
                   : SkinLocus::load_file(a.locus.empty() ? data_file("skin/locus-uci.json")
                                                          : fs::path(a.locus));
  if (failed(locus, note)) return 1;
  out << describe_locus(*locus);
  if (a.test.empty()) return 0;
  auto pixels = load_uci_pixels(a.test);
  if (failed(pixels, note)) return 1;
  out << locus_test_line(*locus, *pixels);
  return 0;
}

}  // namespace werkbank::eval
