#pragma once
// The symbolic stages of the Workbench (docs/streams.md data flow, thesis Fig. 2.10 and §7.2):
//
//   observations ─[SymbolicStage]─> events (scene changes, actions, activities)
//                        │ fusion hand-offs of placed assemblies (p. 138)
//                        v
//                  [FusionStage] ─> stored assemblies (fused liaison graph in the database)
//
// SymbolicStage owns the one reasoning::SymbolicSession (part memory + action detector) and
// so the one SceneState. FusionStage fuses the process structure built by the hands with
// what the table camera saw (assembly::fuse), finds earlier subassemblies through the
// database (db::DatabaseAssemblyStore) and stores the result (db::Database, source fused).
//
//   SymbolicStage symbolic(memory, {}, 2.0);
//   FusionStage fusion(&database);
//   for (const auto& e : symbolic.process(observation, observation.t)) publish(e);
//   for (const auto& h : symbolic.take_fusion_hand_offs())
//     for (const auto& stored : fusion.process(h, h.t)) publish(stored);

#include <string>
#include <utility>
#include <vector>

#include "werkbank/assembly/fusion.hpp"
#include "werkbank/pipeline/stage.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::db {
class Database;
}

namespace werkbank::pipeline {

class SymbolicStage : public Stage<reasoning::Observation, WorkbenchEvent> {
 public:
  explicit SymbolicStage(reasoning::PartMemoryOptions memory = {},
                         reasoning::ActionDetectorOptions detector = {},
                         double activity_window = 2.0);
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
  // A scene change event before the action events it caused; an activity event for every
  // recognised activity taken; the action event of an observed explicit action
  // (StreamKind::action, SymbolicSession::apply_observed), or nothing and a refusal.
  std::vector<WorkbenchEvent> process(const reasoning::Observation& observation, double t) override;
  // The observed actions refused since the last call, each with its reason ("event pick:
  // the left hand already holds red-round-bolt"); they changed nothing.
  struct Refusal {
    reasoning::Observation observation;
    std::string reason;
  };
  std::vector<Refusal> take_refusals() { return std::exchange(refusals_, {}); }
  // A recognised action of the integrated recogniser (perception::to_hand_action of an
  // ActionRecogniser's event): the action events it caused, by the rule of
  // reasoning::ActionDetector::take_recognised. process() first applies the recognised
  // actions whose window has ended unconfirmed (their action events come first).
  std::vector<WorkbenchEvent> take_recognised(const reasoning::RecognisedHandAction& action);
  // Applies the recognised actions whose window ended unconfirmed before t (as process()
  // does first): their action events.
  std::vector<WorkbenchEvent> advance(double t);
  void start_from(const reasoning::SceneState& scene) { session_.start_from(scene); }
  // The placed assemblies handed on since the last call, in order.
  std::vector<reasoning::FusionHandOff> take_fusion_hand_offs() {
    return session_.take_fusion_hand_offs();
  }
  const reasoning::SymbolicSession& session() const { return session_; }

 private:
  reasoning::SymbolicSession session_;
  std::vector<Refusal> refusals_;
};

class FusionStage : public Stage<reasoning::FusionHandOff, StoredAssembly> {
 public:
  // `database` may be null: then the result is fused but not stored (database_id 0).
  explicit FusionStage(db::Database* database, assembly::FusionOptions options = {});
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
  // The fused and stored assembly; nothing when fusion or storage failed (take_problems).
  std::vector<StoredAssembly> process(const reasoning::FusionHandOff& hand_off, double t) override;
  std::vector<std::string> take_problems() { return std::exchange(problems_, {}); }

 private:
  db::Database* database_;
  assembly::FusionOptions options_;
  std::vector<std::string> problems_;
};

// The process structure of an assembly built by the hands, as fusion reads it: line 0
// `name: bolt - misc… - nut`, a nested subassembly as `name.k` with a line of its own.
assembly::ProcessStructure process_structure(const assembly::Assembly& built,
                                             const std::string& name);

}  // namespace werkbank::pipeline
