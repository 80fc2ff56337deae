// The `regions` stream: writer, reader, and the record of a segmented frame (regions_io.hpp).
#include "werkbank/perception/tracking/regions_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/core/json_problems.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace werkbank::perception {
namespace {

using nlohmann::json;

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

Result<std::vector<std::pair<int, int>>> point_list(const json& j, const std::string& field) {
  if (!j.is_array()) return Error{field + " must be an array of [x,y]"};
  std::vector<std::pair<int, int>> out;
  out.reserve(j.size());
  for (const auto& p : j) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      return Error{field + " must be an array of [x,y]"};
    out.emplace_back(p[0].get<int>(), p[1].get<int>());
  }
  return out;
}

}  // namespace

std::string to_json_line(const RegionsFrame& f) {
  json line;
  line["t"] = f.t;
  line["stream"] = "regions";
  if (!f.frame.empty()) line["frame"] = f.frame;
  json regions = json::array();
  for (size_t i = 0; i < f.regions.size(); ++i) {
    const auto& r = f.regions[i];
    json o{{"cx", round3(r.cx)},
           {"cy", round3(r.cy)},
           {"area", json()},
           {"bbox", {r.x, r.y, r.width, r.height}},
           {"face", r.is_face}};
    // Pixel counts are whole numbers: 240, not 240.0 (the line of docs/streams.md).
    if (r.area == std::floor(r.area) && std::abs(r.area) < 1e15)
      o["area"] = static_cast<long long>(r.area);
    else
      o["area"] = r.area;
    if (i < f.shapes.size()) {
      o["compactness"] = round3(f.shapes[i].compactness);
      o["eccentricity"] = round3(f.shapes[i].eccentricity);
      o["moving"] = f.shapes[i].moving;
    }
    if (!r.polygon.empty()) {
      json poly = json::array();
      for (const auto& [x, y] : r.polygon) poly.push_back({x, y});
      o["polygon"] = poly;
    } else if (!r.pixels.empty()) {
      json px = json::array();
      for (const auto& [x, y] : r.pixels) px.push_back({x, y});
      o["pixels"] = px;
    }
    regions.push_back(o);
  }
  line["regions"] = regions;
  if (f.training_pixels >= 0) line["training_pixels"] = f.training_pixels;
  if (f.width > 0 && f.height > 0) {
    line["width"] = f.width;
    line["height"] = f.height;
  }
  if (!f.note.empty()) line["note"] = f.note;
  return line.dump();
}

