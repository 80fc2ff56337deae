#pragma once
// The generated action sequences of `werkbank actions generate` and the demo sections of
// action recognition with object context (`werkbank demo`, thesis Ch. 6): a validation
// person's construction sequence through both hands' recognisers, and the office domain's
// seven actions with their unified context areas.
//
//   auto [sequence, scene] = generate_actions({"construction", 101, 0, 2});
//   for (const auto& t : scene.truth) std::cerr << truth_text(t) << "\n";

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/sim/action_scene.hpp"

namespace werkbank::eval {

// Which generated sequence: as `werkbank eval actions` seeds its test sequences.
struct ActionSequenceChoice {
  std::string domain = "construction";  // or "office"
  int person = 101;                     // a test person
  int sequence = 0;                     // of that person
  std::uint64_t seed = 2;
  int repetitions = 10;  // office: of each action
};

// A generated test sequence and its symbolic scene (objects per frame, the truth).
struct GeneratedActions {
  sim::ActivitySequence sequence;
  sim::ActionScene scene;
};
GeneratedActions generate_actions(const ActionSequenceChoice& choice);

// One truth entry in words: "pick left o3 (red round-bolt)", "touch right o4 (keyboard)".
std::string truth_text(const sim::ActionTruth& truth);

// `choice`'s sequence as an objects line and a hands line per frame, or with a `labelled`
// domain as its labelled stream (hands lines and label lines, perception/actions/
// action_examples.hpp; construction only).
Result<std::string> generated_actions_text(const GeneratedActions& generated,
                                           const perception::ActionDomain* labelled = nullptr);
// One "truth: …" line per action of the sequence (an office one with its activity first).
std::string truth_lines(const GeneratedActions& generated, bool office);
// The training set of `werkbank actions train --generated` (persons and sequences of `train`)
// as labelled streams dir/pP-sK.jsonl; how many files were written.
Result<int> write_training_streams(const perception::ActionDomain& domain,
                                   const ActivityTrainingOptions& train,
                                   const std::filesystem::path& dir);

// The construction demo on `out`: models trained on generated persons, validation person 202's
// sequence 1 with each recognised action, its P_O shares and the hand contents, then the truth.
// 1 after a message on `out` when the models cannot be trained.
int actions_demo(std::ostream& out);
// The office demo on `out`, and the picture of the heaviest areas written to `picture` (SVG).
int office_demo(std::ostream& out, const std::filesystem::path& picture);

}  // namespace werkbank::eval
