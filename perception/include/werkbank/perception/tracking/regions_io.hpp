#pragma once
// The `regions` stream (docs/streams.md): the skin regions of one
// person-camera frame, as the skin segmentation writes them and the region tracker reads them.
//
//   {"t":0.04,"stream":"regions","regions":[{"cx":64.9,"cy":62.1,"area":240,
//     "bbox":[56,54,17,17],"face":false,"polygon":[[56,60],[60,54],…]}]}
//
// Per region: centre of mass, area (pixels), bounding box x/y/width/height and the face flag;
// a `polygon` (outer contour) or a `pixels` list may follow — the tracker splits merged
// regions by them (Fig. 5.2); without either the bounding box stands in. The skin
// segmentation also writes its region features (compactness, eccentricity, moving) and per
// frame the image name, the image's width and height (which give the tracker's hand scores)
// and training pixels; readers ignore fields they do not know.
//
//   core::JsonLinesReader reader(input.stream(), input.name());
//   while (reader.next(line)) {
//     auto parsed = parse_regions_line(line);
//     if (!parsed) { reader.report(parsed.error().message); continue; }
//     if (!*parsed) { /* a line of another stream: pass it on */ continue; }
//     tracker.step((*parsed)->regions);
//   }

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"

namespace werkbank::perception {

struct SkinFrame;  // skin_segmenter.hpp: only regions_frame() reads one (no OpenCV here)

// Features of a skin region beyond what the tracker reads (p. 85); written when known.
struct RegionShape {
  double compactness = 0.0;
  double eccentricity = 0.0;
  bool moving = false;
};

struct RegionsFrame {
  double t = 0.0;
  std::vector<TrackerRegion> regions;
  std::vector<RegionShape> shapes;  // empty, or one per region
  std::string frame;                // the source image's name, or ""
  int training_pixels = -1;         // pixels the skin model was updated with; -1 unknown
  std::string note;                 // why a frame has no regions (e.g. no face found yet)
  int width = 0, height = 0;        // the image's size in pixels; 0 unknown
};

std::string to_json_line(const RegionsFrame& frame);

// One line: a regions frame, nullopt for a valid line of another stream (it has a "stream"
// other than "regions", or an "event"), or an error saying what is wrong (no line number).
// A line without "stream" but with "regions" is read as a regions frame. Pixels are filled
// from the polygon when the line has a polygon and no pixel list.
Result<std::optional<RegionsFrame>> parse_regions_line(std::string_view line);

// The regions stream's record of one segmented frame (centres rounded to 1/1000 pixel): the
// frame a reader of its line gets back, pixels filled from the polygon, so a stage that takes
// it directly (the Workbench) and one that reads its line (`werkbank track -`) track alike.
RegionsFrame regions_frame(const SkinFrame& frame, const std::string& name = "");

// The pixels inside a closed polygon (its border included).
std::vector<std::pair<int, int>> polygon_pixels(const std::vector<std::pair<int, int>>& polygon);

}  // namespace werkbank::perception
