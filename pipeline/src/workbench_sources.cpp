// Opening a Workbench and adding its sources (workbench_sources.hpp).
#include "werkbank/pipeline/workbench_sources.hpp"

#include <ostream>

namespace werkbank::pipeline {

std::optional<Workbench> open_workbench(const WorkbenchFiles& files, const std::string& command,
                                        WorkbenchOptions options, std::ostream& err) {
  auto memory = load_part_memory_options(files.options_file, files.unfiltered);
  if (!memory) {
    err << "werkbank " << command << ": " << memory.error().message << "\n";
    return std::nullopt;
  }
  options.memory = memory.value();
  options.database = files.database;
  options.bench = files.bench;
  options.record = files.record;
  auto workbench = Workbench::create(options);
  if (!workbench) {
    err << "werkbank " << command << ": " << workbench.error().message << "\n";
    return std::nullopt;
  }
  workbench.value().on_problem([command, &err](const std::string& p) {
    err << "werkbank " << command << ": " << p << "\n";
  });
  return std::move(workbench).value();
}

Status apply_camera_options(const SourceOptions& o, WorkbenchOptions& options) {
  options.person_camera.gesture_models = o.models;
  options.person_camera.domain = o.domain;
  options.person_camera.skin_options = o.skin_options;
  options.person_camera.skin_model = o.skin_model;
  options.table_camera.model = o.table_model;
  options.stages.table_camera = !o.table.empty();
  options.actions.models = o.action_models;
  options.actions.domain = o.action_domain;
  options.detector.connect_at_once = o.connect_at_once;
  // `werkbank run` keeps the two-hand model's rule for now: the tracked hands the Workbench
  // would hand to the symbolic layer are not in a recording's observations, so a replay from
  // them would end at another scene time (RecordedRun.AReplayFromEachStageGivesTheSameEvents).
  options.detector.use_hand_positions = false;
  const auto recognition = table_recognition_from_string(o.table_recognition);
  if (!recognition)
    return Status::failure(
        "--table-recognition must be whole, task-based, interval or changed, got '" +
        o.table_recognition + "'");
  options.table_camera.recognition = *recognition;
  options.table_camera.whole_image_every = o.whole_image_every;
  return options.table_camera.validate();
}

namespace {

// The person camera's source: a video/folder/camera, or a recorded regions/hands stream.
Result<std::unique_ptr<Source>> person_source(const SourceOptions& o) {
  using Opened = Result<std::unique_ptr<Source>>;
  const auto stream = stream_type_from_string(o.person_stream);
  if (stream == StreamType::image) {
    auto video = VideoSource::open(o.person, Camera::person, 0, o.fps);
    if (!video) return video.error();
    return std::unique_ptr<Source>(std::move(video).value());
  }
  if (stream != StreamType::regions && stream != StreamType::hands)
    return Opened::failure("--person-stream must be image, regions or hands, got " +
                           o.person_stream);
  auto lines = JsonLinesSource::open(o.person, *stream);
  if (!lines) return lines.error();
  return std::unique_ptr<Source>(std::move(lines).value());
}

// A recording replayed from the stage `o.from` names; 0 or the exit code (printed).
int add_recorded(const SourceOptions& o, Workbench& bench, const std::string& command,
                 std::ostream& err) {
  const auto from = stream_type_from_string(o.from);
  if (!from) {
    err << "werkbank " << command << ": --from must be regions, hands or observations, got "
        << o.from << "\n";
    return 2;
  }
  auto recorded = recorded_sources(o.replay, *from);
  if (!recorded) {
    err << "werkbank " << command << ": --replay: " << recorded.error().message << "\n";
    return *from == StreamType::image || *from == StreamType::events ? 2 : 1;
  }
  for (auto& source : recorded.value()) bench.add_source(std::move(source));
  return 0;
}

}  // namespace

int add_sources(const SourceOptions& o, Workbench& bench, const std::string& command,
                std::ostream& err, bool* person_failed) {
  // A person camera that cannot be opened (a camera index that is not there, a file that is
  // no video) ends the run when it is the only source; with other sources (and a caller that
  // asks) the run goes on without it and the caller exits 1 at the end.
  if (!o.person.empty()) {
    const auto stream = stream_type_from_string(o.person_stream);
    if (stream != StreamType::image && stream != StreamType::regions &&
        stream != StreamType::hands) {
      err << "werkbank " << command << ": --person-stream must be image, regions or hands, got "
          << o.person_stream << "\n";
      return 2;
    }
    auto source = person_source(o);
    const bool others =
        !o.table.empty() || !o.observations.empty() || !o.objects.empty() || o.generate >= 0;
    if (!source && (!others || person_failed == nullptr)) {
      err << "werkbank " << command << ": " << source.error().message << "\n";
      return 1;
    }
    if (source) {
      bench.add_source(std::move(source).value());
    } else {
      err << "werkbank " << command << ": " << source.error().message
          << "; going on without the person camera\n";
      *person_failed = true;
    }
  }
  if (!o.table.empty()) {
    auto table = VideoSource::open(o.table, Camera::table);
    if (!table) {
      err << "werkbank " << command << ": --table: " << table.error().message << "\n";
      return 1;
    }
    bench.add_source(std::move(table).value());
  }
  std::vector<std::string> files = o.observations;
  files.insert(files.end(), o.objects.begin(), o.objects.end());
  for (const auto& file : files) {
    auto lines = JsonLinesSource::open(file);
    if (!lines) {
      err << "werkbank " << command << ": " << lines.error().message << "\n";
      return 1;
    }
    bench.add_source(std::move(lines).value());
  }
  if (!o.replay.empty()) return add_recorded(o, bench, command, err);
  return 0;
}

}  // namespace werkbank::pipeline
