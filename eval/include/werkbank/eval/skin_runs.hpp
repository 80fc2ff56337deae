#pragma once
// What `werkbank skin eval|pixels|fit|locus` do (thesis Ch. 4): the photo table against
// ground-truth masks, the pixel models on a UCI-format file, fitting a global skin model or a
// skin locus, and showing or testing a locus. Each returns its exit code: 0, 1 after a
// message through `note` (a file that cannot be read or written), 2 for a bad option value.
// Tables and models go to `out`, what goes beside them (the JSON lines of the pixel table,
// "wrote FILE" of fit, the photo table under --json) to `log`.
//
//   SkinPhotoRun run;
//   run.images = "photos";
//   run.masks = "masks";
//   int code = evaluate_skin_photos(run, std::cout, std::clog, note, {});

#include <functional>
#include <iosfwd>
#include <string>

#include "werkbank/eval/action_tables.hpp"

namespace werkbank::eval {

// How far a run is: `done` of `total`.
using Advance = std::function<void(int done, int total)>;

// Files are "" for data/skin/'s defaults (options.json, global-model.json, locus-uci.json).
struct SkinPhotoRun {
  std::string images, masks;  // photos; masks of the same base names
  std::string init = "face";  // face (adaptive) or global (static)
  std::string model, options;
  std::string baseline;  // "" = data/skin/gaussian-uci.json, "none" = no baseline
  std::string split = "all";
  int ramp = 0;  // frames of a lighting ramp per image (0 = single photos)
  int max_images = 0;
  int max_side = 0;
  bool json = false;  // one JSON summary on `out`, the table on `log`
};
int evaluate_skin_photos(const SkinPhotoRun& run, std::ostream& out, std::ostream& log,
                         const Progress& note, const Advance& advance);

struct SkinPixelRun {
  std::string file, locus, model, options;  // a UCI-format pixel file
};
int evaluate_skin_pixels(const SkinPixelRun& run, std::ostream& out, std::ostream& log,
                         const Progress& note);

struct SkinModelFit {
  std::string file, out;  // out: "" = the model on `out`
  std::string kind = "mixture", options;
  int components = 0;  // M; 0: the options file's
};
int fit_skin_model(const SkinModelFit& run, std::ostream& out, std::ostream& log,
                   const Progress& note);

struct SkinLocusRun {
  std::string fit, out;  // fit a locus to the skin pixels of this UCI file, write it to out
  std::string locus;     // or show this locus ("thesis": the thesis's)
  std::string test;      // and its share of skin and non-skin inside on this UCI file
  double fraction = 0.95;
};
int run_skin_locus(const SkinLocusRun& run, std::ostream& out, const Progress& note);

}  // namespace werkbank::eval
