// `werkbank assembly …`: the baufix assembly knowledge (assembly/) without cameras:
// notation, liaison graphs and their canonical form, structural descriptions, fusion of
// process and visual structures (thesis §7.2), syntactic recognition (§2.2.3), plans.
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/printing.hpp"
#include "werkbank/core/data_files.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::assembly;

std::optional<std::string> read_file(const std::string& path, const char* what) {
  auto text = read_text(path);
  if (!text)
    std::cerr << "werkbank assembly: " << path << ": cannot open the " << what << " file\n";
  return text ? std::optional(*text) : std::nullopt;
}

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

// Prints `text` and returns 0, or prints the error and returns 1.
int print(const Result<std::string>& text) {
  if (!text) return fail(text.error().message);
  return std::cout << *text, 0;
}

Result<std::string> liaison(const std::string& text, bool canonical) {
  auto g = parse_structure(text);
  if (!g) return g.error();
  return (canonical ? g->canonical() : *g).print("\n") + "\n";
}

Result<std::string> same(const std::string& a, const std::string& b) {
  auto ga = parse_structure(a);
  if (!ga) return Error{"A: " + ga.error().message};
  auto gb = parse_structure(b);
  if (!gb) return Error{"B: " + gb.error().message};
  return std::string(isomorphic(*ga, *gb) ? "same" : "different") + "\n";
}

int run_fuse(const std::string& visual_file, const std::string& process_file, bool explain) {
  auto visual_text = read_file(visual_file, "visual liaison");
  if (!visual_text) return 1;
  auto process_text = read_file(process_file, "process");
  if (!process_text) return 1;
  auto visual = LiaisonGraph::parse(*visual_text, visual_file);
  if (!visual) return fail(visual.error().message);
  auto process = parse_process(*process_text, process_file);
  if (!process) return fail(process.error().message);
  auto fused = fuse(*visual, *process);
  if (!fused) return fail(fused.error().message);
  if (explain)
    for (const auto& r : fused->report) std::cout << "# " << r << "\n";
  std::cout << fused->fused.print("\n") << "\n";
  return 0;
}

int run_recognise(const std::string& file, const std::string& layout,
                  const std::string& options_file) {
  RecognitionOptions options;
  if (!options_file.empty()) {
    auto o = RecognitionOptions::load_file(options_file);
    if (!o) return fail(o.error().message);
    options = *o;
  }
  if (!layout.empty()) {
    auto a = parse_assembly(layout);
    if (!a) return fail(a.error().message);
    auto c = lay_out(*a, options);
    if (!c) return fail(c.error().message);
    std::cout << cluster_json(*c) << "\n";
    return 0;
  }
  if (file.empty()) return fail("werkbank assembly recognise: give CLUSTER.json or --layout");
  auto text = read_file(file, "cluster");
  if (!text) return 1;
  auto cluster = parse_cluster(*text, file);
  if (!cluster) return fail(cluster.error().message);
  auto r = recognise(*cluster, options);
  if (!r) return fail(file + ": " + r.error().message);
  std::cout << recognition_report(*cluster, *r);
  return 0;
}

Result<std::string> planned(const std::string& text) {
  auto a = parse_assembly(text);
  if (!a) return a.error();
  auto plan = generate_plan(*a);
  if (!plan) return plan.error();
  return print_plan(*plan);
}

int run_parse(const std::string& text) {
  auto parsed = parse_notation(text);
  if (!parsed) return fail(parsed.error.message());
  std::cout << parsed.assembly->notation() << "\n";
  return 0;
}

