// The flags of the Workbench commands (workbench_flags.hpp).
#include "workbench_flags.hpp"

#include <iostream>

#include "werkbank/scenarios/generated_session.hpp"

namespace werkbank::app {

void add_workbench_flags(CLI::App* cmd, WorkbenchFlags& flags, const std::string& recorded,
                         bool prints_events) {
  cmd->add_option("--options", flags.options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)");
  cmd->add_flag("--unfiltered", flags.unfiltered,
                "No part-memory filtering (N_rec 1, T_skip 0): every flicker is a change");
  if (prints_events)
    cmd->add_flag("--changes", flags.changes,
                  "Also print the part memory's scene changes that caused no action");
  cmd->add_option("--db", flags.database,
                  "Store fused placed assemblies and the session's event log in this database");
  cmd->add_option("--record", flags.record, "Record every stream into DIR (" + recorded + ")");
}

std::optional<pipeline::Workbench> open_workbench(const WorkbenchFlags& flags,
                                                  const std::string& command,
                                                  pipeline::WorkbenchOptions options) {
  auto memory = pipeline::load_part_memory_options(flags.options_file, flags.unfiltered);
  if (!memory) {
    std::cerr << "werkbank " << command << ": " << memory.error().message << "\n";
    return std::nullopt;
  }
  options.memory = memory.value();
  options.database = flags.database;
  options.record = flags.record;
  auto workbench = pipeline::Workbench::create(options);
  if (!workbench) {
    std::cerr << "werkbank " << command << ": " << workbench.error().message << "\n";
    return std::nullopt;
  }
  workbench.value().on_problem([command](const std::string& p) {
    std::cerr << "werkbank " << command << ": " << p << "\n";
  });
  return std::move(workbench).value();
}

void add_source_flags(CLI::App* cmd, SourceFlags& o) {
  cmd->add_option("--person", o.person,
                  "Person camera: a video, an image folder, a camera index, or (with "
                  "--person-stream) a recorded regions/hands stream, - for stdin");
  cmd->add_option("--person-stream", o.person_stream,
                  "What --person delivers: image (default), regions or hands");
  cmd->add_option("--table", o.table,
                  "Table camera: a video, an image folder or an image (as `werkbank sim table` "
                  "writes); the objects recognised in each frame are the table stream");
  cmd->add_option("--table-model", o.table_model,
                  "Object model of the table camera (default data/objects/baufix/model.yml.gz)");
  cmd->add_option("--table-recognition", o.table_recognition,
                  "The table camera's recognition: whole (every image whole, default) or "
                  "task-based (thesis §6.7: only inside the unified context areas of action "
                  "recognition, --action-models; the whole image without areas)");
  cmd->add_option("--whole-image-every", o.whole_image_every,
                  "Task-based: the whole table image every N images (default 10; 0 = only the "
                  "first and those without areas)");
  cmd->add_option("--observations", o.observations,
                  "Observation streams (table camera, text, activities; JSON Lines, - for stdin)");
  cmd->add_option("--objects", o.objects,
                  "Objects streams for action recognition: the scene near the person in "
                  "person-camera pixels ({\"stream\":\"objects\",…} lines, - for stdin)");
  cmd->add_option("--action-models", o.action_models,
                  "Trained one-hand trajectory models (`werkbank actions train`): recognise "
                  "Pick(X)/Place(X)/Connect with object context on the hands and objects");
  cmd->add_option("--action-domain", o.action_domain,
                  "Action domain: a name under data/domains/ or an actions.json (default "
                  "construction)");
  cmd->add_flag("--connect-at-once", o.connect_at_once,
                "A recognised Connect (the activity's Put/Screw, or the integrated recogniser's) "
                "joins both hands' contents at once, not at the table camera's next "
                "disappearance (docs/results.md, \"End to end on two cameras\")");
  cmd->add_option("--generate", o.generate, "Add sim/'s generated session of this seed");
  cmd->add_option("--replay", o.replay,
                  "A recording of `--record DIR`, replayed from the stage --from names");
  cmd->add_option("--from", o.from,
                  "With --replay: the stream the replay starts from: regions (tracking on), "
                  "hands (activity recognition on) or observations (the symbolic layer on; "
                  "default)");
  cmd->add_option("--models", o.models,
                  "Trained two-hand gesture models (default: the domain's models file)");
  cmd->add_option("--domain", o.domain,
                  "Recognition domain: a name under data/domains/ or a folder (default "
                  "construction), as `werkbank gestures recognise --domain`");
  cmd->add_option("--skin-options", o.skin_options,
                  "Skin segmentation options (default data/skin/options.json), as `werkbank "
                  "skin run --options`");
  cmd->add_option("--skin-model", o.skin_model,
                  "Skin model the segmentation starts from (default data/skin/global-model.json), "
                  "as `werkbank skin run --init global --model`");
}

Status apply_person_camera_flags(const SourceFlags& o, pipeline::WorkbenchOptions& options) {
  options.person_camera.gesture_models = o.models;
  options.person_camera.domain = o.domain;
  options.person_camera.skin_options = o.skin_options;
  options.person_camera.skin_model = o.skin_model;
  options.table_camera.model = o.table_model;
  options.stages.table_camera = !o.table.empty();
  options.actions.models = o.action_models;
  options.actions.domain = o.action_domain;
  options.detector.connect_at_once = o.connect_at_once;
  const auto recognition = pipeline::table_recognition_from_string(o.table_recognition);
  if (!recognition)
    return Status::failure("--table-recognition must be whole, task-based or interval, got '" +
                           o.table_recognition + "'");
  options.table_camera.recognition = *recognition;
  options.table_camera.whole_image_every = o.whole_image_every;
  return options.table_camera.validate();
}

namespace {

// The person camera's source: a video/folder/camera, or a recorded regions/hands stream.
Result<std::unique_ptr<pipeline::Source>> person_source(const SourceFlags& o) {
  using Opened = Result<std::unique_ptr<pipeline::Source>>;
  const auto stream = pipeline::stream_type_from_string(o.person_stream);
  if (stream == pipeline::StreamType::image) {
    auto video = pipeline::VideoSource::open(o.person);
    if (!video) return video.error();
    return std::unique_ptr<pipeline::Source>(std::move(video).value());
  }
  if (stream != pipeline::StreamType::regions && stream != pipeline::StreamType::hands)
    return Opened::failure("--person-stream must be image, regions or hands, got " +
                           o.person_stream);
  auto lines = pipeline::JsonLinesSource::open(o.person, *stream);
  if (!lines) return lines.error();
  return std::unique_ptr<pipeline::Source>(std::move(lines).value());
}

}  // namespace

int add_sources(const SourceFlags& o, pipeline::Workbench& bench, const std::string& command,
                bool* person_failed) {
  // A person camera that cannot be opened (a camera index that is not there, a file that is
  // no video) ends the run when it is the only source; with other sources (and a caller that
  // asks) the run goes on without it and the caller exits 1 at the end.
  if (!o.person.empty()) {
    auto source = person_source(o);
    const bool others =
        !o.table.empty() || !o.observations.empty() || !o.objects.empty() || o.generate >= 0;
    if (!source && (!others || person_failed == nullptr)) {
      std::cerr << "werkbank " << command << ": " << source.error().message << "\n";
      return 2;
    }
    if (source) {
      bench.add_source(std::move(source).value());
    } else {
      std::cerr << "werkbank " << command << ": " << source.error().message
                << "; going on without the person camera\n";
      *person_failed = true;
    }
  }
  if (!o.table.empty()) {
    auto table = pipeline::VideoSource::open(o.table, pipeline::Camera::table);
    if (!table) {
      std::cerr << "werkbank " << command << ": --table: " << table.error().message << "\n";
      return 1;
    }
    bench.add_source(std::move(table).value());
  }
  std::vector<std::string> files = o.observations;
  files.insert(files.end(), o.objects.begin(), o.objects.end());
  for (const auto& file : files) {
    auto lines = pipeline::JsonLinesSource::open(file);
    if (!lines) {
      std::cerr << "werkbank " << command << ": " << lines.error().message << "\n";
      return 1;
    }
    bench.add_source(std::move(lines).value());
  }
  if (!o.replay.empty()) {
    const auto from = pipeline::stream_type_from_string(o.from);
    if (!from) {
      std::cerr << "werkbank " << command << ": --from must be regions, hands or observations, got "
                << o.from << "\n";
      return 2;
    }
    auto recorded = pipeline::recorded_sources(o.replay, *from);
    if (!recorded) {
      std::cerr << "werkbank " << command << ": --replay: " << recorded.error().message << "\n";
      return *from == pipeline::StreamType::image || *from == pipeline::StreamType::events ? 2 : 1;
    }
    for (auto& source : recorded.value()) bench.add_source(std::move(source));
  }
  if (o.generate >= 0)
    bench.add_source(scenarios::generated_session_source(static_cast<unsigned>(o.generate)));
  return 0;
}

}  // namespace werkbank::app
