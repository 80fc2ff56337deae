// `werkbank catalogue`: the baufix part catalogue (data/parts.json; assembly/printing.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/assembly/printing.hpp"
#include "werkbank/assembly/tour.hpp"
#include "werkbank/core/data_files.hpp"

namespace werkbank::app {
namespace {

using assembly::Catalogue;

int run_catalogue(const std::string& file, bool json) {
  auto loaded =
      Catalogue::load_file(file.empty() ? data_file("parts.json") : std::filesystem::path(file));
  if (!loaded) return fail("catalogue", loaded.error().message);
  std::cout << (json ? assembly::catalogue_json_lines(*loaded)
                     : assembly::catalogue_table(*loaded));
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("catalogue", "List the baufix part types, ports and colours");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--file", *file, "Catalogue file to load and check (default: data/parts.json)");
  cmd->add_flag("--json", *json, "One JSON object per part type");
  on_run(cmd, invocation, [file, json] { return run_catalogue(*file, *json); });
}

int demo_catalogue(DemoContext& context) {
  assembly::write_catalogue_tour(context.out);
  return 0;
}

const CommandRegistration registration{5, &setup};
const DemoRegistration demo{10, "The part catalogue", &demo_catalogue};

}  // namespace
}  // namespace werkbank::app
