// Speaking the dialog's utterances to the recogniser and comparing the dialog's acts.
#include "werkbank/eval/speech_evaluation.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <optional>
#include <sstream>

#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::eval {
namespace {

struct Outcome {
  std::string act;
  std::vector<std::string> referents;
  bool operator==(const Outcome&) const = default;
};

// What the dialog makes of `text` after the case's turns before; `names` gets the names
// it then knows (the grammar must hold them).
Result<Outcome> outcome(const dialog::UtteranceTable& table, const dialog::UtteranceCase& c,
                        std::string_view text, std::vector<std::string>* names = nullptr) {
  auto store = table.store();
  if (!store) return Result<Outcome>::failure(store.error().message);
  pipeline::Conversation conversation(table.scene, &store.value());
  for (const auto& line : c.before) conversation.line(line);
  if (names) {
    auto known = store.value().names();
    if (known) *names = known.value();
  }
  const auto reply = conversation.respond(text);
  return Outcome{std::string(dialog::to_string(reply.act)), reply.referents};
}

std::string percent(double share) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f %%", 100 * share);
  return text;
}

}  // namespace

double choose_threshold(const std::vector<SpokenTurn>& turns) {
  double best = 0;
  int best_cost = -1;
  for (int step = 0; step < 20; ++step) {
    const double t = step / 20.0;
    int cost = 0;
    for (const auto& turn : turns) cost += turn.confidence >= t ? !turn.same_act : turn.same_act;
    if (best_cost < 0 || cost < best_cost) {
      best_cost = cost;
      best = t;
    }
  }
  return best;
}

UtteranceSplit utterance_split(std::size_t count, std::size_t every, std::size_t first,
                               bool with_validation) {
  UtteranceSplit split;
  bool to_validation = with_validation;
  for (std::size_t i = first; i < count; i += std::max<std::size_t>(1, every)) {
    (to_validation ? split.validation : split.reported).push_back(i);
    if (with_validation) to_validation = !to_validation;
  }
  return split;
}

Result<SpeechEvaluation> evaluate_speech(const dialog::UtteranceTable& table,
                                         const SpeechEvaluationOptions& options,
                                         const Progress& progress) {
  using R = Result<SpeechEvaluation>;
  if (!speech::speech_engines_available())
    return R::failure(speech::speech_engines_missing_message());
  const auto& lexicon = dialog::Lexicon::standard();
  std::optional<speech::Recogniser> grammar, general;
  if (options.grammar_model) {
    auto created = speech::Recogniser::create({});
    if (!created) return R::failure(created.error().message);
    grammar.emplace(std::move(created).value());
  }
  if (options.general_model) {
    speech::RecogniserOptions o;
    o.language = speech::LanguageModel::general;
    auto g = speech::Recogniser::create(o);
    if (!g) return R::failure(g.error().message);
    general.emplace(std::move(g).value());
  }

  // The utterances spoken, what the typed text gets, and the names the grammar must hold.
  struct Spoken {
    std::size_t index;  // among the English cases
    const dialog::UtteranceCase* c;
    std::string words;
    Outcome typed;
    std::vector<std::string> names;
    bool validation = false;  // spoken by the validation voices (else by the reported ones)
  };
  SpeechEvaluation result;
  std::vector<Spoken> spoken;
  // The recogniser's grammar is English (speech/grammar.hpp): the German cases are not spoken.
  std::vector<const dialog::UtteranceCase*> english;
  for (const auto& c : table.cases)
    if (c.language == "en") english.push_back(&c);
  const auto split = utterance_split(english.size(), options.every, options.first,
                                     !options.validation_voices.empty());
  std::vector<std::pair<std::size_t, bool>> taken;  // index, for the validation voices
  for (std::size_t i : split.validation) taken.emplace_back(i, true);
  for (std::size_t i : split.reported) taken.emplace_back(i, false);
  for (const auto& [i, for_validation] : taken) {
    const auto& c = *english[i];
    Spoken s{i, &c, speech::spoken_words(c.utterance, lexicon), {}, {}, for_validation};
    if (s.words.empty()) {
      ++result.skipped;
      continue;
    }
    auto typed = outcome(table, c, c.utterance, &s.names);
    if (!typed) return R::failure(typed.error().message);
    s.typed = *typed;
    spoken.push_back(std::move(s));
  }
  result.utterances = static_cast<int>(spoken.size());

  std::vector<std::pair<std::string, bool>> voices;
  for (const auto& v : options.validation_voices) voices.emplace_back(v, true);
  for (const auto& v : options.voices) voices.emplace_back(v, false);
  std::vector<SpokenTurn> validation_turns;
  std::map<std::size_t, std::vector<SpokenTurn>> turns_of;  // condition index -> its turns
  std::vector<std::string> grammar_names;
  for (const auto& [voice, validation] : voices) {
    for (int wpm : options.words_per_minute) {
      std::vector<speech::Audio> clean;
      for (const auto& s : spoken) {
        if (s.validation != validation) {
          clean.emplace_back();  // spoken by the other voices
          continue;
        }
        auto audio = speech::synthesise(s.c->utterance, {voice, wpm});
        if (!audio) return R::failure(audio.error().message);
        clean.push_back(speech::resample(*audio, 16000));
      }
      for (double snr : options.snr_db) {
        for (int lm = 0; lm < 2; ++lm) {
          if (!(lm == 0 ? grammar : general)) continue;
          SpeechCondition row{voice, wpm, snr, lm == 0 ? "grammar" : "general", validation};
          auto& recogniser = lm == 0 ? *grammar : *general;
          std::vector<SpokenTurn> turns;
          for (std::size_t k = 0; k < spoken.size(); ++k) {
            const auto& s = spoken[k];
            if (s.validation != validation) continue;
            if (lm == 0 && s.names != grammar_names) {
              if (auto set = recogniser.set_names(s.names); !set)
                return R::failure(set.error().message);
              grammar_names = s.names;
            }
            const auto noisy =
                speech::with_noise(clean[k], snr, options.seed + static_cast<std::uint32_t>(k));
            // Processor time of this one thread (the machine may be shared): real-time
            // factor on one core.
            const std::clock_t start = std::clock();
            auto heard = recogniser.recognise(noisy);
            row.decode_seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
            if (!heard) return R::failure(heard.error().message);
            row.audio_seconds += noisy.seconds();
            const auto errors = speech::word_errors(s.words, heard->text);
            row.words += errors.words;
            row.word_errors += errors.errors;
            auto got = outcome(table, *s.c, heard->text);
            if (!got) return R::failure(got.error().message);
            const bool same = *got == s.typed;
            row.same_act += same;
            ++row.utterances;
            turns.push_back({heard->confidence, same});
            result.turns.push_back({result.conditions.size(), s.index, s.words, heard->text,
                                    heard->confidence, errors.words, errors.errors, same,
                                    heard->loop_text, heard->loop_margin});
            if (progress && (k + 1) % 100 == 0)
              progress("eval speech: " + voice + " " + std::to_string(wpm) + " wpm " +
                       std::to_string(static_cast<int>(snr)) + " dB " + row.language + ": " +
                       std::to_string(k + 1) + " of " + std::to_string(spoken.size()) + "\n");
          }
          if (lm == 0 && validation)
            validation_turns.insert(validation_turns.end(), turns.begin(), turns.end());
          turns_of[result.conditions.size()] = std::move(turns);
          result.conditions.push_back(row);
          if (progress) {
            std::ostringstream line;
            line << "eval speech: " << voice << " " << wpm << " wpm " << snr << " dB "
                 << row.language << ": WER " << percent(row.word_error_rate())
                 << ", act and referents " << percent(row.same_act_share()) << "\n";
            progress(line.str());
          }
        }
      }
    }
  }
  result.threshold = options.threshold          ? *options.threshold
                     : validation_turns.empty() ? 0.0
                                                : choose_threshold(validation_turns);
  result.threshold_source = options.threshold          ? "given"
                            : validation_turns.empty() ? "none"
                                                       : "chosen";
  for (std::size_t i = 0; i < result.conditions.size(); ++i) {
    auto& row = result.conditions[i];
    for (const auto& turn : turns_of[i]) {
      if (turn.confidence >= result.threshold && !turn.same_act) ++row.acted_wrong;
      if (turn.confidence < result.threshold && turn.same_act) ++row.asked_right;
    }
  }
  return result;
}

