#include "werkbank/assembly/tour.hpp"

#include <ios>
#include <ostream>
#include <sstream>

#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/printing.hpp"
#include "werkbank/core/bounded_lines.hpp"
#include "werkbank/core/data_files.hpp"

namespace werkbank::assembly {
namespace {

// Fusion of Fig. 7.4 (§7.2): the visual and process structures of data/examples/ fused.
bool write_fusion(std::ostream& out) {
  auto visual_lines = core::read_text_lines(data_file("examples/fig74_visual.txt").string());
  auto process_lines = core::read_text_lines(data_file("examples/fig74_process.txt").string());
  for (const auto* read : {&visual_lines, &process_lines})
    if (!*read) return out << "  " << read->error().message << "\n", false;
  auto visual = LiaisonGraph::parse(*visual_lines, "fig74_visual.txt");
  auto process = parse_process(*process_lines, "fig74_process.txt");
  if (!visual || !process) return false;
  out << "  visual:  " << visual->print("\n           ") << "\n";
  out << "  process: " << process_text(*process, "           ");
  auto fused = fuse(*visual, *process);
  if (!fused) return out << fused.error().message << "\n", false;
  for (const auto& r : fused->report) out << "  " << r << "\n";
  out << "  fused:   " << fused->fused.print("\n           ") << "\n";
  return true;
}

}  // namespace

void write_catalogue_tour(std::ostream& out) {
  const auto& catalogue = Catalogue::standard();
  out << "The baufix parts werkbank knows (" << catalogue.types().size()
      << " types, thesis p. 34 and Eq. 6.15), from " << data_file("parts.json").string() << ":\n\n"
      << catalogue_table(catalogue)
      // Later sections print on a left-aligned stream, as they always have.
      << std::left
      << "\nA part is written colour-type[#id]: red-round-bolt#1, wood-bar3, orange-rhomb-nut.\n";
}

bool write_assembly_tour(const AssemblyTour& tour, std::ostream& out, std::string& fig25_key) {
  for (const auto& text : tour.examples) {
    auto a = parse_assembly(text);
    if (!a) return out << a.error().message << "\n", false;
    out << "  " << a->notation() << (a->is_partial() ? "   (partial)" : "") << "\n";
    for (const auto& l : LiaisonGraph::from_assembly(*a).line_texts()) out << "      " << l << "\n";
  }
  out << "\nA mistake is named with its column:\n  (bolt cube bar3)  ->  "
      << parse_notation("(bolt cube bar3)").error.message() << "\n";
  out << "\nThe three structural descriptions of Fig. 2.5 are one assembly:\n";
  std::string first_key;
  bool all_same = true;
  for (const auto& text : tour.fig25) {
    auto a = parse_assembly(text);
    if (!a) return out << a.error().message << "\n", false;
    const std::string key = LiaisonGraph::from_assembly(*a).canonical_key();
    if (first_key.empty()) first_key = key;
    all_same = all_same && key == first_key;
    out << "  " << text << "\n";
  }
  out << "  canonical key of all three: " << first_key << (all_same ? "" : "  (MISMATCH)") << "\n";
  auto all = describe(*parse_assembly(tour.fig25[0]));
  out << "  describe finds " << all.size() << " descriptions of this assembly:\n";
  for (const auto& d : all) out << "    " << d.notation() << "\n";
  fig25_key = first_key;
  out << "\nFusion of Fig. 7.4 (§7.2): the camera missed the rhomb nut; the observed "
         "construction process knows it.\n";
  if (!write_fusion(out)) return false;
  out << "\nA plan for Fig. 2.5(c) with two hands, subassemblies first (Fig. 7.6):\n";
  std::istringstream steps(print_plan(*generate_plan(*parse_assembly(tour.fig25[2]))));
  for (std::string line; std::getline(steps, line);) out << "  " << line << "\n";
  return all_same;
}

}  // namespace werkbank::assembly
