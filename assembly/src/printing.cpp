// The texts of `werkbank assembly …` and `werkbank catalogue` (printing.hpp).
#include "werkbank/assembly/printing.hpp"

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {

Result<std::vector<Assembly>> describe_text(std::string_view text) {
  std::vector<Assembly> all;
  if (text.find_first_of("([") != std::string_view::npos) {
    auto a = parse_assembly(text);
    if (!a) return a.error();
    all = describe(*a);
  } else {
    auto g = LiaisonGraph::parse(text);
    if (!g) return g.error();
    all = describe(*g);
  }
  if (all.empty())
    return Error{
        "the grammar has no structural description for this liaison graph (a cycle, or "
        "parts that are not one assembly)"};
  return all;
}

std::string cluster_json(const Cluster& c) {
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : c.parts) {
    nlohmann::json j{{"type", p.part.type}, {"x", p.x}, {"y", p.y}};
    if (!p.part.colour.empty()) j["colour"] = p.part.colour;
    j["axis"] = {p.axis_x, p.axis_y};
    if (p.standing) j["standing"] = true;
    if (p.layer != 0) j["layer"] = p.layer;
    parts.push_back(j);
  }
  return nlohmann::json{{"parts", parts}}.dump();
}

std::string recognition_report(const Cluster& cluster, const RecognitionResult& r) {
  std::ostringstream out;
  out << "structure: " << (r.structure ? r.structure->notation() : "(none)") << "\n";
  for (const auto& l : r.graph.line_texts()) out << "liaison: " << l << "\n";
  out << "unexplained:";
  for (int i : r.unexplained) out << " " << i << ":" << to_string(cluster.parts[i].part);
  out << (r.unexplained.empty() ? " none" : "") << "\n";
  for (const auto& line : r.report) out << "# " << line << "\n";
  return out.str();
}

std::string process_text(const ProcessStructure& process, const std::string& indent) {
  std::string out;
  for (std::size_t i = 0; i < process.lines.size(); ++i) {
    const auto& l = process.lines[i];
    out += (i ? indent : "") + l.name + ":";
    for (std::size_t k = 0; k < l.elements.size(); ++k) out += (k ? " - " : " ") + l.elements[k];
    out += "\n";
  }
  return out;
}

std::string catalogue_table(const Catalogue& catalogue) {
  std::ostringstream out;
  out << std::left << std::setw(14) << "type" << std::setw(6) << "role" << std::setw(7) << "holes"
      << std::setw(9) << "threads" << std::setw(7) << "thick" << std::setw(8) << "thread"
      << "colours\n";
  for (const auto& t : catalogue.types()) {
    std::ostringstream thread;
    if (t.function == PartFunction::bolt)
      thread << t.thread_length;
    else
      thread << "-";
    std::string colours;
    for (const auto& c : t.colours) colours += (colours.empty() ? "" : ", ") + c;
    out << std::left << std::setw(14) << t.name << std::setw(6) << to_string(t.function)
        << std::setw(7) << t.holes << std::setw(9) << t.threads << std::setw(7) << t.thickness
        << std::setw(8) << thread.str() << colours << "\n";
  }
  return out.str();
}

std::string catalogue_json_lines(const Catalogue& catalogue) {
  std::string out;
  for (const auto& t : catalogue.types()) {
    nlohmann::json j{{"type", t.name},           {"function", std::string(to_string(t.function))},
                     {"holes", t.holes},         {"threads", t.threads},
                     {"thickness", t.thickness}, {"colours", t.colours}};
    if (t.function == PartFunction::bolt) {
      j["thread_length"] = t.thread_length;
      j["head"] = t.head;
    }
    out += j.dump() + "\n";
  }
  return out;
}

}  // namespace werkbank::assembly
