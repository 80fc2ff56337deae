// `werkbank sim person`: a generated person camera (sim/person_camera.hpp) as an image folder,
// the input of `werkbank skin run DIR --init global --jsonl | werkbank track - | …`.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"

namespace werkbank::app {
namespace {

struct PersonArgs {
  std::string out, screw;
  int person = 7;
  std::uint64_t seed = 1;
};

int run_person(const PersonArgs& a) {
  const auto person = sim::SimPerson::random(a.person, a.seed);
  const auto seq = sim::generate_construction_sequence(person, a.seed, a.screw);
  sim::PersonCameraOptions options;
  options.seed = a.seed;
  auto written = sim::write_person_frames(seq, options, a.out);
  if (!written) {
    std::cerr << "werkbank sim person: " << written.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << *written << " frames (" << options.width << "x" << options.height
            << ", 25 Hz) of generated person " << a.person << " to " << a.out << "\ntruth:";
  for (const auto& act : seq.activities)
    std::cout << " " << act.parent
              << (act.connect_type.empty() ? "" : " (" + act.connect_type + ")") << " "
              << act.start / seq.frame_rate << "-" << act.end / seq.frame_rate << " s;";
  std::cout << "\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = sim_group(root)->add_subcommand(
      "person", "A person camera: skin-coloured hands and face performing the test sequence");
  auto a = std::make_shared<PersonArgs>();
  cmd->add_option("--out", a->out, "Folder for frameNNNN.png")->required();
  cmd->add_option("--person", a->person, "Generated person (default 7)");
  cmd->add_option("--seed", a->seed, "Seed of the person, the sequence and the noise (default 1)");
  cmd->add_option("--screw", a->screw, "Screw L, Screw R or Screw LR (default: drawn)");
  on_run(cmd, invocation, [a] { return run_person(*a); });
}

const CommandRegistration registration{75, &setup};

}  // namespace
}  // namespace werkbank::app
