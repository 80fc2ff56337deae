#include "werkbank/eval/speech_evaluation_table.hpp"

#include <algorithm>
#include <fstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/speech_turn_lines.hpp"

namespace werkbank::eval {

Result<std::string> speech_evaluation_table(SpeechEvaluationRequest request,
                                            const Progress& progress) {
  auto table = dialog::UtteranceTable::load_file(request.table.empty()
                                                     ? data_file("dialog/utterances.json")
                                                     : std::filesystem::path(request.table));
  if (!table) return table.error();
  auto& o = request.options;
  if (request.quick) {
    o.voices = {"en-us"};
    o.words_per_minute = {160};
    o.snr_db = {20};
    o.every = 10;
  }
  auto& validation = o.validation_voices;
  validation.erase(std::remove(validation.begin(), validation.end(), "none"), validation.end());
  o.grammar_model = request.language != "general";
  o.general_model = request.language != "grammar";
  auto result = evaluate_speech(*table, o, progress);
  if (!result) return result.error();
  if (!request.turns.empty()) {
    std::ofstream out(request.turns);
    if (!out) return Error{request.turns + ": cannot write the turns"};
    write_speech_turns(*result, out);
  }
  return result->table();
}

}  // namespace werkbank::eval
