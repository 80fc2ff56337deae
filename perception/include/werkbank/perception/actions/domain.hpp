#pragma once
// A recognition domain as data (CONVENTIONS.md 12, "the engine is code, the domain is data"):
// which gesture models the recogniser runs, which catalogue its objects come from, which
// post-processors refine a recognised parent model (the Put/Screw classification of a
// Connect, thesis p. 106-107), and for every parent model the hand that acts and the
// symbolic action it means. The recognisers know no baufix; data/domains/construction/ does.
//
//   auto domain = Domain::load(data_file("domains/construction/domain.json"));
//   auto models = GestureModelSet::load_file(domain->models_file);
//   ActivityRecogniser recogniser(*models, *domain);
//
// The file (paths relative to its folder):
//   {"name":"construction","models":"../../gestures/construction.json",
//    "catalogue":"../../parts.json",
//    "post_processors":{"put_screw":{"start_child":"Approach","end_child":"Move away",
//                                    "reject_factor":3}},
//    "activities":[{"parent":"Pick/Place L","hand":"left","action":"pick_or_place"},
//                  {"parent":"Connect","hand":"both","action":"connect",
//                   "post_processor":"put_screw"}]}
// A bad file is an error naming the file and the field: "domain.json: activities[2].hand
// must be left, right, both or none, got 'middle'".

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::perception {

// The Put/Screw post-processing of p. 106-107: recording starts at `start_child`; when the next
// recognised child model is `end_child`, the recording of the trigger parent is classified.
struct PutScrewParameters {
  std::string start_child = "Approach";
  std::string end_child = "Move away";
  // Rejection distance = factor x the largest distance of a training example to its nearest
  // reference (p. 107: "an empirically determined threshold"); > 0.
  double reject_factor = 3.0;
};

// What a recognised parent model means.
struct DomainActivity {
  std::string parent;                   // the parent model's name in the models file
  std::optional<reasoning::Hand> hand;  // the acting hand; nullopt for both hands or none
  bool both_hands = false;              // "both": the two hands act together
  std::string action;                   // the symbolic action ("pick_or_place", "connect"), or ""
  std::string post_processor;           // "put_screw" or ""
};

class Domain {
 public:
  std::string name;
  std::string about;
  std::filesystem::path file;            // the domain file it was read from
  std::filesystem::path models_file;     // gesture models (spec or trained), absolute
  std::filesystem::path catalogue_file;  // object catalogue, absolute ("" when none)
  std::optional<PutScrewParameters> put_screw;
  std::vector<DomainActivity> activities;

  // The activity entry of `parent`, or nullptr when the domain does not name it.
  const DomainActivity* activity(const std::string& parent) const;
  // The parent whose recognitions the Put/Screw post-processor refines ("" when none).
  std::string put_screw_parent() const;

  // Every named parent and child exists in `models`; the error names the domain file.
  Status check(const GestureModelSet& models) const;

  static Result<Domain> load(const std::filesystem::path& file);
  // `folder` resolves the relative paths; `where` names the text in messages.
  static Result<Domain> parse(const std::string& json_text, const std::string& where,
                              const std::filesystem::path& folder);
};

// A domain by name (data/domains/NAME/domain.json; a name is a word without '/' that does not
// end in ".json") or by path (a file or its folder), as load_action_domain.
Result<Domain> load_domain(const std::string& name_or_path);

}  // namespace werkbank::perception
