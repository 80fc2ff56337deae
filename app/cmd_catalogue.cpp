// `werkbank catalogue`: the baufix part catalogue (data/parts.json).
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/core/data_files.hpp"

namespace werkbank::app {
namespace {

using assembly::Catalogue;
using assembly::PartFunction;

std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

void print_table(const Catalogue& catalogue, std::ostream& out) {
  out << std::left << std::setw(14) << "type" << std::setw(6) << "role" << std::setw(7) << "holes"
      << std::setw(9) << "threads" << std::setw(7) << "thick" << std::setw(8) << "thread"
      << "colours\n";
  for (const auto& t : catalogue.types()) {
    std::ostringstream thread;
    if (t.function == PartFunction::bolt)
      thread << t.thread_length;
    else
      thread << "-";
    out << std::left << std::setw(14) << t.name << std::setw(6) << to_string(t.function)
        << std::setw(7) << t.holes << std::setw(9) << t.threads << std::setw(7) << t.thickness
        << std::setw(8) << thread.str() << join(t.colours, ", ") << "\n";
  }
}

int run_catalogue(const std::string& file, bool json) {
  auto loaded =
      file.empty() ? Catalogue::load_file(data_file("parts.json")) : Catalogue::load_file(file);
  if (!loaded) {
    std::cerr << "werkbank catalogue: " << loaded.error().message << "\n";
    return 1;
  }
  if (!json) {
    print_table(loaded.value(), std::cout);
    return 0;
  }
  for (const auto& t : loaded->types()) {
    nlohmann::json j{{"type", t.name},           {"function", std::string(to_string(t.function))},
                     {"holes", t.holes},         {"threads", t.threads},
                     {"thickness", t.thickness}, {"colours", t.colours}};
    if (t.function == PartFunction::bolt) {
      j["thread_length"] = t.thread_length;
      j["head"] = t.head;
    }
    std::cout << j.dump() << "\n";
  }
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
  const auto& catalogue = Catalogue::standard();
  context.out << "The baufix parts werkbank knows (" << catalogue.types().size()
              << " types, thesis p. 34 and Eq. 6.15), from " << data_file("parts.json").string()
              << ":\n\n";
  print_table(catalogue, context.out);
  context.out << "\nA part is written colour-type[#id]: red-round-bolt#1, wood-bar3, "
                 "orange-rhomb-nut.\n";
  return 0;
}

const CommandRegistration registration{5, &setup};
const DemoRegistration demo{10, "The part catalogue", &demo_catalogue};

}  // namespace
}  // namespace werkbank::app
