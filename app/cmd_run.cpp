// `werkbank run`: the whole Workbench (pipeline/workbench.hpp) on the sources given — the
// person camera (a video, an image folder, a camera index, or a recorded regions / hands
// stream), the table camera's observation stream, a text stream, a generated session —
// printing every event as a JSON line and the scene at the end.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::app {
namespace {

struct RunOptions {
  std::string person;
  std::string person_stream = "image";
  std::vector<std::string> observations;
  int generate = -1;
  std::string database;
  std::string record;
  std::string models;
  std::string options_file;
  bool changes = false;
};

int run(const RunOptions& o) {
  auto memory = pipeline::load_part_memory_options(o.options_file);
  if (!memory) {
    std::cerr << "werkbank run: " << memory.error().message << "\n";
    return 1;
  }
  pipeline::WorkbenchOptions wo;
  wo.memory = memory.value();
  wo.database = o.database;
  wo.record = o.record;
  wo.person_camera.gesture_models = o.models;
  wo.session_title = "werkbank run";
  auto created = pipeline::Workbench::create(wo);
  if (!created) {
    std::cerr << "werkbank run: " << created.error().message << "\n";
    return 1;
  }
  auto& workbench = created.value();
  workbench.on_problem([](const std::string& p) { std::cerr << "werkbank run: " << p << "\n"; });
  if (!o.person.empty()) {
    const auto stream = pipeline::stream_type_from_string(o.person_stream);
    if (!stream ||
        (*stream != pipeline::StreamType::image && *stream != pipeline::StreamType::regions &&
         *stream != pipeline::StreamType::hands)) {
      std::cerr << "werkbank run: --person-stream must be image, regions or hands, got "
                << o.person_stream << "\n";
      return 2;
    }
    if (*stream == pipeline::StreamType::image) {
      auto video = pipeline::VideoSource::open(o.person);
      if (!video) {
        std::cerr << "werkbank run: " << video.error().message << "\n";
        return 1;
      }
      workbench.add_source(std::move(video).value());
    } else {
      auto lines = pipeline::JsonLinesSource::open(o.person, *stream);
      if (!lines) {
        std::cerr << "werkbank run: " << lines.error().message << "\n";
        return 1;
      }
      workbench.add_source(std::move(lines).value());
    }
  }
  for (const auto& file : o.observations) {
    auto lines = pipeline::JsonLinesSource::open(file);
    if (!lines) {
      std::cerr << "werkbank run: " << lines.error().message << "\n";
      return 1;
    }
    workbench.add_source(std::move(lines).value());
  }
  if (o.generate >= 0)
    workbench.add_source(pipeline::GeneratorSource::generated_session(
        static_cast<unsigned>(o.generate), sim::GeneratorOptions{}));
  workbench.subscribe([&o](const pipeline::WorkbenchEvent& e) {
    if (e.kind != pipeline::WorkbenchEvent::Kind::change || o.changes)
      std::cout << pipeline::to_json_line(e) << "\n";
  });
  if (auto s = workbench.run(); !s) {
    std::cerr << "werkbank run: " << s.error().message << "\n";
    return 1;
  }
  std::cout << "{\"scene\":" << reasoning::to_json(workbench.scene()) << "}\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "run", "The whole pipeline on its sources: every event as JSON Lines, then the scene");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("--person", o->person,
                  "Person camera: a video, an image folder, a camera index, or (with "
                  "--person-stream) a recorded regions/hands stream, - for stdin");
  cmd->add_option("--person-stream", o->person_stream,
                  "What --person delivers: image (default), regions or hands");
  cmd->add_option("--observations", o->observations,
                  "Observation streams (table camera, text, activities; JSON Lines, - for stdin)");
  cmd->add_option("--generate", o->generate, "Add sim/'s generated session of this seed");
  cmd->add_option("--db", o->database,
                  "Store fused placed assemblies and the session's event log in this database");
  cmd->add_option("--record", o->record,
                  "Record every stage's stream into DIR (regions, hands, observations, events)");
  cmd->add_option("--models", o->models,
                  "Trained two-hand gesture models (default data/gestures/construction.json)");
  cmd->add_option("--options", o->options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)");
  cmd->add_flag("--changes", o->changes, "Also print the part memory's scene changes");
  on_run(cmd, invocation, [o] { return run(*o); });
}

const CommandRegistration registration{35, &setup};

}  // namespace
}  // namespace werkbank::app
