#pragma once
// The assembly database's names in the speech front-end (`werkbank speech grammar|recognise`):
// the names the grammar holds, the recogniser made with them, and the note on the grammar's
// words.
//
//   auto recogniser = recogniser_with_names("", false);   // the default database's names
//   std::cerr << grammar_word_note(*pronounceable_grammar(*stored_assembly_names("")));

#include <string>
#include <vector>

#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"

namespace werkbank::speech {

// The names of the assemblies in the database `file` ("" = db::Database::default_path()).
Result<std::vector<std::string>> stored_assembly_names(const std::string& file);

// The grammar's recogniser with the names of `database`, or (`general`) PocketSphinx's general
// English model without them.
Result<Recogniser> recogniser_with_names(const std::string& database, bool general);

// "N words" and, when some were left out, "; left out (not in the pronunciation dictionary,
// or digits): W W …", with a newline.
std::string grammar_word_note(const Grammar& grammar);

}  // namespace werkbank::speech
