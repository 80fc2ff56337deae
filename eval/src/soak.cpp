// The soak run (soak.hpp).
#include "werkbank/eval/soak.hpp"

#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>

#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::eval {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Resident memory of this process, megabytes (/proc/self/statm: pages).
double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

// One line of /proc/self/status in megabytes ("RssAnon:     1234 kB"), 0 when absent.
double status_mb(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1e3;
  return 0;
}

// What the program has allocated and not freed, megabytes (glibc's mallinfo2: the bytes of
// chunks in use plus those of large blocks mapped on their own).
double heap_in_use_mb() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd) / 1e6;
}

// The person camera without end: generated persons' construction sequences, one after the
// other, each frame rendered when it is due.
class PersonStream {
 public:
  explicit PersonStream(std::uint64_t seed) : seed_(seed) { next_sequence(); }
  double t() const { return offset_ + frame_ / sequence_.frame_rate; }
  pipeline::Image take() {
    sim::PersonCameraOptions camera;
    camera.seed = seed_ + static_cast<std::uint64_t>(count_);
    pipeline::Image image{t(), sim::render_person_frame(sequence_, frame_, camera)};
    if (++frame_ >= sequence_.frames()) {
      offset_ += sequence_.frames() / sequence_.frame_rate;
      next_sequence();
    }
    return image;
  }

 private:
  void next_sequence() {
    // Persons 101-106 are never used in training (eval/activity_evaluation.hpp).
    sequence_ = sim::generate_construction_sequence(sim::SimPerson::random(101 + count_ % 6, seed_),
                                                    seed_ + static_cast<std::uint64_t>(count_));
    ++count_;
    frame_ = 0;
  }
  std::uint64_t seed_;
  sim::ActivitySequence sequence_;
  int count_ = 0, frame_ = 0;
  double offset_ = 0;
};

// The table camera without end: generated construction sessions, one after the other.
// Between two, the person clears the table and puts the finished assemblies away, out of
// both cameras' view (starts_session(): the caller empties table and hands).
class TableStream {
 public:
  explicit TableStream(std::uint64_t seed) : rng_(static_cast<unsigned>(seed)) { next_session(); }
  double t() const { return offset_ + session_.frames[index_].t; }
  // The next frame is the first of a session after the first one.
  bool starts_session() const { return index_ == 0 && offset_ > 0; }
  reasoning::Observation take() {
    reasoning::Observation o;
    o.stream = reasoning::StreamKind::table;
    o.table = session_.frames[index_];
    o.table.t = t();
    o.t = o.table.t;
    if (++index_ >= session_.frames.size()) {
      offset_ += session_.frames.back().t + 2.0;
      next_session();
    }
    return o;
  }

 private:
  void next_session() {
    do session_ = sim::generate_session(rng_, sim::GeneratorOptions{});
    while (session_.frames.empty());
    index_ = 0;
  }
  std::mt19937 rng_;
  sim::GeneratedSession session_;
  std::size_t index_ = 0;
  double offset_ = 0;
};

// What a person says now and then (every 15 s of stream time).
class TextStream {
 public:
  double t() const { return 7.5 + 15.0 * static_cast<double>(count_); }
  reasoning::Observation take() {
    static const char* const kUtterances[] = {"what is in my left hand?", "take the red bolt",
                                              "how many bolts are there?", "what can I put on it?",
                                              "where is the cube?"};
    reasoning::Observation o;
    o.stream = reasoning::StreamKind::text;
    o.t = t();
    o.text = kUtterances[count_ % 5];
    ++count_;
    return o;
  }

 private:
  long count_ = 0;
};

Result<std::string> trained_models(const SoakOptions& options, const fs::path& folder,
                                   double& seconds) {
  if (!options.models.empty()) return options.models;
  const auto started = Clock::now();
  auto domain = perception::load_domain("construction");
  if (!domain) return domain.error();
  auto spec = perception::GestureModelSet::load_file(domain->models_file);
  if (!spec) return spec.error();
  ActivityTrainingOptions training;
  training.persons = options.training_persons;
  training.sequences_per_person = options.training_sequences;
  training.seed = options.seed;
  auto models = train_construction_models(*spec, *domain, training);
  if (!models) return models.error();
  const fs::path file = folder / "models.json";
  std::ofstream out(file);
  out << models->to_json();
  if (!out) return Result<std::string>::failure("cannot write " + file.string());
  seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return file.string();
}

}  // namespace

