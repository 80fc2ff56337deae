// `werkbank sim person|table|session`: generated data with ground truth (sim/): a person
// camera (sim/person_camera.hpp), a table camera (sim/table_camera.hpp), and one scripted
// construction session seen by both cameras at once (sim/two_camera_session.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/sim/written_folders.hpp"

namespace werkbank::app {
namespace {

// `werkbank sim person`: the input of `werkbank skin run DIR --init global --jsonl | …`.
int run_person(const sim::PersonFolder& a) {
  return printed(sim::write_person_folder(a), "werkbank sim person: ");
}

void setup_person(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "person", "A person camera: skin-coloured hands and face performing the test sequence");
  auto a = std::make_shared<sim::PersonFolder>();
  cmd->add_option("--out", a->out, "Folder for frameNNNN.png")->required();
  cmd->add_option("--person", a->person, "Generated person (default 7)");
  cmd->add_option("--seed", a->seed, "Seed of the person, the sequence and the noise (default 1)");
  cmd->add_option("--screw", a->screw, "Screw L, Screw R or Screw LR (default: drawn)");
  cmd->add_option("--world", a->world, "1: the earlier simulator (default); 2: issue 28's");
  on_run(cmd, invocation, [a] { return run_person(*a); });
}

// `werkbank sim table`: the training and test data of `werkbank objects train|detect|eval`.
struct TableArgs {
  std::string out, level = "medium";
  int count = 10, first = 0;
  std::uint64_t seed = 1;
};

int run_table(const TableArgs& a) {
  const auto level = sim::table_difficulty_option(a.level);
  if (!level) return fail("sim table", level.error().message, 2);
  sim::TableCameraOptions options;
  options.difficulty = *level;
  options.seed = a.seed;
  return printed(sim::write_table_folder(options, a.first, a.count, a.out, a.level),
                 "werkbank sim table: ");
}

void setup_table(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "table", "A table camera: baufix parts lying, touching and assembled, with ground truth");
  auto a = std::make_shared<TableArgs>();
  cmd->add_option("--out", a->out, "Folder for NNNN.png, NNNN.xml and NNNN.json")->required();
  cmd->add_option("--level", a->level, "Difficulty: easy, medium or hard (default medium)");
  cmd->add_option("--count", a->count, "Number of images (default 10)")->check(CLI::PositiveNumber);
  cmd->add_option("--first", a->first,
                  "Index of the first image (default 0); scene i is the same for every count")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", a->seed, "Seed of the scenes (default 1)");
  on_run(cmd, invocation, [a] { return run_table(*a); });
}

// `werkbank sim session`: person-camera and table-camera image folders, the truth per frame
// and the true events, and the `werkbank run` command that runs on them.
struct SessionArgs {
  sim::SessionFolder folder;
  std::string size = "192x144";
};

int run_session(const SessionArgs& args) {
  const auto& a = args.folder;
  const auto level = sim::table_difficulty_option(a.level);
  if (!level) return fail("sim session", level.error().message, 2);
  sim::TwoCameraSessionOptions options;
  options.level = *level;
  if (args.size == "640x480") {
    options.person_width = 640;
    options.person_height = 480;
  } else if (args.size != "192x144") {
    return fail("sim session", "--size must be 192x144 or 640x480, got '" + args.size + "'", 2);
  }
  return printed(sim::write_session_folder(a, options), "werkbank sim session: ");
}

void setup_session(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "session",
      "Both cameras of one scripted construction session at 25 Hz, with per-frame truth and "
      "the true events");
  auto a = std::make_shared<SessionArgs>();
  cmd->add_option("--plan", a->folder.plan, "Construction plan (data/plans/*.plan)")->required();
  cmd->add_option("--out", a->folder.out,
                  "Folder for person/, table/, truth.jsonl, truth-events.jsonl and plan.plan")
      ->required();
  cmd->add_option("--seed", a->folder.seed,
                  "Seed of the person's movements, the scene and the noise (default 1)");
  cmd->add_option("--person", a->folder.person,
                  "Generated person (default 301; persons 1-5 train the activity models)");
  cmd->add_option("--level", a->folder.level,
                  "Difficulty of both cameras: easy, medium or hard (default medium)");
  cmd->add_option("--size", a->size, "Person camera: 192x144 (default, the thesis's) or 640x480");
  on_run(cmd, invocation, [a] { return run_session(*a); });
}

const CommandRegistration person{75, &setup_person};
const CommandRegistration table{76, &setup_table};
const CommandRegistration session{77, &setup_session};

}  // namespace
}  // namespace werkbank::app
