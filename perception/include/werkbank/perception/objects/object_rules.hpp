#pragma once
// The object hypotheses of table-image recognition, their voting and the geometry rules of
// thesis p. 38 that prune impossible results:
//
//   rule 1: a bolt cannot contain another element   (bolt_contains_element)
//   rule 2: a hole of a bar cannot contain more than one bolt   (bolts_in_holes)
//
// A pruned hypothesis falls back to its best vote that the rules allow (or is dropped when it
// has none). Voting (p. 38, §7.3): evidences per type are summed; the most votes wins; a tie
// goes to the type whose first evidence came first (the thesis's hybrid recogniser before the
// focus-point classifier).
//
//   ObjectHypothesis h;  h.colour = "blue";
//   h.evidences = {{"round-bolt", 1.0}, {"cube", 1.0}};
//   vote(h);                       // h.type == "round-bolt" (the tie goes to the first)
//   add_expectations(h, {{"cube", "blue"}}, 1.0);
//   vote(h);                       // h.type == "cube" (§7.3, Fig. 7.8)

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace werkbank::perception {

struct Expectation;

struct ObjectHypothesis {
  std::string type, colour;        // after voting
  double confidence = 0;           // the winning vote's share of all votes
  cv::Rect box;                    // image pixels
  cv::Point2d centre;              // image pixels
  std::vector<cv::Point> hull;     // convex hull of the area, image pixels
  std::vector<cv::Point2d> holes;  // centres of the holes inside the area (bars: bolt holes)
  double hole_radius = 0;          // mean radius of those holes, pixels
  std::vector<std::pair<std::string, double>> evidences;  // type, weight, in arrival order
  int independent_area = -1;  // which independent area of the hierarchy it lies in
};

// The evidences summed per type, in the order of each type's first evidence, and the total of
// all; types in `forbidden` are left out of both.
struct VoteSums {
  std::vector<std::pair<std::string, double>> sums;
  double total = 0;
};
VoteSums vote_sums(const ObjectHypothesis& hypothesis,
                   const std::vector<std::string>& forbidden = {});

// Sums the evidences per type and sets type and confidence; types in `forbidden` cannot win.
// Returns false when no allowed type has a vote.
bool vote(ObjectHypothesis& hypothesis, const std::vector<std::string>& forbidden = {});

// §7.3: one evidence of weight `weight` for each expected part of the hypothesis's colour.
void add_expectations(ObjectHypothesis& hypothesis, const std::vector<Expectation>& expected,
                      double weight);

// Whether a type name is a bolt or a bar ("round-bolt", "hexagon-bolt"; "bar3", …).
bool is_bolt_type(const std::string& type);
bool is_bar_type(const std::string& type);

// Rule 1: `bolt`'s area contains `other`'s centre.
bool bolt_contains_element(const ObjectHypothesis& bolt, const ObjectHypothesis& other);
// Rule 2: for every hole of every bar, the indices of the bolts whose centre lies in it.
std::vector<std::vector<int>> bolts_in_holes(const ObjectHypothesis& bar,
                                             const std::vector<ObjectHypothesis>& all);

// Applies both rules until nothing changes: a bolt that contains another element is re-voted
// without the bolt types; of several bolts in one hole the most confident keeps its label and
// the others are re-voted without bolts. Hypotheses left without an allowed vote are removed.
// Returns the number of hypotheses changed or removed.
int apply_geometry_rules(std::vector<ObjectHypothesis>& hypotheses);

}  // namespace werkbank::perception
