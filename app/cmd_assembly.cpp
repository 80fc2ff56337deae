// `werkbank assembly …`: the baufix assembly knowledge (assembly/) without cameras:
// notation, liaison graphs and their canonical form, structural descriptions, fusion of
// process and visual structures (thesis §7.2), syntactic recognition (§2.2.3), plans.
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/description.hpp"
#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/recognition.hpp"
#include "werkbank/core/data_files.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::assembly;

std::optional<std::string> read_file(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "werkbank assembly: " << path << ": cannot open the " << what << " file\n";
    return std::nullopt;
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

int run_parse(const std::string& text) {
  auto parsed = parse_notation(text);
  if (!parsed) return fail(parsed.error.message());
  std::cout << parsed.assembly->notation() << "\n";
  return 0;
}

int run_liaison(const std::string& text, bool canonical) {
  auto g = parse_structure(text);
  if (!g) return fail(g.error().message);
  std::cout << (canonical ? g->canonical() : *g).print("\n") << "\n";
  return 0;
}

int run_same(const std::string& a, const std::string& b) {
  auto ga = parse_structure(a);
  if (!ga) return fail("A: " + ga.error().message);
  auto gb = parse_structure(b);
  if (!gb) return fail("B: " + gb.error().message);
  std::cout << (isomorphic(*ga, *gb) ? "same" : "different") << "\n";
  return 0;
}

int run_describe(const std::string& text) {
  std::vector<Assembly> all;
  if (text.find_first_of("([") != std::string::npos) {
    auto a = parse_assembly(text);
    if (!a) return fail(a.error().message);
    all = describe(*a);
  } else {
    auto g = LiaisonGraph::parse(text);
    if (!g) return fail(g.error().message);
    all = describe(*g);
  }
  if (all.empty()) {
    return fail(
        "the grammar has no structural description for this liaison graph (a cycle, or "
        "parts that are not one assembly)");
  }
  for (const auto& d : all) std::cout << d.notation() << "\n";
  return 0;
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
  if (explain) {
    for (const auto& r : fused->report) std::cout << "# " << r << "\n";
  }
  std::cout << fused->fused.print("\n") << "\n";
  return 0;
}

nlohmann::json cluster_json(const Cluster& c) {
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : c.parts) {
    nlohmann::json j{{"type", p.part.type}, {"x", p.x}, {"y", p.y}};
    if (!p.part.colour.empty()) j["colour"] = p.part.colour;
    j["axis"] = {p.axis_x, p.axis_y};
    if (p.standing) j["standing"] = true;
    if (p.layer != 0) j["layer"] = p.layer;
    parts.push_back(j);
  }
  return nlohmann::json{{"parts", parts}};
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
    std::cout << cluster_json(*c).dump() << "\n";
    return 0;
  }
  if (file.empty()) return fail("werkbank assembly recognise: give CLUSTER.json or --layout");
  auto text = read_file(file, "cluster");
  if (!text) return 1;
  auto cluster = parse_cluster(*text, file);
  if (!cluster) return fail(cluster.error().message);
  auto r = recognise(*cluster, options);
  if (!r) return fail(file + ": " + r.error().message);
  std::cout << "structure: " << (r->structure ? r->structure->notation() : "(none)") << "\n";
  for (const auto& l : r->graph.line_texts()) std::cout << "liaison: " << l << "\n";
  std::cout << "unexplained:";
  for (int i : r->unexplained) {
    std::cout << " " << i << ":" << to_string(cluster->parts[i].part);
  }
  std::cout << (r->unexplained.empty() ? " none" : "") << "\n";
  for (const auto& line : r->report) std::cout << "# " << line << "\n";
  return 0;
}

int run_plan(const std::string& text) {
  auto a = parse_assembly(text);
  if (!a) return fail(a.error().message);
  auto plan = generate_plan(*a);
  if (!plan) return fail(plan.error().message);
  std::cout << print_plan(*plan);
  return 0;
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

  auto* parse = cmd->add_subcommand("parse",
                                    "Print the normalised notation of TEXT (exit 1 "
                                    "with 'error at column N: REASON')");
  parse->add_option("TEXT", *text, "An assembly in the notation")->required();
  on_run(parse, invocation, [text] { return run_parse(*text); });

  auto* liaison = cmd->add_subcommand("liaison", "Print the liaison lines of TEXT, one per bolt");
  liaison->add_option("TEXT", *text, "An assembly (notation) or liaison lines separated by ';'")
      ->required();
  on_run(liaison, invocation, [text] { return run_liaison(*text, false); });

  auto* canon = cmd->add_subcommand(
      "canon", "Print the canonical liaison lines of TEXT (identical for isomorphic graphs)");
  canon->add_option("TEXT", *text, "An assembly (notation) or liaison lines separated by ';'")
      ->required();
  on_run(canon, invocation, [text] { return run_liaison(*text, true); });

  auto* same = cmd->add_subcommand("same",
                                   "Print 'same' or 'different': do A and B have "
                                   "isomorphic liaison graphs?");
  same->add_option("A", *text, "Notation or liaison lines separated by ';'")->required();
  same->add_option("B", *other, "Notation or liaison lines separated by ';'")->required();
  on_run(same, invocation, [text, other] { return run_same(*text, *other); });

  auto* describe_cmd = cmd->add_subcommand(
      "describe", "Print every structural description of TEXT, one per line (thesis p. 35)");
  describe_cmd->add_option("TEXT", *text, "An assembly (notation) or liaison lines")->required();
  on_run(describe_cmd, invocation, [text] { return run_describe(*text); });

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

  auto* plan = cmd->add_subcommand(
      "plan", "Print a two-hand construction plan for TEXT (subassemblies first, Fig. 7.6)");
  plan->add_option("TEXT", *text, "An assembly in the notation")->required();
  on_run(plan, invocation, [text] { return run_plan(*text); });
}

