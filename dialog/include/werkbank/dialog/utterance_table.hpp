#pragma once
// The dialog's table-driven utterance set (data/dialog/utterances.json): one scene, the
// stored names, and cases of (turns before, utterance, expected act, referents, action, a
// phrase of the reply, candidates). The dialog's tests check every case; the speech
// evaluation speaks every utterance and compares what the dialog makes of the words heard.
//
//   auto table = UtteranceTable::load_file(data_file("dialog/utterances.json"));
//   auto store = table->store();               // the names, with their plans
//   table->cases[0].utterance;                 // "take the red bolt"

#include <filesystem>
#include <string>
#include <vector>

#include "werkbank/assembly/store.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::dialog {

struct UtteranceCase {
  std::string language = "en";      // "lang": en or de
  std::vector<std::string> before;  // utterances, or '{' event lines
  std::string utterance;
  std::string act;
  std::vector<std::string> referents;
  std::string verb, object, target;  // the action, or "" when none is expected
  std::string reply_contains;        // "" when not checked
  std::vector<std::string> candidates;
};

struct StoredName {
  std::string name;
  std::string assembly;  // the notation
  std::string plan;      // "" when none
};

struct UtteranceTable {
  reasoning::SceneState scene;
  std::vector<StoredName> names;
  std::vector<UtteranceCase> cases;

  // A fresh store with the names (and their plans); fails when one does not parse.
  Result<assembly::InMemoryAssemblyStore> store() const;

  static Result<UtteranceTable> parse(std::string_view json_text, std::string_view source);
  static Result<UtteranceTable> load_file(const std::filesystem::path& path);
};

}  // namespace werkbank::dialog
