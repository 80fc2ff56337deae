// A speech evaluation's turns as JSON lines (speech_turn_lines.hpp).
#include "werkbank/eval/speech_turn_lines.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

namespace werkbank::eval {

void write_speech_turns(const SpeechEvaluation& evaluation, std::ostream& out) {
  for (const auto& t : evaluation.turns) {
    const auto& c = evaluation.conditions[t.condition];
    const nlohmann::json line = {{"voice", c.voice},
                                 {"validation", c.validation},
                                 {"wpm", c.words_per_minute},
                                 {"snr", c.snr_db},
                                 {"language", c.language},
                                 {"utterance", t.utterance},
                                 {"said", t.said},
                                 {"heard", t.heard},
                                 {"confidence", t.confidence},
                                 {"words", t.words},
                                 {"word_errors", t.word_errors},
                                 {"same_act", t.same_act},
                                 {"loop_heard", t.loop_heard},
                                 {"loop_margin", t.loop_margin}};
    out << line.dump() << "\n";
  }
}

}  // namespace werkbank::eval