int demo_assembly(DemoContext& context) {
  std::ostream& out = context.out;
  out << "Assemblies in the notation of the recursive grammar (thesis p. 35), and their liaison "
         "graphs (p. 139):\n\n";
  for (const char* text :
       {"(red-round-bolt wood-bar3 yellow-cube)",
        "(bolt#3 misc:(bolt:(bolt#1 rhomb-nut) bar5 nut:(bolt#2 cube#1)) cube#2)",
        "[blue-hexagon-bolt purple-ring wood-bar5]"}) {
    auto a = parse_assembly(text);
    if (!a) return out << a.error().message << "\n", 1;
    out << "  " << a->notation() << (a->is_partial() ? "   (partial)" : "") << "\n";
    for (const auto& l : LiaisonGraph::from_assembly(*a).line_texts()) {
      out << "      " << l << "\n";
    }
  }
  out << "\nA mistake is named with its column:\n  (bolt cube bar3)  ->  "
      << parse_notation("(bolt cube bar3)").error.message() << "\n";

  out << "\nThe three structural descriptions of Fig. 2.5 are one assembly:\n";
  const char* fig25[] = {"(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))",
                         "(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))",
                         "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)"};
  std::string first_key;
  bool all_same = true;
  for (const char* text : fig25) {
    auto a = parse_assembly(text);
    if (!a) return out << a.error().message << "\n", 1;
    const std::string key = LiaisonGraph::from_assembly(*a).canonical_key();
    if (first_key.empty()) first_key = key;
    all_same = all_same && key == first_key;
    out << "  " << text << "\n";
  }
  out << "  canonical key of all three: " << first_key << (all_same ? "" : "  (MISMATCH)") << "\n";
  auto a = parse_assembly(fig25[0]);
  auto all = describe(*a);
  out << "  describe finds " << all.size() << " descriptions of this assembly:\n";
  for (const auto& d : all) out << "    " << d.notation() << "\n";
  context.facts["assembly.fig25.key"] = first_key;

  out << "\nFusion of Fig. 7.4 (§7.2): the camera missed the rhomb nut; the observed "
         "construction process knows it.\n";
  auto visual_text = read_file(data_file("examples/fig74_visual.txt").string(), "visual");
  auto process_text = read_file(data_file("examples/fig74_process.txt").string(), "process");
  if (!visual_text || !process_text) return 1;
  auto visual = LiaisonGraph::parse(*visual_text, "fig74_visual.txt");
  auto process = parse_process(*process_text, "fig74_process.txt");
  if (!visual || !process) return 1;
  out << "  visual:  " << visual->print("\n           ") << "\n";
  out << "  process: ";
  for (std::size_t i = 0; i < process->lines.size(); ++i) {
    const auto& l = process->lines[i];
    out << (i ? "           " : "") << l.name << ":";
    for (std::size_t k = 0; k < l.elements.size(); ++k) {
      out << (k ? " - " : " ") << l.elements[k];
    }
    out << "\n";
  }
  auto fused = fuse(*visual, *process);
  if (!fused) return out << fused.error().message << "\n", 1;
  for (const auto& r : fused->report) out << "  " << r << "\n";
  out << "  fused:   " << fused->fused.print("\n           ") << "\n";

  out << "\nA plan for Fig. 2.5(c) with two hands, subassemblies first (Fig. 7.6):\n";
  auto plan = generate_plan(*parse_assembly(fig25[2]));
  std::istringstream steps(print_plan(*plan));
  for (std::string line; std::getline(steps, line);) out << "  " << line << "\n";
  return all_same ? 0 : 1;
}

const CommandRegistration registration{20, &setup};
const DemoRegistration demo{20, "Assemblies, liaison graphs and fusion", &demo_assembly};

}  // namespace
}  // namespace werkbank::app
