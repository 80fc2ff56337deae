// Replaying an observation stream, printing the Workbench's events (replay.hpp).
#include "werkbank/pipeline/replay.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/pipeline/streams.hpp"

namespace werkbank::pipeline {
namespace {

using namespace werkbank::reasoning;

// Session times with two decimals; times no session reaches (a hostile -1.797e308 printed
// 309 digits) in scientific notation.
std::string seconds(double t) {
  std::ostringstream out;
  if (std::abs(t) < 1e9)
    out << std::fixed << std::setprecision(2) << t;
  else
    out << std::setprecision(4) << t;
  return out.str();
}

// Prints the Workbench's events as they happen (ReplayPrinting says how).
class ReplayPrinter {
 public:
  ReplayPrinter(std::ostream& out, const ReplayPrinting& printing)
      : out_(out),
        json_(printing.json),
        show_changes_(printing.changes),
        show_stored_(printing.stored) {}

  void operator()(const WorkbenchEvent& e) {
    switch (e.kind) {
      case WorkbenchEvent::Kind::change:
        pending_ = e.change;
        if (show_changes_) flush_change();
        return;
      case WorkbenchEvent::Kind::action:
        if (json_) {
          out_ << to_json_line(e.action) << "\n";
          return;
        }
        flush_change();
        out_ << "    " << describe(e.action) << "\n";
        if (e.action.kind != ActionKind::fusion)
          out_ << "      hands: " << describe(e.action.hands) << "\n";
        return;
      case WorkbenchEvent::Kind::activity:
        if (json_) {
          out_ << to_json_line(e) << "\n";
          return;
        }
        // The model, then what the domain says it means: "Connect (connect Put, p_end 0.29)".
        out_ << "t=" << seconds(e.t) << "  activity: " << e.activity.model << " (";
        if (e.activity.hand) out_ << to_string(*e.activity.hand) << " hand, ";
        if (!e.activity.action.empty()) out_ << e.activity.action << ", ";
        if (!e.activity.connect.empty()) out_ << e.activity.connect << ", ";
        out_ << "p_end " << std::setprecision(3) << e.activity.p_end << std::setprecision(6)
             << ")\n";
        return;
      case WorkbenchEvent::Kind::stored:
        if (!show_stored_) return;
        if (json_) {
          out_ << to_json_line(e) << "\n";
          return;
        }
        out_ << "    Stored " << e.stored.scene_id << " as assembly #" << e.stored.database_id
             << (e.stored.inserted ? " (new)" : " (known)") << ": " << e.stored.canonical_key
             << "\n";
        return;
      case WorkbenchEvent::Kind::reply:
        return;
    }
  }

 private:
  void flush_change() {
    if (!pending_) return;
    out_ << "t=" << seconds(pending_->t) << "  " << to_string(pending_->kind) << ": "
         << pending_->reason << "\n";
    pending_.reset();
  }

  std::ostream& out_;
  bool json_, show_changes_, show_stored_;
  std::optional<SceneChange> pending_;
};

}  // namespace

int replay(Workbench& workbench, const ReplayPrinting& printing, std::ostream& out,
           std::ostream& err) {
  workbench.subscribe(ReplayPrinter(out, printing));
  if (auto s = workbench.run(); !s) {
    err << "werkbank replay: " << s.error().message << "\n";
    return 1;
  }
  const auto snapshot = workbench.snapshot();
  if (printing.json) {
    out << "{\"scene\":" << to_json(snapshot.scene) << "}\n";
    return 0;
  }
  out << "\nat t=" << seconds(snapshot.scene.t) << ", after " << snapshot.observations
      << " observations:\n"
      << describe(snapshot.scene);
  return 0;
}

int run_replay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
  auto source = JsonLinesSource::open(options.file);
  if (!source) {
    err << "werkbank replay: cannot open observation stream " << options.file << "\n";
    return 1;
  }
  WorkbenchOptions wo;
  wo.session_title = "replay " + options.file;
  auto bench = open_workbench(options.files, "replay", wo, err);
  if (!bench) return 1;
  bench->add_source(std::move(source).value());
  return replay(*bench, {options.json, options.changes, !options.files.database.empty()}, out, err);
}

int replay_demo(std::ostream& out, std::map<std::string, std::string>& facts) {
  const auto file = data_file("sessions/demo-session.jsonl");
  auto source = JsonLinesSource::open(file.string());
  auto memory = load_part_memory_options("");
  if (!source || !memory) {
    out << (source ? memory.error().message : source.error().message) << "\n";
    return 1;
  }
  WorkbenchOptions wo;
  wo.memory = memory.value();
  auto workbench = Workbench::create(wo);
  if (!workbench) {
    out << workbench.error().message << "\n";
    return 1;
  }
  auto& bench = workbench.value();
  bench.on_problem([&out](const std::string& p) { out << "  " << p << "\n"; });
  bench.add_source(std::move(source).value());
  // The introduction names the number of table images, so count them first.
  int images = 0;
  if (auto counted = JsonLinesSource::open(file.string())) {
    while (auto packet = counted.value()->next()) ++images;
  }
  out << "A recorded construction session (" << file.filename().string() << ", " << images
      << " table images,\n10 per second, with occlusions, label flips, spurious "
         "detections and dropped images)\nreplayed through the part memory and the "
         "action rules of Fig. 2.12: each inferred action\nwith its reason and the hand "
         "states after it (hand 1 = left, hand 2 = right):\n\n";
  if (int code = replay(bench, {}, out, std::cerr); code != 0) return code;
  const auto& stats = bench.session().memory().statistics();
  out << "\nThe part memory bridged " << stats.bridged_gaps << " short occlusions, replaced "
      << stats.replaced_labels << " flipped labels and dropped " << stats.dropped_candidates
      << " spurious detections.\n";
  for (const auto& item : bench.scene().table)
    if (item.is_assembly) facts["reasoning.assembly"] = item.notation;
  facts["reasoning.scene"] = to_json(bench.scene());
  return 0;
}

}  // namespace werkbank::pipeline
