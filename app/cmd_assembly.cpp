// `werkbank assembly …`: the baufix assembly knowledge (assembly/) without cameras:
// notation, liaison graphs and their canonical form, structural descriptions, fusion of
// process and visual structures (thesis §7.2), syntactic recognition (§2.2.3), plans.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/assembly/commands.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/tour.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::assembly;

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

// Prints `text` and returns 0, or prints the error (after `who` for the commands that read a
// file: "werkbank assembly fuse: ") and returns 1.
int print(const Result<std::string>& text, const char* who = "") { return printed(text, who); }

// The arguments and options of the subcommands.
struct AssemblyFlags {
  std::string text, other, visual, process, file, layout, options;
  bool explain = false;
};

int run_recognise(const AssemblyFlags& f) {
  const auto& file = f.file;
  RecognitionOptions options;
  if (!f.options.empty()) {
    auto o = RecognitionOptions::load_file(f.options);
    if (!o) return fail("werkbank assembly recognise: " + o.error().message);
    options = *o;
  }
  if (!f.layout.empty()) return print(layout_text(f.layout, options));
  if (file.empty()) return fail("werkbank assembly recognise: give CLUSTER.json or --layout");
  return print(recognition_text(file, options), "werkbank assembly recognise: ");
}

int run_parse(const std::string& text) {
  auto parsed = parse_notation(text);
  if (!parsed) return fail(parsed.error.message());
  std::cout << parsed.assembly->notation() << "\n";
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
  auto f = std::make_shared<AssemblyFlags>();
  // A subcommand of one TEXT argument that prints what `run` makes of it.
  const auto on_text = [&](const char* name, const char* help, const char* text_help,
                           std::function<int(const std::string&)> run) {
    auto* s = cmd->add_subcommand(name, help);
    s->add_option("TEXT", f->text, text_help)->required();
    on_run(s, invocation, [f, run] { return run(f->text); });
    return s;
  };
  const char* structure = "An assembly (notation) or liaison lines separated by ';'";
  on_text("parse",
          "Print the normalised notation of TEXT (exit 1 with 'error at column N: REASON')",
          "An assembly in the notation", &run_parse);
  on_text("liaison", "Print the liaison lines of TEXT, one per bolt", structure,
          [](const std::string& t) { return print(liaison_text(t, false)); });
  on_text("canon", "Print the canonical liaison lines of TEXT (identical for isomorphic graphs)",
          structure, [](const std::string& t) { return print(liaison_text(t, true)); });
  auto* same_cmd = cmd->add_subcommand(
      "same", "Print 'same' or 'different': do A and B have isomorphic liaison graphs?");
  same_cmd->add_option("A", f->text, "Notation or liaison lines separated by ';'")->required();
  same_cmd->add_option("B", f->other, "Notation or liaison lines separated by ';'")->required();
  on_run(same_cmd, invocation, [f] { return print(same_text(f->text, f->other)); });
  on_text("describe", "Print every structural description of TEXT, one per line (thesis p. 35)",
          "An assembly (notation) or liaison lines",
          [](const std::string& t) { return print(descriptions_text(t)); });

  auto* fuse_cmd = cmd->add_subcommand(
      "fuse", "Fuse visual liaison lines with the process structure (thesis §7.2)");
  fuse_cmd->add_option("--visual", f->visual, "File of liaison lines from assembly recognition")
      ->required();
  fuse_cmd
      ->add_option("--process", f->process,
                   "File of lines NAME: e - e - … (first: the assembly built)")
      ->required();
  fuse_cmd->add_flag("--explain", f->explain, "Print the fusion steps as '#' lines first");
  on_run(fuse_cmd, invocation, [f] {
    return print(fusion_text(f->visual, f->process, f->explain), "werkbank assembly fuse: ");
  });

  auto* recognise = cmd->add_subcommand(
      "recognise", "Recognise the assembly structure of a cluster of parts (thesis §2.2.3)");
  recognise->alias("recognize");
  recognise->add_option("CLUSTER", f->file, "Cluster JSON: {\"parts\":[{type,colour,x,y,axis}]}");
  recognise->add_option("--layout", f->layout,
                        "Instead: print the cluster JSON laid out from this assembly");
  recognise->add_option("--options", f->options,
                        "Recognition options JSON (hole_pitch, axis_tolerance, bolt_reach)");
  on_run(recognise, invocation, [f] { return run_recognise(*f); });
  on_text("plan", "Print a two-hand construction plan for TEXT (subassemblies first, Fig. 7.6)",
          "An assembly in the notation", [](const std::string& t) { return print(plan_text(t)); });
}

int demo_assembly(DemoContext& context) {
  std::ostream& out = context.out;
  out << "Assemblies in the notation of the recursive grammar (thesis p. 35), and their liaison "
         "graphs (p. 139):\n\n";
  AssemblyTour tour{demo_script("assembly-examples.txt", out),
                    demo_script("fig25-descriptions.txt", out)};
  if (tour.examples.empty() || tour.fig25.size() != 3) return 1;
  std::string key;
  const bool all_well = write_assembly_tour(tour, out, key);
  if (!key.empty()) context.facts["assembly.fig25.key"] = key;
  return all_well ? 0 : 1;
}

const CommandRegistration registration{20, &setup};
const DemoRegistration demo{20, "Assemblies, liaison graphs and fusion", &demo_assembly};

}  // namespace
}  // namespace werkbank::app