Result<std::string> described(const std::string& text) {
  auto all = describe_text(text);
  if (!all) return all.error();
  std::string out;
  for (const auto& d : *all) out += d.notation() + "\n";
  return out;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "assembly", "Baufix assemblies: notation, liaison graphs, descriptions, fusion, plans");
  cmd->require_subcommand(1);
  cmd->footer(
      "Notation: (BOLT MISC* NUT) complete, [BOLT MISC+] partial, nested with a role: "
      "misc:(…), nut:(…), bolt:(…).\nLiaison lines: bolt#1 - bar3#1 - cube#1; bolt#2 - bar3#1 "
      "- cube#2");
  auto text = std::make_shared<std::string>();
  auto other = std::make_shared<std::string>();
  // A subcommand of one TEXT argument that prints what `run` makes of it.
  const auto on_text = [&](const char* name, const char* help, const char* text_help,
                           std::function<int(const std::string&)> run) {
    auto* s = cmd->add_subcommand(name, help);
    s->add_option("TEXT", *text, text_help)->required();
    on_run(s, invocation, [text, run] { return run(*text); });
    return s;
  };
  const char* structure = "An assembly (notation) or liaison lines separated by ';'";
  on_text("parse",
          "Print the normalised notation of TEXT (exit 1 with 'error at column N: REASON')",
          "An assembly in the notation", &run_parse);
  on_text("liaison", "Print the liaison lines of TEXT, one per bolt", structure,
          [](const std::string& t) { return print(liaison(t, false)); });
  on_text("canon", "Print the canonical liaison lines of TEXT (identical for isomorphic graphs)",
          structure, [](const std::string& t) { return print(liaison(t, true)); });
  auto* same_cmd = cmd->add_subcommand(
      "same", "Print 'same' or 'different': do A and B have isomorphic liaison graphs?");
  same_cmd->add_option("A", *text, "Notation or liaison lines separated by ';'")->required();
  same_cmd->add_option("B", *other, "Notation or liaison lines separated by ';'")->required();
  on_run(same_cmd, invocation, [text, other] { return print(same(*text, *other)); });
  on_text("describe", "Print every structural description of TEXT, one per line (thesis p. 35)",
          "An assembly (notation) or liaison lines",
          [](const std::string& t) { return print(described(t)); });

  auto visual = std::make_shared<std::string>();
  auto process = std::make_shared<std::string>();
  auto explain = std::make_shared<bool>(false);
  auto* fuse_cmd = cmd->add_subcommand(
      "fuse", "Fuse visual liaison lines with the process structure (thesis §7.2)");
  fuse_cmd->add_option("--visual", *visual, "File of liaison lines from assembly recognition")
      ->required();
  fuse_cmd
      ->add_option("--process", *process,
                   "File of lines NAME: e - e - … (first: the assembly built)")
      ->required();
  fuse_cmd->add_flag("--explain", *explain, "Print the fusion steps as '#' lines first");
  on_run(fuse_cmd, invocation,
         [visual, process, explain] { return run_fuse(*visual, *process, *explain); });

  auto file = std::make_shared<std::string>();
  auto layout = std::make_shared<std::string>();
  auto options_file = std::make_shared<std::string>();
  auto* recognise = cmd->add_subcommand(
      "recognise", "Recognise the assembly structure of a cluster of parts (thesis §2.2.3)");
  recognise->alias("recognize");
  recognise->add_option("CLUSTER", *file, "Cluster JSON: {\"parts\":[{type,colour,x,y,axis}]}");
  recognise->add_option("--layout", *layout,
                        "Instead: print the cluster JSON laid out from this assembly");
  recognise->add_option("--options", *options_file,
                        "Recognition options JSON (hole_pitch, axis_tolerance, bolt_reach)");
  on_run(recognise, invocation,
         [file, layout, options_file] { return run_recognise(*file, *layout, *options_file); });
  on_text("plan", "Print a two-hand construction plan for TEXT (subassemblies first, Fig. 7.6)",
          "An assembly in the notation", [](const std::string& t) { return print(planned(t)); });
}

// Fusion of Fig. 7.4 (§7.2): the visual and process structures of data/examples/ fused.
int demo_fusion(std::ostream& out) {
  auto visual_lines = read_file(data_file("examples/fig74_visual.txt").string(), "visual");
  auto process_lines = read_file(data_file("examples/fig74_process.txt").string(), "process");
  if (!visual_lines || !process_lines) return 1;
  auto visual = LiaisonGraph::parse(*visual_lines, "fig74_visual.txt");
  auto process = parse_process(*process_lines, "fig74_process.txt");
  if (!visual || !process) return 1;
  out << "  visual:  " << visual->print("\n           ") << "\n";
  out << "  process: " << process_text(*process, "           ");
  auto fused = fuse(*visual, *process);
  if (!fused) return out << fused.error().message << "\n", 1;
  for (const auto& r : fused->report) out << "  " << r << "\n";
  out << "  fused:   " << fused->fused.print("\n           ") << "\n";
  return 0;
}

int demo_assembly(DemoContext& context) {
  std::ostream& out = context.out;
  out << "Assemblies in the notation of the recursive grammar (thesis p. 35), and their liaison "
         "graphs (p. 139):\n\n";
  const auto examples = demo_script("assembly-examples.txt", out);
  const auto fig25 = demo_script("fig25-descriptions.txt", out);
  if (examples.empty() || fig25.size() != 3) return 1;
  for (const auto& text : examples) {
    auto a = parse_assembly(text);
    if (!a) return out << a.error().message << "\n", 1;
    out << "  " << a->notation() << (a->is_partial() ? "   (partial)" : "") << "\n";
    for (const auto& l : LiaisonGraph::from_assembly(*a).line_texts()) out << "      " << l << "\n";
  }
  out << "\nA mistake is named with its column:\n  (bolt cube bar3)  ->  "
      << parse_notation("(bolt cube bar3)").error.message() << "\n";
  out << "\nThe three structural descriptions of Fig. 2.5 are one assembly:\n";
  std::string first_key;
  bool all_same = true;
  for (const auto& text : fig25) {
    auto a = parse_assembly(text);
    if (!a) return out << a.error().message << "\n", 1;
    const std::string key = LiaisonGraph::from_assembly(*a).canonical_key();
    if (first_key.empty()) first_key = key;
    all_same = all_same && key == first_key;
    out << "  " << text << "\n";
  }
  out << "  canonical key of all three: " << first_key << (all_same ? "" : "  (MISMATCH)") << "\n";
  auto all = describe(*parse_assembly(fig25[0]));
  out << "  describe finds " << all.size() << " descriptions of this assembly:\n";
  for (const auto& d : all) out << "    " << d.notation() << "\n";
  context.facts["assembly.fig25.key"] = first_key;
  out << "\nFusion of Fig. 7.4 (§7.2): the camera missed the rhomb nut; the observed "
         "construction process knows it.\n";
  if (demo_fusion(out) != 0) return 1;
  out << "\nA plan for Fig. 2.5(c) with two hands, subassemblies first (Fig. 7.6):\n";
  std::istringstream steps(print_plan(*generate_plan(*parse_assembly(fig25[2]))));
  for (std::string line; std::getline(steps, line);) out << "  " << line << "\n";
  return all_same ? 0 : 1;
}

const CommandRegistration registration{20, &setup};
const DemoRegistration demo{20, "Assemblies, liaison graphs and fusion", &demo_assembly};

}  // namespace
}  // namespace werkbank::app
