#pragma once
// Labelled table images for training and evaluating the object recogniser: Pascal VOC XML
// (labelImg, `werkbank sim table`) or YOLO txt labels. A class is "TYPE COLOUR" ("2x4 red",
// "round-bolt red") or a catalogue token "COLOUR-TYPE" ("red-round-bolt").
//
//   auto set = read_labelled_images("photos/", "photos/");   // NNN.jpg + NNN.xml (or NNN.txt)
//   for (const auto& image : *set) image.objects[0].type;     // "2x4"
//
// YOLO: one `CLASS CX CY W H` line per object (normalised to the image); the class names,
// one per line, in `classes.txt` (or `obj.names`) of the labels folder.

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::perception {

struct LabelledObject {
  std::string type, colour;
  cv::Rect box;            // image pixels as stored (EXIF orientation ignored)
  bool difficult = false;  // VOC <difficult>1: neither a hit nor a miss in evaluation
};

struct LabelledImage {
  std::filesystem::path image;
  std::vector<LabelledObject> objects;
};

struct ObjectClass {
  std::string type, colour;
};
// "2x4 red" → {2x4, red}; "red-round-bolt" → {round-bolt, red} when the word before the first
// '-' is one of `colours` (the catalogue's); nullopt when neither form fits.
std::optional<ObjectClass> parse_object_class(std::string_view name,
                                              const std::vector<std::string>& colours = {});

// One VOC annotation; `source` names it in errors ("a.xml: object 2 has no <bndbox>").
Result<std::vector<LabelledObject>> parse_voc_xml(std::string_view xml, std::string_view source,
                                                  const std::vector<std::string>& colours = {});
// One YOLO label file of an image of the given size.
Result<std::vector<LabelledObject>> parse_yolo_txt(std::string_view text, std::string_view source,
                                                   const std::vector<std::string>& class_names,
                                                   cv::Size image_size,
                                                   const std::vector<std::string>& colours = {});

// Every image (.png, .jpg, .jpeg, .bmp) of `images` with a label file of the same base name
// in `labels` (.xml first, else .txt), sorted by name. Images without labels are skipped; a
// broken label file is an error naming it.
Result<std::vector<LabelledImage>> read_labelled_images(const std::filesystem::path& images,
                                                        const std::filesystem::path& labels);

// Intersection over union of two boxes (0 when both are empty): the match criterion of
// training (a region labelled by the box it overlaps at >= 0.5) and of evaluation.
double box_iou(const cv::Rect& a, const cv::Rect& b);

// Reads an image as stored (IMREAD_IGNORE_ORIENTATION: labels refer to the stored pixels).
cv::Mat read_image_as_stored(const std::filesystem::path& path);

}  // namespace werkbank::perception
