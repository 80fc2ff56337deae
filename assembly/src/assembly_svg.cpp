// Assemblies as SVG pictures (assembly_svg.hpp).
#include "werkbank/assembly/assembly_svg.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::assembly {
namespace {

// How a part type looks beside a horizontal bolt: its width along the bolt and its height
// across it (pixels at scale 1).
struct Look {
  double along = 10, across = 24;
};

Look look_of(const std::string& type) {
  static const std::map<std::string, Look> looks = {
      {"bar3", {8, 34}},         {"bar5", {8, 50}},       {"bar7", {8, 66}},
      {"felly", {8, 46}},        {"socket", {14, 20}},    {"ring", {4, 24}},
      {"cube", {22, 22}},        {"rhomb-nut", {12, 26}}, {"round-bolt", {12, 20}},
      {"hexagon-bolt", {12, 20}}};
  const auto it = looks.find(type);
  return it == looks.end() ? Look{} : it->second;
}

bool is_bolt(const Part& p) {
  return p.type == "round-bolt" || p.type == "hexagon-bolt" || p.type == "bolt";
}

std::string n(double v) { return core::format_number(v); }

constexpr double kRow = 70;    // height of one bolt row
constexpr double kMargin = 8;  // around the drawing
constexpr double kGap = 3;     // between parts on a bolt
constexpr double kHead = 12;   // a bolt head's width

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string_view colour_css(std::string_view colour) {
  static const std::map<std::string_view, std::string_view> colours = {
      {"red", "#d62728"},    {"yellow", "#f2c500"}, {"blue", "#1f5fbf"},  {"green", "#2ca02c"},
      {"orange", "#ff7f0e"}, {"wood", "#c8a165"},   {"ivory", "#f3ecd2"}, {"purple", "#7b3fa0"}};
  const auto it = colours.find(colour);
  return it == colours.end() ? std::string_view("#999999") : it->second;
}

std::string assembly_svg(const Assembly& a, const AssemblySvgOptions& options) {
  const auto& parts = a.parts();
  // Rows: the liaison lines, or the single part on its own.
  std::vector<std::vector<int>> rows = a.lines();
  if (rows.empty()) rows.push_back({0});
  std::map<int, int> occurrences;
  for (const auto& row : rows)
    for (int p : row) ++occurrences[p];
  std::map<int, int> numbers;  // part index -> its number in the picture (shared parts)
  for (const auto& [p, count] : occurrences)
    if (count > 1) numbers.emplace(p, static_cast<int>(numbers.size()) + 1);

  std::ostringstream body;
  double width = 0;
  std::map<int, std::vector<std::pair<double, double>>> placed;  // shared part -> centres
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double cy = kMargin + kRow * (static_cast<double>(r) + 0.5);
    double x = kMargin;
    const auto& row = rows[r];
    // The bolt's shaft runs under every part on it.
    double shaft = kHead;
    for (std::size_t i = 1; i < row.size(); ++i) shaft += look_of(parts[row[i]].type).along + kGap;
    shaft += 6;
    const bool row_has_bolt = is_bolt(parts[row[0]]);
    if (row_has_bolt)
      body << "<rect class=\"shaft\" x=\"" << n(x + kHead - 1) << "\" y=\"" << n(cy - 3)
           << "\" width=\"" << n(shaft - kHead + 1) << "\" height=\"6\" fill=\"#b0b0b0\" "
           << "stroke=\"#555\" stroke-width=\"0.5\"/>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      const Part& part = parts[row[i]];
      const std::string fill(colour_css(part.colour));
      const Look look = look_of(part.type);
      body << "<g class=\"part\" data-part=\"" << xml_escape(to_string(part)) << "\"><title>"
           << xml_escape(to_string(part)) << "</title>";
      const std::string style = "fill=\"" + fill + "\" stroke=\"#333\" stroke-width=\"1\"";
      double centre = x + look.along / 2;
      if (i == 0 && row_has_bolt) {
        centre = x + kHead / 2;
        if (part.type == "hexagon-bolt") {
          const double h = look.across / 2;
          body << "<polygon points=\"" << n(x) << "," << n(cy - h / 2) << " " << n(x + kHead / 2)
               << "," << n(cy - h) << " " << n(x + kHead) << "," << n(cy - h / 2) << " "
               << n(x + kHead) << "," << n(cy + h / 2) << " " << n(x + kHead / 2) << ","
               << n(cy + h) << " " << n(x) << "," << n(cy + h / 2) << "\" " << style << "/>";
        } else {
          body << "<path d=\"M" << n(x + kHead) << "," << n(cy - look.across / 2) << " A"
               << n(kHead) << "," << n(look.across / 2) << " 0 0 0 " << n(x + kHead) << ","
               << n(cy + look.across / 2) << " Z\" " << style << "/>";
        }
        x += kHead + kGap;
      } else if (part.type == "rhomb-nut") {
        const double h = look.across / 2, w = look.along / 2;
        body << "<polygon points=\"" << n(x + w) << "," << n(cy - h) << " " << n(x + 2 * w) << ","
             << n(cy) << " " << n(x + w) << "," << n(cy + h) << " " << n(x) << "," << n(cy) << "\" "
             << style << "/>";
        x += look.along + kGap;
      } else {
        const double rx = part.type == "felly" ? 4 : (part.type == "socket" ? 2 : 1);
        body << "<rect x=\"" << n(x) << "\" y=\"" << n(cy - look.across / 2) << "\" width=\""
             << n(look.along) << "\" height=\"" << n(look.across) << "\" rx=\"" << n(rx) << "\" "
             << style << "/>";
        if (part.type == "cube")  // the threaded hole the bolt goes into
          body << "<circle cx=\"" << n(x + look.along / 2) << "\" cy=\"" << n(cy)
               << "\" r=\"3\" fill=\"#333\"/>";
        x += look.along + kGap;
      }
      if (auto it = numbers.find(row[i]); it != numbers.end()) {
        placed[row[i]].push_back({centre, cy});
        if (options.numbers)
          body << "<text x=\"" << n(centre) << "\" y=\"" << n(cy - kRow / 2 + 9)
               << "\" font-size=\"9\" text-anchor=\"middle\" fill=\"#333\">" << it->second
               << "</text>";
      }
      body << "</g>";
    }
    width = std::max({width, x, row_has_bolt ? kMargin + shaft : 0.0});
  }
  // A part on several bolts: its occurrences joined.
  for (const auto& [p, centres] : placed)
    for (std::size_t i = 1; i < centres.size(); ++i)
      body << "<line class=\"shared\" x1=\"" << n(centres[i - 1].first) << "\" y1=\""
           << n(centres[i - 1].second + 14) << "\" x2=\"" << n(centres[i].first) << "\" y2=\""
           << n(centres[i].second - 14) << "\" stroke=\"#333\" stroke-dasharray=\"3,2\"/>";
  width += kMargin;
  const double height = 2 * kMargin + kRow * static_cast<double>(rows.size());
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"assembly\" width=\""
      << n(width * options.scale) << "\" height=\"" << n(height * options.scale)
      << "\" viewBox=\"0 0 " << n(width) << " " << n(height) << "\"><title>"
      << xml_escape(a.notation()) << "</title>" << body.str() << "</svg>";
  return svg.str();
}

Result<std::string> assembly_svg(std::string_view notation, const AssemblySvgOptions& options) {
  auto parsed = parse_assembly(notation);
  if (!parsed) return parsed.error();
  return assembly_svg(parsed.value(), options);
}

}  // namespace werkbank::assembly