double SoakReport::memory_growth() const {
  if (windows.size() < 2) return 0;
  return windows.back().rss_mb / windows.front().rss_mb - 1;
}

double SoakReport::time_growth() const {
  if (windows.size() < 2) return 0;
  return windows.back().cpu_ms_per_frame / windows.front().cpu_ms_per_frame - 1;
}

long SoakReport::total(long SoakWindow::*count) const {
  long sum = 0;
  for (const auto& w : windows) sum += w.*count;
  return sum;
}

Result<SoakReport> run_soak(const SoakOptions& options,
                            const std::function<void(const SoakWindow&)>& progress) {
  if (!(options.seconds > 0) || !(options.window > 0) || options.window > options.seconds)
    return Result<SoakReport>::failure("the soak needs 0 < window <= seconds, got window " +
                                       std::to_string(options.window) + " and seconds " +
                                       std::to_string(options.seconds));
  const fs::path folder = fs::temp_directory_path() / ("werkbank-soak-" + std::to_string(getpid()));
  fs::create_directories(folder);
  struct Cleanup {
    fs::path folder;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(folder, ignored);
    }
  } cleanup{folder};

  SoakReport report;
  auto models = trained_models(options, folder, report.training_seconds);
  if (!models) return models.error();
  pipeline::WorkbenchOptions workbench_options;
  workbench_options.person_camera.gesture_models = *models;
  workbench_options.database =
      options.database.empty() ? (folder / "soak.db").string() : options.database;
  workbench_options.session_title = "werkbank soak";
  if (options.history_limit > 0) workbench_options.detector.history_limit = options.history_limit;
  auto workbench = pipeline::Workbench::create(workbench_options);
  if (!workbench) return workbench.error();
  auto& bench = workbench.value();
  auto database = db::Database::open(workbench_options.database);
  if (!database) return database.error();
  db::DatabaseAssemblyStore store(database.value());
  dialog::Dialog dialog(&store);
  pipeline::attach_dialog(bench, dialog);

  SoakWindow window;
  bench.subscribe([&window](const pipeline::WorkbenchEvent& e) {
    using Kind = pipeline::WorkbenchEvent::Kind;
    if (e.kind == Kind::activity) ++window.activities;
    if (e.kind == Kind::action) ++window.actions;
    if (e.kind == Kind::stored) ++window.stored;
    if (e.kind == Kind::reply) ++window.replies;
  });
  bench.on_problem([&report](const std::string& p) {
    if (++report.problem_count <= 5) report.problems.push_back(p);
  });

  PersonStream person(options.seed);
  TableStream table(options.seed);
  TextStream text;
  double frame_seconds = 0, frame_cpu_seconds = 0;
  double window_end = options.window;
  for (;;) {
    const double t = std::min({person.t(), table.t(), text.t()});
    if (t >= window_end) {
      window.t_end = window_end;
      window.ms_per_frame = window.frames ? 1000.0 * frame_seconds / window.frames : 0;
      window.cpu_ms_per_frame = window.frames ? 1000.0 * frame_cpu_seconds / window.frames : 0;
      window.rss_mb = resident_mb();
      window.rss_anon_mb = status_mb("RssAnon");
      window.rss_file_mb = status_mb("RssFile");
      window.heap_mb = heap_in_use_mb();
      report.windows.push_back(window);
      if (progress) progress(window);
      window = SoakWindow{};
      frame_seconds = frame_cpu_seconds = 0;
      if (window_end >= options.seconds - 1e-9) break;
      window_end = std::min(window_end + options.window, options.seconds);
    }
    Status pushed = ok_status();
    if (t == person.t()) {
      auto image = person.take();
      const auto started = Clock::now();
      const double cpu_started = thread_cpu_seconds();
      pushed = bench.push(image);
      frame_cpu_seconds += thread_cpu_seconds() - cpu_started;
      frame_seconds += std::chrono::duration<double>(Clock::now() - started).count();
      ++window.frames;
    } else if (t == table.t()) {
      // A generated session starts on an empty table with empty hands: what the last one
      // built is taken away (without this the hand that took it holds it forever, every
      // later session's parts are added to it and nothing is placed again). The history and
      // the ids go on.
      if (table.starts_session()) {
        reasoning::SceneState cleared = bench.scene();
        cleared.table.clear();
        cleared.hands = {};
        bench.start_from(cleared);
      }
      pushed = bench.push(table.take());
    } else {
      pushed = bench.push(text.take());
    }
    if (!pushed) return pushed.error();
  }
  return report;
}

}  // namespace werkbank::eval
