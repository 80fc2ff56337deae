#pragma once
// Syntactic assembly recognition (thesis §2.2.3, p. 39-40; Bauckhage's method): from a
// cluster of recognised parts with image geometry to a structural description.
//
// Geometry model (image coordinates, any unit; lengths in RecognitionOptions):
//   - a bolt: (x, y) is its head, (axis_x, axis_y) points from the head along the thread;
//   - a bar: (x, y) its centre, axis along the bar; hole i lies at centre +
//     (i - (holes-1)/2) * hole_pitch * axis;
//   - every other part: one port at (x, y).
// A part is on a bolt when one of its ports lies within axis_tolerance of the bolt's axis,
// between the head and head + bolt_reach along it; parts are ordered along the bolt by that
// distance (the order of parts on a bolt comes from the geometry), a hole takes one bolt,
// and a bolt's line ends at its first nut that takes all thread (a cube). The liaison graph
// of the lines found is then described with the grammar, starting from a bolt as the
// semantic network does.
//
// 2.5D (a camera looking down on the table): a bolt standing upright is seen as its head only,
// and the parts it passes through lie under the head at the same image position. Such a bolt
// is marked `standing`: a part is on it when one of its ports lies within axis_tolerance of the
// head's (x, y), and the parts are ordered along it by their `layer` (0 the top one), which the
// caller decides from what the image shows (perception/table_assembly.hpp: the grammar's nut
// ends the bolt, occlusion orders the rest). bolt_reach does not apply to a standing bolt.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/liaison.hpp"

namespace werkbank::assembly {

struct RecognisedPart {
  Part part;  // type and colour as recognised (identity optional)
  double x = 0, y = 0;
  double axis_x = 1, axis_y = 0;  // unit direction (bolts: head to tip; bars: along the bar)
  double confidence = 1;
  std::vector<std::pair<double, double>> polygon;  // optional outline; unused when empty
  bool standing = false;  // a bolt standing upright, seen from above as its head (2.5D)
  int layer = 0;          // under a standing bolt: 0 the top part, larger further down
};

struct Cluster {
  std::vector<RecognisedPart> parts;
};

// JSON: {"parts":[{"type":"round-bolt","colour":"red","x":10,"y":20,"axis":[1,0],
// "conf":0.9}, {"type":"hexagon-bolt","x":50,"y":60,"standing":true},
// {"type":"cube","x":50,"y":60,"layer":1}, …]} ("standing" and "layer" are optional). Errors name
// the source, the part index and the field.
Result<Cluster> parse_cluster(std::string_view json_text, std::string_view source = "");

struct RecognitionOptions {
  double hole_pitch = 1.0;      // distance between neighbouring holes of a bar
  double axis_tolerance = 0.3;  // how far a port may lie from a bolt's axis
  double bolt_reach = 3.5;      // how far along its axis a bolt reaches parts
  Status validate() const;
  // {"hole_pitch":…, "axis_tolerance":…, "bolt_reach":…}; missing fields keep defaults.
  static Result<RecognitionOptions> load_file(const std::string& path);
};

struct RecognitionResult {
  LiaisonGraph graph;                     // over the explained parts
  std::optional<Assembly> structure;      // a structural description, when the grammar has one
  std::vector<int> graph_part_to_region;  // graph.parts()[i] came from cluster.parts[...]
  std::vector<int> unexplained;           // indices into cluster.parts no line explains
  std::vector<std::string> report;        // why parts were left out
};

Result<RecognitionResult> recognise(const Cluster& cluster, const RecognitionOptions& options = {});

// A cluster laid out from a known assembly according to the geometry model (used by the
// tests, the demo and `werkbank assembly recognise --layout`); fails for assemblies the
// layout cannot draw without overlaps. Only the part geometry (hole_pitch) of `options` is
// used: a drawing where a part comes to lie near the axis of a bolt it is not on is returned
// as it is (the recogniser may then put it on that bolt).
Result<Cluster> lay_out(const Assembly& assembly, const RecognitionOptions& options = {});

}  // namespace werkbank::assembly