std::string SpeechEvaluation::table() const {
  std::ostringstream out;
  out << "| voice | wpm | SNR | language | WER | act and referents right | acted on wrongly | "
         "asked though right | speed (x real time) |\n"
      << "| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: |\n";
  std::map<std::string, std::pair<SpeechCondition, int>> totals;  // "snr language" -> sum
  for (const auto& c : conditions) {
    char rtf[16];
    std::snprintf(rtf, sizeof rtf, "%.1f", c.real_time_factor());
    out << "| " << c.voice << (c.validation ? " (validation)" : "") << " | " << c.words_per_minute
        << " | " << c.snr_db << " dB | " << c.language << " | " << percent(c.word_error_rate())
        << " | " << percent(c.same_act_share()) << " | "
        << percent(c.utterances ? static_cast<double>(c.acted_wrong) / c.utterances : 0) << " | "
        << percent(c.utterances ? static_cast<double>(c.asked_right) / c.utterances : 0) << " | "
        << rtf << " |\n";
    if (c.validation) continue;
    auto& [sum, n] = totals[std::to_string(static_cast<int>(c.snr_db)) + " dB, " + c.language];
    sum.words += c.words;
    sum.word_errors += c.word_errors;
    sum.utterances += c.utterances;
    sum.same_act += c.same_act;
    sum.acted_wrong += c.acted_wrong;
    sum.audio_seconds += c.audio_seconds;
    sum.decode_seconds += c.decode_seconds;
    ++n;
  }
  out << "\nReported voices together (" << utterances << " utterances per condition, " << skipped
      << " without words left out; threshold " << threshold
      << (threshold_source == "given"    ? " given with --threshold"
          : threshold_source == "chosen" ? " chosen on the validation voices"
                                         : ": no validation voices to choose it on")
      << "):\n";
  for (const auto& [key, value] : totals) {
    const auto& s = value.first;
    char rtf[16];
    std::snprintf(rtf, sizeof rtf, "%.1f", s.real_time_factor());
    out << "  " << key << ": WER " << percent(s.word_error_rate()) << ", act and referents right "
        << percent(s.same_act_share()) << ", acted on wrongly with the threshold "
        << percent(s.utterances ? static_cast<double>(s.acted_wrong) / s.utterances : 0) << ", "
        << rtf << "x real time\n";
  }
  return out.str();
}

}  // namespace werkbank::eval
