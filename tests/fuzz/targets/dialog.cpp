// The dialog (dialog/dialog.hpp, `werkbank dialog`): every input line is an utterance (or,
// when it reads as one, an action event line) answered on the demo's scene with a store of
// named assemblies. A reply always has words; nothing the person types crashes it.
#include <sstream>

#include "../fuzz_target.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/store.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/dialog/german.hpp"
#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/dialog/utterance.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/scene_io.hpp"

using namespace werkbank;

namespace {

const reasoning::SceneState& scene() {
  // The demo's scene (parts, an assembly, a full hand), as `werkbank dialog --scene` reads it.
  static const reasoning::SceneState s =
      *reasoning::load_scene(werkbank::data_file("dialog/demo_scene.json"));
  return s;
}

}  // namespace

WERKBANK_FUZZ_TARGET(dialog) {
  assembly::InMemoryAssemblyStore store;
  store.add("airplane", *assembly::parse_assembly("(red-round-bolt wood-bar3 yellow-cube)"));
  dialog::Dialog talk(&store);
  std::istringstream in{std::string(input)};
  // German too (dialog/german.hpp): every line is also read as German, and its reply
  // rewritten into German.
  dialog::Dialog german(&store);
  german.set_language(dialog::LanguageChoice::de);
  const auto& de = dialog::German::standard();
  for (std::string line; std::getline(in, line);) {
    (void)dialog::parse_utterance(line, dialog::Lexicon::standard(), {"airplane"});
    (void)dialog::parse_utterance(de.to_english(line), dialog::Lexicon::standard(), {"airplane"});
    (void)de.german_words(line, dialog::Lexicon::standard());
    (void)de.reply(line);
    if (auto event = reasoning::parse_action_event(line)) {
      (void)talk.observe(*event, scene());
      (void)german.observe(*event, scene());
      continue;
    }
    const auto reply = talk.respond(line, scene());
    FUZZ_CHECK(!reply.text.empty());
    FUZZ_CHECK(!german.respond(line, scene()).text.empty());
  }
}
