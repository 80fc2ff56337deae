#include "werkbank/speech/stored_names.hpp"

#include <filesystem>

#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::speech {

Result<std::vector<std::string>> stored_assembly_names(const std::string& file) {
  // A database the user names must be there; without one, the default database's names, or
  // none when there is none yet (a read-only command creates no database).
  if (file.empty() && !std::filesystem::exists(db::Database::default_path()))
    return std::vector<std::string>{};
  auto database = db::Database::open(
      file.empty() ? db::Database::default_path() : std::filesystem::path(file), {.create = false});
  if (!database) return database.error();
  return db::DatabaseAssemblyStore(database.value()).names();
}

Result<Recogniser> recogniser_with_names(const std::string& database, bool general) {
  RecogniserOptions options;
  options.language = general ? LanguageModel::general : LanguageModel::grammar;
  if (!general) {
    auto names = stored_assembly_names(database);
    if (!names) return names.error();
    options.names = *names;
  }
  return Recogniser::create(options);
}

std::string grammar_word_note(const Grammar& grammar) {
  std::string note = std::to_string(grammar.words.size()) + " words";
  if (!grammar.left_out.empty()) {
    note += "; left out (not in the pronunciation dictionary, or digits):";
    for (const auto& w : grammar.left_out) note += " " + w;
  }
  return note + "\n";
}

}  // namespace werkbank::speech