Result<std::optional<RegionsFrame>> parse_regions_line(std::string_view text) {
  using Parsed = Result<std::optional<RegionsFrame>>;
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    return Parsed::failure("not valid JSON (" + core::json_library_words(e.what()) + ")");
  }
  if (!j.is_object()) return Parsed::failure("not a JSON object");
  if (!j.contains("t") || !j["t"].is_number()) return Parsed::failure("no numeric \"t\"");
  const bool regions_stream = j.value("stream", "") == "regions";
  if (!regions_stream && (j.contains("stream") || j.contains("event") || !j.contains("regions")))
    return std::optional<RegionsFrame>();
  RegionsFrame f;
  f.t = j["t"].get<double>();
  if (j.contains("frame") && j["frame"].is_string()) f.frame = j["frame"].get<std::string>();
  if (j.contains("training_pixels") && j["training_pixels"].is_number_integer())
    f.training_pixels = j["training_pixels"].get<int>();
  if (j.contains("note") && j["note"].is_string()) f.note = j["note"].get<std::string>();
  if (j.contains("width") && j["width"].is_number_integer() && j.contains("height") &&
      j["height"].is_number_integer()) {
    f.width = j["width"].get<int>();
    f.height = j["height"].get<int>();
  }
  if (!j.contains("regions") || !j["regions"].is_array())
    return Parsed::failure("a regions line needs \"regions\":[{\"cx\":…,\"cy\":…}]");
  const json& rs = j["regions"];
  for (size_t i = 0; i < rs.size(); ++i) {
    const std::string field = "region " + std::to_string(i + 1);
    const json& r = rs[i];
    if (!r.is_object()) return Parsed::failure(field + " is not an object");
    if (!r.contains("cx") || !r["cx"].is_number() || !r.contains("cy") || !r["cy"].is_number())
      return Parsed::failure(field + " has no numeric \"cx\" and \"cy\"");
    TrackerRegion tr;
    tr.cx = r["cx"].get<double>();
    tr.cy = r["cy"].get<double>();
    if (r.contains("area")) {
      if (!r["area"].is_number()) return Parsed::failure(field + ": \"area\" must be a number");
      tr.area = r["area"].get<double>();
    }
    if (r.contains("bbox")) {
      const json& b = r["bbox"];
      if (!b.is_array() || b.size() != 4)
        return Parsed::failure(field + ": \"bbox\" must be [x,y,width,height]");
      for (const auto& v : b)
        if (!v.is_number()) return Parsed::failure(field + ": \"bbox\" must be [x,y,width,height]");
      tr.x = b[0].get<int>();
      tr.y = b[1].get<int>();
      tr.width = b[2].get<int>();
      tr.height = b[3].get<int>();
    }
    if (r.contains("face")) {
      if (!r["face"].is_boolean()) return Parsed::failure(field + ": \"face\" must be true/false");
      tr.is_face = r["face"].get<bool>();
    }
    if (r.contains("pixels")) {
      auto px = point_list(r["pixels"], field + ": \"pixels\"");
      if (!px) return Parsed::failure(px.error().message);
      tr.pixels = std::move(px).value();
    }
    if (r.contains("polygon")) {
      auto poly = point_list(r["polygon"], field + ": \"polygon\"");
      if (!poly) return Parsed::failure(poly.error().message);
      tr.polygon = std::move(poly).value();
      if (tr.pixels.empty()) tr.pixels = polygon_pixels(tr.polygon);
    }
    RegionShape shape;
    shape.compactness = r.value("compactness", 0.0);
    shape.eccentricity = r.value("eccentricity", 0.0);
    shape.moving = r.value("moving", false);
    f.shapes.push_back(shape);
    f.regions.push_back(std::move(tr));
  }
  return std::optional<RegionsFrame>(std::move(f));
}

RegionsFrame regions_frame(const SkinFrame& frame, const std::string& name) {
  RegionsFrame f;
  f.t = frame.t;
  f.frame = name;
  f.training_pixels = frame.training_pixels;
  f.width = frame.mask.cols;
  f.height = frame.mask.rows;
  for (const auto& r : frame.regions) {
    TrackerRegion tr;
    tr.cx = round3(r.x);
    tr.cy = round3(r.y);
    tr.area = r.area;
    tr.x = r.box.x;
    tr.y = r.box.y;
    tr.width = r.box.width;
    tr.height = r.box.height;
    tr.is_face = r.face;
    for (const auto& p : r.polygon) tr.polygon.emplace_back(p.x, p.y);
    tr.pixels = polygon_pixels(tr.polygon);  // as parse_regions_line fills them
    f.regions.push_back(std::move(tr));
    f.shapes.push_back({r.compactness, r.eccentricity, r.moving});
  }
  return f;
}

std::vector<std::pair<int, int>> polygon_pixels(const std::vector<std::pair<int, int>>& polygon) {
  std::vector<std::pair<int, int>> out;
  if (polygon.empty()) return out;
  int x0 = polygon[0].first, x1 = x0, y0 = polygon[0].second, y1 = y0;
  for (const auto& [x, y] : polygon) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  std::vector<cv::Point> pts;
  for (const auto& [x, y] : polygon) pts.emplace_back(x - x0, y - y0);
  cv::Mat mask = cv::Mat::zeros(y1 - y0 + 1, x1 - x0 + 1, CV_8U);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255));
  cv::polylines(mask, std::vector<std::vector<cv::Point>>{pts}, true, cv::Scalar(255));
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<std::uint8_t>(y, x)) out.emplace_back(x + x0, y + y0);
  return out;
}

}  // namespace werkbank::perception
