#include "werkbank/assembly/commands.hpp"

#include "werkbank/core/bounded_lines.hpp"

#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/printing.hpp"

namespace werkbank::assembly {

Result<std::string> liaison_text(const std::string& text, bool canonical) {
  auto g = parse_structure(text);
  if (!g) return g.error();
  return (canonical ? g->canonical() : *g).print("\n") + "\n";
}

Result<std::string> same_text(const std::string& a, const std::string& b) {
  auto ga = parse_structure(a);
  if (!ga) return Error{"A: " + ga.error().message};
  auto gb = parse_structure(b);
  if (!gb) return Error{"B: " + gb.error().message};
  return std::string(isomorphic(*ga, *gb) ? "same" : "different") + "\n";
}

Result<std::string> descriptions_text(const std::string& text) {
  auto all = describe_text(text);
  if (!all) return all.error();
  std::string out;
  for (const auto& d : *all) out += d.notation() + "\n";
  return out;
}

Result<std::string> plan_text(const std::string& text) {
  auto a = parse_assembly(text);
  if (!a) return a.error();
  auto plan = generate_plan(*a);
  if (!plan) return plan.error();
  return print_plan(*plan);
}

namespace {

// The text of `file`, or "the WHAT file: why it cannot be read".
Result<std::string> read_input(const std::string& file, const char* what) {
  auto text = core::read_text_lines(file);
  if (!text) return Error{std::string("the ") + what + " file: " + text.error().message};
  return text;
}

}  // namespace

Result<std::string> fusion_text(const std::string& visual_file, const std::string& process_file,
                                bool explain) {
  auto visual_text = read_input(visual_file, "visual liaison");
  if (!visual_text) return visual_text.error();
  auto process_text = read_input(process_file, "process");
  if (!process_text) return process_text.error();
  auto visual = LiaisonGraph::parse(*visual_text, visual_file);
  if (!visual) return visual.error();
  auto process = parse_process(*process_text, process_file);
  if (!process) return process.error();
  auto fused = fuse(*visual, *process);
  if (!fused) return fused.error();
  std::string out;
  if (explain)
    for (const auto& r : fused->report) out += "# " + r + "\n";
  return out + fused->fused.print("\n") + "\n";
}

Result<std::string> layout_text(const std::string& notation, const RecognitionOptions& options) {
  auto a = parse_assembly(notation);
  if (!a) return a.error();
  auto c = lay_out(*a, options);
  if (!c) return c.error();
  return cluster_json(*c) + "\n";
}

Result<std::string> recognition_text(const std::string& file, const RecognitionOptions& options) {
  auto text = read_input(file, "cluster");
  if (!text) return text.error();
  auto cluster = parse_cluster(*text, file);
  if (!cluster) return cluster.error();
  auto r = recognise(*cluster, options);
  if (!r) return Error{file + ": " + r.error().message};
  return recognition_report(*cluster, *r);
}

}  // namespace werkbank::assembly
