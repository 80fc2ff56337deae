// `werkbank sim table`: generated table-camera images with ground truth (sim/table_camera.hpp),
// the training and test data of `werkbank objects train|detect|eval`.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::app {
namespace {

struct TableArgs {
  std::string out, level = "medium";
  int count = 10, first = 0;
  std::uint64_t seed = 1;
};

int run_table(const TableArgs& a) {
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level) {
    std::cerr << "werkbank sim table: --level must be easy, medium or hard, got '" << a.level
              << "'\n";
    return 2;
  }
  sim::TableCameraOptions options;
  options.difficulty = *level;
  options.seed = a.seed;
  auto written = sim::write_table_scenes(options, a.first, a.count, a.out);
  if (!written) {
    std::cerr << "werkbank sim table: " << written.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << a.count << " table images (" << options.width << "x" << options.height
            << ", level " << a.level << ", seed " << a.seed << ", " << *written << " parts) to "
            << a.out << ": NNNN.png, NNNN.xml (Pascal VOC), NNNN.json (truth, calibration)\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "table", "A table camera: baufix parts lying, touching and assembled, with ground truth");
  auto a = std::make_shared<TableArgs>();
  cmd->add_option("--out", a->out, "Folder for NNNN.png, NNNN.xml and NNNN.json")->required();
  cmd->add_option("--level", a->level, "Difficulty: easy, medium or hard (default medium)");
  cmd->add_option("--count", a->count, "Number of images (default 10)")->check(CLI::PositiveNumber);
  cmd->add_option("--first", a->first,
                  "Index of the first image (default 0); scene i is the "
                  "same for every count")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", a->seed, "Seed of the scenes (default 1)");
  on_run(cmd, invocation, [a] { return run_table(*a); });
}

const CommandRegistration registration{76, &setup};

}  // namespace
}  // namespace werkbank::app
