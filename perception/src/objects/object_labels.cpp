// Pascal VOC and YOLO labels of table images (object_labels.hpp).
#include "werkbank/perception/objects/object_labels.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace werkbank::perception {
namespace {

// The largest pixel coordinate a VOC box may have.
constexpr double kMaxCoordinate = 1e6;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// The text of the first <tag>…</tag> in `xml` at or after `from`; nullopt when absent.
std::optional<std::string> xml_element(std::string_view xml, std::string_view tag,
                                       std::size_t from = 0, std::size_t* end = nullptr) {
  std::string open = "<", close = "</";
  open.append(tag).append(">");
  close.append(tag).append(">");
  const auto b = xml.find(open, from);
  if (b == std::string_view::npos) return std::nullopt;
  const auto e = xml.find(close, b + open.size());
  if (e == std::string_view::npos) return std::nullopt;
  if (end) *end = e + close.size();
  return std::string(xml.substr(b + open.size(), e - b - open.size()));
}

std::optional<double> voc_number(const std::optional<std::string>& s) {
  if (!s) return std::nullopt;
  try {
    std::size_t used = 0;
    const std::string t = trim(*s);
    const double v = std::stod(t, &used);
    if (used != t.size()) return std::nullopt;
    return v;
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<ObjectClass> parse_object_class(std::string_view name,
                                              const std::vector<std::string>& colours) {
  const std::string n = trim(name);
  if (const auto space = n.rfind(' '); space != std::string::npos) {
    ObjectClass c{trim(n.substr(0, space)), trim(n.substr(space + 1))};
    if (!c.type.empty() && !c.colour.empty()) return c;
  }
  if (const auto dash = n.find('-'); dash != std::string::npos && dash > 0) {
    ObjectClass c{n.substr(dash + 1), n.substr(0, dash)};
    if (!c.type.empty() &&
        (colours.empty() || std::find(colours.begin(), colours.end(), c.colour) != colours.end()))
      return c;
  }
  return std::nullopt;
}

Result<std::vector<LabelledObject>> parse_voc_xml(std::string_view xml, std::string_view source,
                                                  const std::vector<std::string>& colours) {
  std::vector<LabelledObject> out;
  std::size_t at = 0, end = 0;
  int index = 0;
  if (!xml_element(xml, "annotation")) return Error{std::string(source) + ": no <annotation>"};
  while (const auto object = xml_element(xml, "object", at, &end)) {
    at = end;
    ++index;
    const std::string where = std::string(source) + ": object " + std::to_string(index);
    const auto name = xml_element(*object, "name");
    if (!name) return Error{where + " has no <name>"};
    const auto cls = parse_object_class(*name, colours);
    if (!cls)
      return Error{where + ": class '" + trim(*name) +
                   "' is neither 'TYPE COLOUR' nor 'COLOUR-TYPE'"};
    const auto box = xml_element(*object, "bndbox");
    if (!box) return Error{where + " has no <bndbox>"};
    const auto x0 = voc_number(xml_element(*box, "xmin")),
               y0 = voc_number(xml_element(*box, "ymin")),
               x1 = voc_number(xml_element(*box, "xmax")),
               y1 = voc_number(xml_element(*box, "ymax"));
    if (!x0 || !y0 || !x1 || !y1)
      return Error{where + ": <bndbox> needs numeric xmin, ymin, xmax, ymax"};
    // Pixel coordinates of an image; a larger or non-finite value (nan, 1e300) would not fit
    // the box's integers (tests/fuzz/regressions/labels/).
    for (const double v : {*x0, *y0, *x1, *y1})
      if (!(std::abs(v) <= kMaxCoordinate))
        return Error{where + ": <bndbox> coordinate " + std::to_string(v) +
                     " is not a pixel position (|value| <= 1000000)"};
    if (*x1 < *x0 || *y1 < *y0) return Error{where + ": <bndbox> has xmax < xmin or ymax < ymin"};
    LabelledObject o;
    o.type = cls->type;
    o.colour = cls->colour;
    o.box = cv::Rect(cv::Point(static_cast<int>(*x0), static_cast<int>(*y0)),
                     cv::Point(static_cast<int>(*x1) + 1, static_cast<int>(*y1) + 1));
    o.difficult = voc_number(xml_element(*object, "difficult")).value_or(0) != 0;
    out.push_back(o);
  }
  return out;
}

Result<std::vector<LabelledObject>> parse_yolo_txt(std::string_view text, std::string_view source,
                                                   const std::vector<std::string>& class_names,
                                                   cv::Size size,
                                                   const std::vector<std::string>& colours) {
  std::vector<LabelledObject> out;
  std::istringstream in{std::string(text)};
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (trim(line).empty()) continue;
    const std::string where = std::string(source) + ":" + std::to_string(n);
    std::istringstream f(line);
    int cls = -1;
    double cx, cy, w, h;
    if (!(f >> cls >> cx >> cy >> w >> h))
      return Error{where + ": expected 'CLASS CX CY W H', got '" + trim(line) + "'"};
    // YOLO's numbers are fractions of the image; a negative size made a box of negative width
    // and a huge or non-finite one overflowed the box's integers (tests/fuzz/regressions/labels/).
    if (!(cx >= 0 && cx <= 1 && cy >= 0 && cy <= 1 && w >= 0 && w <= 1 && h >= 0 && h <= 1))
      return Error{where + ": CX CY W H must be fractions of the image in [0, 1], got '" +
                   trim(line) + "'"};
    if (cls < 0 || cls >= static_cast<int>(class_names.size()))
      return Error{where + ": class " + std::to_string(cls) + " is not in the class list (" +
                   std::to_string(class_names.size()) + " names)"};
    const auto c = parse_object_class(class_names[static_cast<std::size_t>(cls)], colours);
    if (!c)
      return Error{where + ": class name '" + class_names[static_cast<std::size_t>(cls)] +
                   "' is neither 'TYPE COLOUR' nor 'COLOUR-TYPE'"};
    LabelledObject o;
    o.type = c->type;
    o.colour = c->colour;
    o.box = cv::Rect(static_cast<int>((cx - w / 2) * size.width),
                     static_cast<int>((cy - h / 2) * size.height), static_cast<int>(w * size.width),
                     static_cast<int>(h * size.height));
    out.push_back(o);
  }
  return out;
}

double box_iou(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  const double u = a.area() + b.area() - i;
  return u > 0 ? i / u : 0;
}

cv::Mat read_image_as_stored(const std::filesystem::path& path) {
  return cv::imread(path.string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
}

Result<std::vector<LabelledImage>> read_labelled_images(const std::filesystem::path& images,
                                                        const std::filesystem::path& labels) {
  std::error_code ec;
  if (!std::filesystem::is_directory(images, ec))
    return Error{"not a folder of images: " + images.string()};
  std::vector<std::string> class_names;
  for (const char* list : {"classes.txt", "obj.names"})
    if (std::filesystem::exists(labels / list)) {
      std::istringstream in(read_text(labels / list));
      for (std::string l; std::getline(in, l);)
        if (!trim(l).empty()) class_names.push_back(trim(l));
      break;
    }
  std::vector<LabelledImage> out;
  for (const auto& entry : std::filesystem::directory_iterator(images, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".bmp") continue;
    const auto stem = entry.path().stem().string();
    LabelledImage li;
    li.image = entry.path();
    if (const auto xml = labels / (stem + ".xml"); std::filesystem::exists(xml)) {
      auto objects = parse_voc_xml(read_text(xml), xml.string());
      if (!objects) return objects.error();
      li.objects = std::move(*objects);
    } else if (const auto txt = labels / (stem + ".txt"); std::filesystem::exists(txt)) {
      const cv::Mat img = read_image_as_stored(entry.path());
      if (img.empty()) return Error{"cannot read image " + entry.path().string()};
      auto objects = parse_yolo_txt(read_text(txt), txt.string(), class_names, img.size());
      if (!objects) return objects.error();
      li.objects = std::move(*objects);
    } else {
      continue;
    }
    out.push_back(std::move(li));
  }
  if (ec) return Error{"cannot list " + images.string() + ": " + ec.message()};
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.image.filename() < b.image.filename(); });
  return out;
}

}  // namespace werkbank::perception
