// `werkbank sim person|table|session`: generated data with ground truth (sim/): a person
// camera (sim/person_camera.hpp), a table camera (sim/table_camera.hpp), and one scripted
// construction session seen by both cameras at once (sim/two_camera_session.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"
#include "werkbank/sim/table_camera.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::app {
namespace {

// `werkbank sim person`: the input of `werkbank skin run DIR --init global --jsonl | …`.
struct PersonArgs {
  std::string out, screw;
  int person = 7;
  std::uint64_t seed = 1;
};

int run_person(const PersonArgs& a) {
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(a.person, a.seed),
                                                       a.seed, a.screw);
  sim::PersonCameraOptions options;
  options.seed = a.seed;
  auto written = sim::write_person_frames(seq, options, a.out);
  if (!written) return fail("sim person", written.error().message, 1);
  std::cout << "wrote " << *written << " frames (" << options.width << "x" << options.height
            << ", 25 Hz) of generated person " << a.person << " to " << a.out << "\ntruth:";
  for (const auto& act : seq.activities)
    std::cout << " " << act.parent
              << (act.connect_type.empty() ? "" : " (" + act.connect_type + ")") << " "
              << act.start / seq.frame_rate << "-" << act.end / seq.frame_rate << " s;";
  std::cout << "\n";
  return 0;
}

void setup_person(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "person", "A person camera: skin-coloured hands and face performing the test sequence");
  auto a = std::make_shared<PersonArgs>();
  cmd->add_option("--out", a->out, "Folder for frameNNNN.png")->required();
  cmd->add_option("--person", a->person, "Generated person (default 7)");
  cmd->add_option("--seed", a->seed, "Seed of the person, the sequence and the noise (default 1)");
  cmd->add_option("--screw", a->screw, "Screw L, Screw R or Screw LR (default: drawn)");
  on_run(cmd, invocation, [a] { return run_person(*a); });
}

// `werkbank sim table`: the training and test data of `werkbank objects train|detect|eval`.
struct TableArgs {
  std::string out, level = "medium";
  int count = 10, first = 0;
  std::uint64_t seed = 1;
};

int run_table(const TableArgs& a) {
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level)
    return fail("sim table", "--level must be easy, medium or hard, got '" + a.level + "'", 2);
  sim::TableCameraOptions options;
  options.difficulty = *level;
  options.seed = a.seed;
  auto written = sim::write_table_scenes(options, a.first, a.count, a.out);
  if (!written) return fail("sim table", written.error().message, 1);
  std::cout << "wrote " << a.count << " table images (" << options.width << "x" << options.height
            << ", level " << a.level << ", seed " << a.seed << ", " << *written << " parts) to "
            << a.out << ": NNNN.png, NNNN.xml (Pascal VOC), NNNN.json (truth, calibration)\n";
  return 0;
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
  std::string plan, out, level = "medium", size = "192x144";
  int person = 301;
  std::uint64_t seed = 1;
};

void print_written(const SessionArgs& a, const sim::TwoCameraSessionOptions& options,
                   const sim::TwoCameraSession& session, const sim::WrittenSession& w) {
  std::cout << "wrote " << w.frames << " frames of each camera ("
            << w.frames / session.sequence.frame_rate << " s at 25 Hz, level " << a.level
            << ", generated person " << a.person << ", seed " << a.seed << ") of " << a.plan
            << ":\n"
            << "  " << w.person.string() << "/frameNNNN.png  person camera ("
            << options.person_width << "x" << options.person_height << ")\n"
            << "  " << w.table.string() << "/frameNNNN.png  table camera (640x480)\n"
            << "  " << w.truth.string()
            << "  per frame: hand positions, hand contents, table contents\n"
            << "  " << w.events.string() << "  the " << session.events.size()
            << " true events (the format of `werkbank run --record`'s events.jsonl)\n";
  if (!session.placed.empty())
    std::cout << "the last assembly placed: " << session.placed.back() << "\n";
  const std::string dir = std::filesystem::path(a.out).string();
  std::cout << "\nrun the pipeline on it (the activity models are trained once on generated "
               "persons 1-5):\n"
            << "  werkbank gestures train --generated --out models.json\n"
            << "  werkbank run --person " << dir << "/person --table " << dir
            << "/table --models models.json --record " << dir << "/run --db " << dir
            << "/session.db\n";
}

int run_session(const SessionArgs& a) {
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level)
    return fail("sim session", "--level must be easy, medium or hard, got '" + a.level + "'", 2);
  sim::TwoCameraSessionOptions options;
  options.level = *level;
  if (a.size == "640x480") {
    options.person_width = 640;
    options.person_height = 480;
  } else if (a.size != "192x144") {
    return fail("sim session", "--size must be 192x144 or 640x480, got '" + a.size + "'", 2);
  }
  auto text = read_text(a.plan);
  if (!text) return fail("sim session", "cannot read plan " + a.plan, 1);
  auto plan = assembly::parse_plan(*text, a.plan);
  if (!plan) return fail("sim session", plan.error().message, 1);
  auto session = sim::script_two_camera_session(*plan, sim::SimPerson::random(a.person, a.seed),
                                                a.seed, options);
  if (!session) return fail("sim session", a.plan + ": " + session.error().message, 1);
  auto written = sim::write_two_camera_session(*session, a.out);
  if (!written) return fail("sim session", written.error().message, 1);
  print_written(a, options, *session, *written);
  return 0;
}

void setup_session(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "session",
      "Both cameras of one scripted construction session at 25 Hz, with per-frame truth and "
      "the true events");
  auto a = std::make_shared<SessionArgs>();
  cmd->add_option("--plan", a->plan, "Construction plan (data/plans/*.plan)")->required();
  cmd->add_option("--out", a->out,
                  "Folder for person/, table/, truth.jsonl, truth-events.jsonl and plan.plan")
      ->required();
  cmd->add_option("--seed", a->seed,
                  "Seed of the person's movements, the scene and the noise (default 1)");
  cmd->add_option("--person", a->person,
                  "Generated person (default 301; persons 1-5 train the activity models)");
  cmd->add_option("--level", a->level,
                  "Difficulty of both cameras: easy, medium or hard (default medium)");
  cmd->add_option("--size", a->size, "Person camera: 192x144 (default, the thesis's) or 640x480");
  on_run(cmd, invocation, [a] { return run_session(*a); });
}

const CommandRegistration person{75, &setup_person};
const CommandRegistration table{76, &setup_table};
const CommandRegistration session{77, &setup_session};

}  // namespace
}  // namespace werkbank::app
