// The symbolic layer and fusion as Workbench stages (symbolic_stages.hpp).
#include "werkbank/pipeline/symbolic_stages.hpp"

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::pipeline {

SymbolicStage::SymbolicStage(reasoning::PartMemoryOptions memory,
                             reasoning::ActionDetectorOptions detector, double activity_window)
    : session_(memory, detector, activity_window) {}

StageContract SymbolicStage::declared() {
  return {"symbolic layer", StreamType::observations, StreamType::events};
}

namespace {
std::vector<WorkbenchEvent> action_events(std::vector<reasoning::ActionEvent> events) {
  std::vector<WorkbenchEvent> out;
  for (auto& e : events) {
    WorkbenchEvent action;
    action.kind = WorkbenchEvent::Kind::action;
    action.t = e.t;
    action.action = std::move(e);
    out.push_back(std::move(action));
  }
  return out;
}
}  // namespace

std::vector<WorkbenchEvent> SymbolicStage::take_recognised(
    const reasoning::RecognisedHandAction& action) {
  return action_events(session_.take_recognised(action));
}

std::vector<WorkbenchEvent> SymbolicStage::advance(double t) {
  return action_events(session_.advance(t));
}

std::vector<WorkbenchEvent> SymbolicStage::process(const reasoning::Observation& observation,
                                                   double t) {
  std::vector<WorkbenchEvent> out = action_events(session_.advance(t));
  if (observation.stream == reasoning::StreamKind::action) {
    auto event = session_.apply_observed(observation);
    if (!event) {
      refusals_.push_back({observation, event.error().message});
      return out;
    }
    for (auto& a : action_events({std::move(event).value()})) out.push_back(std::move(a));
    return out;
  }
  const size_t activities = session_.activities_taken();
  for (auto& step : session_.process(observation)) {
    WorkbenchEvent change;
    change.kind = WorkbenchEvent::Kind::change;
    change.t = step.change.t;
    change.change = std::move(step.change);
    out.push_back(std::move(change));
    for (auto& a : action_events(std::move(step.events))) out.push_back(std::move(a));
  }
  // The activities taken now: the last ones activities() holds.
  const auto& taken = session_.activities();
  const size_t now = session_.activities_taken() - activities;
  for (size_t i = taken.size() - now; i < taken.size(); ++i) {
    WorkbenchEvent activity;
    activity.kind = WorkbenchEvent::Kind::activity;
    activity.t = t;
    activity.activity = taken[i].activity;
    out.push_back(std::move(activity));
  }
  // What the observation settled at once (a Connect with action_detector.connect_at_once).
  for (auto& a : action_events(session_.advance(t))) out.push_back(std::move(a));
  return out;
}

namespace {

void add_lines(const assembly::Assembly& a, const std::string& name,
               assembly::ProcessStructure& out) {
  const size_t at = out.lines.size();
  out.lines.push_back({name, {}, static_cast<int>(at) + 1});
  for (size_t i = 0; i < a.components().size(); ++i) {
    const auto& c = a.components()[i];
    if (c.is_part()) {
      out.lines[at].elements.push_back(assembly::to_string(c.part()));
      continue;
    }
    const std::string sub = name + "." + std::to_string(i + 1);
    out.lines[at].elements.push_back(sub);
    add_lines(c, sub, out);
  }
}

}  // namespace

assembly::ProcessStructure process_structure(const assembly::Assembly& built,
                                             const std::string& name) {
  assembly::ProcessStructure out;
  out.source = "process of " + name;
  if (built.is_part()) {
    out.lines.push_back({name, {assembly::to_string(built.part())}, 1});
    return out;
  }
  add_lines(built, name, out);
  return out;
}

FusionStage::FusionStage(db::Database* database, assembly::FusionOptions options)
    : database_(database), options_(options) {}

StageContract FusionStage::declared() {
  return {"assembly fusion", StreamType::events, StreamType::events};
}

std::vector<StoredAssembly> FusionStage::process(const reasoning::FusionHandOff& hand_off,
                                                 double t) {
  StoredAssembly stored;
  stored.t = t;
  stored.scene_id = hand_off.id;
  const auto process_graph = assembly::LiaisonGraph::from_assembly(hand_off.process);
  // §7.2: the visual structure is the recognised assembly; when the camera saw only parts,
  // the process structure stands for it (its connections are all the hands tell).
  const auto visual =
      hand_off.visual ? assembly::LiaisonGraph::from_assembly(*hand_off.visual) : process_graph;
  stored.process_lines = process_graph.line_texts();
  if (hand_off.visual) stored.visual_lines = visual.line_texts();
  std::optional<db::DatabaseAssemblyStore> store;
  if (database_) store.emplace(*database_);
  auto fused = assembly::fuse(visual, process_structure(hand_off.process, hand_off.id),
                              store ? &*store : nullptr, options_);
  assembly::LiaisonGraph graph = process_graph;
  if (fused) {
    graph = fused->fused;
    stored.report = fused->report;
  } else {
    stored.report.push_back("fusion failed (" + fused.error().message +
                            "); the process structure is stored");
  }
  stored.liaison_lines = graph.line_texts();
  stored.canonical_key = graph.canonical_key();
  // The notation survives when fusion confirmed the hands' structure.
  if (assembly::isomorphic(graph, process_graph))
    stored.notation = assembly::print_notation(hand_off.process);
  if (database_) {
    db::NewAssembly record;
    record.notation = stored.notation.empty() ? graph.print("\n") : stored.notation;
    record.source = db::Source::fused;
    auto added = database_->add_assembly(record);
    if (!added) {
      problems_.push_back("cannot store the placed assembly " + hand_off.id + ": " +
                          added.error().message);
      return {};
    }
    stored.database_id = added->id;
    stored.inserted = added->inserted;
  }
  return {stored};
}

}  // namespace werkbank::pipeline
