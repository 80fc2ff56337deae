// Speech recognition against real time (issue 17: >= 3x on one core), with PocketSphinx's
// general English model as the baseline in the same run. The audio: every 20th English
// utterance of the dialog's table (data/dialog/utterances.json), spoken by eSpeak NG (en-us,
// 160 words per minute) with white noise at 20 dB SNR, as `werkbank eval speech` makes it.
//
//   cmake --build build --target werkbank_bench_speech_recognition
//   build/bench/werkbank_bench_speech_recognition
//
// Counter x_real_time: seconds of audio per processor second of the one decoding thread.
//   Grammar                 werkbank's grammar and its word-loop confidence (two decodings),
//                           as `werkbank dialog --speech-in` runs it (RecogniserOptions' beams)
//   GrammarWithDefaultBeams the same with both decodings at PocketSphinx's default beams (the
//                           recogniser before its beams were narrowed)
//   GrammarWithoutLoop      the grammar alone at RecogniserOptions' grammar beams (one decoding;
//                           confidence: the lattice posterior)
//   General                 the baseline: PocketSphinx's general English trigram model
#include <benchmark/benchmark.h>

#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/data_files.hpp"
#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/dialog/utterance_table.hpp"
#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace {

using namespace werkbank;

const std::vector<speech::Audio>& utterances() {
  static const std::vector<speech::Audio> audio = [] {
    std::vector<speech::Audio> out;
    auto table = dialog::UtteranceTable::load_file(data_file("dialog/utterances.json"));
    if (!table) return out;
    std::vector<const dialog::UtteranceCase*> english;
    for (const auto& c : table->cases)
      if (c.language == "en") english.push_back(&c);
    for (std::size_t i = 0; i < english.size(); i += 20) {
      if (speech::spoken_words(english[i]->utterance, dialog::Lexicon::standard()).empty())
        continue;
      auto spoken = speech::synthesise(english[i]->utterance, {"en-us", 160});
      if (!spoken) continue;
      out.push_back(speech::with_noise(speech::resample(*spoken, 16000), 20,
                                       static_cast<std::uint32_t>(1 + i)));
    }
    return out;
  }();
  return audio;
}

enum class Setup { grammar, grammar_with_default_beams, grammar_without_loop, general };

void recognise(benchmark::State& state, Setup setup) {
  if (!speech::speech_engines_available()) {
    state.SkipWithError(speech::speech_engines_missing_message().c_str());
    return;
  }
  speech::RecogniserOptions options;
  if (setup == Setup::general) options.language = speech::LanguageModel::general;
  if (setup == Setup::grammar_with_default_beams) options.grammar_beams = options.loop_beams = {};
  auto created = speech::Recogniser::create(options);
  if (!created) {
    state.SkipWithError(created.error().message.c_str());
    return;
  }
  auto recogniser = &created.value();
  if (setup == Setup::grammar_without_loop) {
    auto grammar =
        speech::Grammar::generate(dialog::Lexicon::standard(), {},
                                  [&](std::string_view w) { return recogniser->knows_word(w); });
    if (!grammar || !recogniser->set_grammar(grammar->jsgf)) {
      state.SkipWithError("the grammar could not be set");
      return;
    }
  }
  const auto& audio = utterances();
  if (audio.empty()) {
    state.SkipWithError("no audio: the utterance table or eSpeak NG failed");
    return;
  }
  double seconds = 0;
  for (auto _ : state) {
    for (const auto& a : audio) {
      auto heard = recogniser->recognise(a);
      benchmark::DoNotOptimize(heard);
      seconds += a.seconds();
    }
  }
  // kIsRate divides by the processor time of this thread: audio seconds per decoding second.
  state.counters["x_real_time"] = benchmark::Counter(seconds, benchmark::Counter::kIsRate);
  state.counters["utterances"] = static_cast<double>(audio.size());
}

void Grammar(benchmark::State& state) { recognise(state, Setup::grammar); }
void GrammarWithDefaultBeams(benchmark::State& state) {
  recognise(state, Setup::grammar_with_default_beams);
}
void GrammarWithoutLoop(benchmark::State& state) { recognise(state, Setup::grammar_without_loop); }
void General(benchmark::State& state) { recognise(state, Setup::general); }

BENCHMARK(Grammar)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(GrammarWithDefaultBeams)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(GrammarWithoutLoop)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(General)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
