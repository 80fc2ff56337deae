#pragma once
// TablePainter: a picture of the scene's table contents for a viewer when the table camera
// delivers recognition results but no image (`werkbank serve --sim`): the web view shows it
// with a box round each part. Declared here, on the Workbench's floor, so that the view
// (web/) needs no renderer: scenarios/ paints it with sim/'s table camera and app/ hands it
// to the view.
//
//   const auto picture = painter.paint(workbench.scene().table);
//   for (const auto& part : picture.parts) draw(part.box);

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::pipeline {

struct TablePicture {
  // One drawn part: the scene id of the table item it belongs to ("p3", "a1": an assembly's
  // parts are drawn one by one), its colour-type and its box in the image (empty when it lies
  // outside).
  struct Part {
    std::string id;
    std::string label;
    cv::Rect box;
  };
  cv::Mat image;  // CV_8UC3 BGR
  std::vector<Part> parts;
};

class TablePainter {
 public:
  virtual ~TablePainter() = default;
  virtual TablePicture paint(const std::vector<reasoning::TableItem>& table) const = 0;
  // The image position (u, v in pixels) of a table position.
  virtual std::array<double, 2> pixel(const reasoning::TablePosition& position) const = 0;
};

}  // namespace werkbank::pipeline
