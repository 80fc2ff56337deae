#pragma once
// Hand-built object hypotheses for the tests of voting, the geometry rules and the judgement
// (object_rules_test.cpp, object_judgement_test.cpp): a square area of half side `half` around
// `centre`, its hull the square, voted from `evidences`.
#include <string>
#include <utility>
#include <vector>

#include "werkbank/perception/objects/object_rules.hpp"

namespace werkbank::perception::object_test {

inline ObjectHypothesis area(std::string colour, cv::Point2d centre, double half,
                             std::vector<std::pair<std::string, double>> evidences,
                             int independent_area = -1) {
  ObjectHypothesis h;
  h.colour = std::move(colour);
  h.centre = centre;
  h.box = cv::Rect(cv::Point(static_cast<int>(centre.x - half), static_cast<int>(centre.y - half)),
                   cv::Point(static_cast<int>(centre.x + half), static_cast<int>(centre.y + half)));
  h.hull = {h.box.tl(), cv::Point(h.box.br().x, h.box.y), h.box.br(),
            cv::Point(h.box.x, h.box.br().y)};
  h.independent_area = independent_area;
  h.evidences = std::move(evidences);
  vote(h);
  return h;
}

}  // namespace werkbank::perception::object_test
