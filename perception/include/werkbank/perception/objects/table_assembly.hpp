#pragma once
// Syntactic assembly recognition on table images (thesis p. 39-40, §7.2): the objects the
// table camera recognised in one assembly's region, mapped to the image geometry of
// `assembly::recognise` (assembly/recognition.hpp), and recognised as a liaison graph — the
// visual structure that fusion completes with the process structure.
//
// The camera looks down on the table, so the mapping is 2.5D. What each recognised object
// gives, from its convex hull, its centre and the holes found inside it (nothing else: no
// truth, no scene description):
//   - A bolt whose hull is elongated (the square root of the ratio of the hull's second
//     moments at least `standing_max_elongation`) lies on the table. Its axis is the hull's
//     main axis; the head is the end where the hull is wider (of the hull's points in the
//     outer quarter of each end, the one end whose points lie further from the axis), and the
//     bolt's (x, y) is the hull's extreme point at that end, its axis pointing to the tip.
//   - A bolt whose hull is round is standing (seen as its head only): `standing`, (x, y) the
//     hull's centroid.
//   - A bar: its centre the hull's centroid, shifted along the hull's main axis so that the
//     holes found inside it lie on the hole grid (their mean offset from the nearest grid
//     position); its axis the main axis.
//   - Every other part: one port at the hull's centroid.
//   - The parts under a standing bolt: every other part whose hull contains the head's centre
//     (or lies within axis_tolerance of it). The bolt passes through them there, so a bar's
//     nearest hole is moved under the head (the bar shifted along its axis) and any other
//     part's port is put at the head. Their order along the bolt (`layer`) comes from the
//     grammar and the image: a nut part (the cube, the rhomb nut) ends the bolt, so the nut
//     parts come last; before them the misc parts, the one with the larger seen area first
//     (the part lower in the stack is covered by the ones above). The renderer
//     (sim/table_camera.hpp) stacks one bar over one cube, so only the nut rule is exercised
//     by the evaluation; the area rule is untested beyond the unit test.
// Lengths are in millimetres on the table and turned into image pixels by the calibration's
// `mm_per_pixel`. An object whose type is not in the catalogue is left out (reported).
//
//   TableAssemblyOptions o;                         // the table camera's 0.8 mm per pixel
//   auto r = recognise_table_assembly(objects, o);  // objects: one assembly's detections
//   r->recognition.graph.print();                   // "red-round-bolt - wood-bar3 - blue-cube"

#include <string>
#include <vector>

#include "werkbank/assembly/recognition.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/perception/objects/object_rules.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::perception {

struct TableAssemblyOptions {
  double mm_per_pixel = 0.8;    // the calibration (sim/table_camera.hpp's default camera)
  double hole_pitch_mm = 25.0;  // baufix: the distance of two bar holes
  // How far a port may lie from a lying bolt's axis or a standing bolt's head, mm: 0.3 of the
  // hole pitch, the default of assembly::RecognitionOptions (set from the geometry).
  double axis_tolerance_mm = 7.5;
  // How far along its axis a lying bolt reaches a part's port from its head's outer end: the
  // head's diameter (20 mm), the thread (30 mm) and half a cube (12.5 mm) screwed on its end.
  double bolt_reach_mm = 62.5;
  // A bolt whose hull's elongation (long over short side, >= 1) is below this stands, seen as
  // its head; default 1.25 (its choice: docs/results.md, "Placed assemblies").
  double standing_max_elongation = 1.25;
  Status validate() const;
  // The options of assembly::recognise in image pixels.
  assembly::RecognitionOptions recognition() const;
};

struct TableAssemblyRecognition {
  assembly::Cluster cluster;  // in image pixels; cluster.parts[i] came from objects[from[i]]
  std::vector<int> from;
  assembly::RecognitionResult recognition;  // the visual liaison graph and its description
  std::vector<std::string> report;          // the 2.5D decisions: standing, under, left out
};

// The cluster of the mapping above (and `from`, `report`), without recognition.
Result<TableAssemblyRecognition> table_assembly_cluster(
    const std::vector<ObjectHypothesis>& objects, const TableAssemblyOptions& options = {});

// The mapping, then assembly::recognise on the cluster.
Result<TableAssemblyRecognition> recognise_table_assembly(
    const std::vector<ObjectHypothesis>& objects, const TableAssemblyOptions& options = {});

// The regions of one image's objects that may be assemblies: the groups of objects whose
// hulls overlap or come within 3 pixels of each other (a part covered by another is seen up to
// the other's edge: a bar under the head of the bolt standing in it, a lying bolt's thread
// under a cube), two objects or more each, as indices into `objects`. Parts lying apart are
// no region; parts lying loose side by side are one, and the 2.5D mapping then decides.
std::vector<std::vector<int>> overlapping_objects(const std::vector<ObjectHypothesis>& objects);

// One image's objects as the `table` stream's frame (table_frame) with the visual structures
// of §7.2: a region of overlapping objects whose mapping explains every one of them by one
// structural description becomes a single table object, that assembly (its notation; the mean
// of its parts' positions; the lowest of their confidences). The table objects of any other
// region stay parts. `size` and options.mm_per_pixel: the top-down camera's image.
reasoning::TableFrame table_frame_with_assemblies(const std::vector<ObjectHypothesis>& objects,
                                                  double t, cv::Size size,
                                                  const TableAssemblyOptions& options = {});

}  // namespace werkbank::perception
