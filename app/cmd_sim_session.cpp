// `werkbank sim session`: one scripted construction session seen by both cameras at once
// (sim/two_camera_session.hpp): person-camera and table-camera image folders, the truth per
// frame and the true events, and the `werkbank run` command that runs on them.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::app {
namespace {

struct SessionArgs {
  std::string plan, out, level = "medium", size = "192x144";
  int person = 301;
  std::uint64_t seed = 1;
};

int run_session(const SessionArgs& a) {
  const auto fail = [](const std::string& message, int code) {
    std::cerr << "werkbank sim session: " << message << "\n";
    return code;
  };
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level) return fail("--level must be easy, medium or hard, got '" + a.level + "'", 2);
  sim::TwoCameraSessionOptions options;
  options.level = *level;
  if (a.size == "640x480") {
    options.person_width = 640;
    options.person_height = 480;
  } else if (a.size != "192x144") {
    return fail("--size must be 192x144 or 640x480, got '" + a.size + "'", 2);
  }
  std::ifstream in(a.plan);
  if (!in) return fail("cannot read plan " + a.plan, 1);
  std::stringstream text;
  text << in.rdbuf();
  auto plan = assembly::parse_plan(text.str(), a.plan);
  if (!plan) return fail(plan.error().message, 1);
  auto session = sim::script_two_camera_session(*plan, sim::SimPerson::random(a.person, a.seed),
                                                a.seed, options);
  if (!session) return fail(a.plan + ": " + session.error().message, 1);
  auto written = sim::write_two_camera_session(*session, a.out);
  if (!written) return fail(written.error().message, 1);
  const double seconds = written->frames / session->sequence.frame_rate;
  std::cout << "wrote " << written->frames << " frames of each camera (" << seconds
            << " s at 25 Hz, level " << a.level << ", generated person " << a.person << ", seed "
            << a.seed << ") of " << a.plan << ":\n"
            << "  " << written->person.string() << "/frameNNNN.png  person camera ("
            << options.person_width << "x" << options.person_height << ")\n"
            << "  " << written->table.string() << "/frameNNNN.png  table camera (640x480)\n"
            << "  " << written->truth.string()
            << "  per frame: hand positions, hand contents, table contents\n"
            << "  " << written->events.string() << "  the " << session->events.size()
            << " true events (the format of `werkbank run --record`'s events.jsonl)\n";
  if (!session->placed.empty())
    std::cout << "the last assembly placed: " << session->placed.back() << "\n";
  const std::string dir = std::filesystem::path(a.out).string();
  std::cout << "\nrun the pipeline on it (the activity models are trained once on generated "
               "persons 1-5):\n"
            << "  werkbank gestures train --generated --out models.json\n"
            << "  werkbank run --person " << dir << "/person --table " << dir
            << "/table --models models.json --record " << dir << "/run --db " << dir
            << "/session.db\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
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
                  "Seed of the person's movements, the scene and the noise "
                  "(default 1)");
  cmd->add_option("--person", a->person,
                  "Generated person (default 301; persons 1-5 train the activity models)");
  cmd->add_option("--level", a->level,
                  "Difficulty of both cameras: easy, medium or hard "
                  "(default medium)");
  cmd->add_option("--size", a->size, "Person camera: 192x144 (default, the thesis's) or 640x480");
  on_run(cmd, invocation, [a] { return run_session(*a); });
}

const CommandRegistration registration{77, &setup};

}  // namespace
}  // namespace werkbank::app
