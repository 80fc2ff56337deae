// `werkbank speech grammar|recognise|say` and `werkbank eval speech`: the speech front-end's
// parts on their own, and its evaluation (README, Speech).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/eval/speech_evaluation.hpp"
#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/spoken_dialog.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::app {
namespace {

struct SpeechCommandFlags {
  std::string database;
  std::vector<std::string> inputs;
  bool general = false;
  bool json = false;
  std::string out;
  std::string voice;
  int words_per_minute = 0;
};

// The names of the database's assemblies ("" = the default database).
Result<std::vector<std::string>> stored_names(const std::string& file) {
  const auto path = file.empty() ? db::Database::default_path() : std::filesystem::path(file);
  auto database = db::Database::open(path);
  if (!database) return Result<std::vector<std::string>>::failure(database.error().message);
  db::DatabaseAssemblyStore store(database.value());
  return store.names();
}

int print_grammar(const SpeechCommandFlags& flags) {
  auto names = stored_names(flags.database);
  if (!names) {
    std::cerr << "werkbank speech grammar: " << names.error().message << "\n";
    return 1;
  }
  speech::Pronounceable pronounceable;
  std::optional<speech::Recogniser> recogniser;
  if (speech::speech_engines_available()) {
    auto r = speech::Recogniser::create({});
    if (r) recogniser.emplace(std::move(r).value());
  }
  if (recogniser) pronounceable = [&](std::string_view w) { return recogniser->knows_word(w); };
  auto grammar = speech::Grammar::generate(dialog::Lexicon::standard(), *names, pronounceable);
  if (!grammar) {
    std::cerr << "werkbank speech grammar: " << grammar.error().message << "\n";
    return 1;
  }
  std::cout << grammar->jsgf;
  std::cerr << grammar->words.size() << " words";
  if (!grammar->left_out.empty()) {
    std::cerr << "; left out (not in the pronunciation dictionary, or digits):";
    for (const auto& w : grammar->left_out) std::cerr << " " << w;
  }
  std::cerr << "\n";
  return 0;
}

int recognise_files(const SpeechCommandFlags& flags) {
  speech::RecogniserOptions options;
  options.language =
      flags.general ? speech::LanguageModel::general : speech::LanguageModel::grammar;
  if (!flags.general) {
    auto names = stored_names(flags.database);
    if (!names) {
      std::cerr << "werkbank speech recognise: " << names.error().message << "\n";
      return 1;
    }
    options.names = *names;
  }
  auto created = speech::Recogniser::create(options);
  if (!created) {
    std::cerr << "werkbank speech recognise: " << created.error().message << "\n";
    return 1;
  }
  auto& recogniser = created.value();
  std::vector<std::filesystem::path> files;
  for (const auto& input : flags.inputs) {
    if (std::filesystem::is_directory(input)) {
      std::vector<std::filesystem::path> in_folder;
      for (const auto& e : std::filesystem::directory_iterator(input))
        if (e.path().extension() == ".wav") in_folder.push_back(e.path());
      std::sort(in_folder.begin(), in_folder.end());
      files.insert(files.end(), in_folder.begin(), in_folder.end());
    } else {
      files.emplace_back(input);
    }
  }
  int failures = 0;
  for (const auto& file : files) {
    auto audio = speech::read_wav(file);
    auto heard = audio ? recogniser.recognise(*audio)
                       : Result<speech::Recognition>::failure(audio.error().message);
    if (!heard) {
      std::cerr << heard.error().message << " - skipped\n";
      ++failures;
      continue;
    }
    const double confidence = std::round(heard->confidence * 1000) / 1000;
    if (flags.json) {
      const nlohmann::json line = {{"file", file.string()},
                                   {"text", heard->text},
                                   {"confidence", confidence},
                                   {"seconds", std::round(heard->audio_seconds * 1000) / 1000}};
      std::cout << line.dump() << "\n";
    } else {
      std::cout << file.string() << ": " << heard->text << "   (confidence "
                << core::format_number(confidence) << ")\n";
    }
  }
  return failures ? 1 : 0;
}

int say(const SpeechCommandFlags& flags) {
  std::string text;
  for (const auto& w : flags.inputs) text += (text.empty() ? "" : " ") + w;
  speech::Voice voice = speech::SpeechOptions::standard().voice;
  if (!flags.voice.empty()) voice.name = flags.voice;
  if (flags.words_per_minute > 0) voice.words_per_minute = flags.words_per_minute;
  if (flags.out.empty()) {
    if (auto played = speech::play(text, voice); !played) {
      std::cerr << "werkbank speech say: " << played.error().message << "\n";
      return 1;
    }
    return 0;
  }
  auto audio = speech::synthesise(text, voice);
  if (!audio) {
    std::cerr << "werkbank speech say: " << audio.error().message << "\n";
    return 1;
  }
  // 16 kHz: what the recogniser hears, and what a microphone recording would be.
  if (auto written = speech::write_wav(flags.out, speech::resample(*audio, 16000)); !written) {
    std::cerr << "werkbank speech say: " << written.error().message << "\n";
    return 1;
  }
  return 0;
}

struct EvalSpeechFlags {
  eval::SpeechEvaluationOptions options;
  std::string table;
  std::string turns;
  std::string language = "both";
  bool quick = false;
};

int run_eval_speech(EvalSpeechFlags flags) {
  const auto path = flags.table.empty() ? data_file("dialog/utterances.json")
                                        : std::filesystem::path(flags.table);
  auto table = dialog::UtteranceTable::load_file(path);
  if (!table) {
    std::cerr << "werkbank eval speech: " << table.error().message << "\n";
    return 1;
  }
  if (flags.quick) {
    flags.options.voices = {"en-us"};
    flags.options.words_per_minute = {160};
    flags.options.snr_db = {20};
    flags.options.every = 10;
  }
  auto& validation = flags.options.validation_voices;
  validation.erase(std::remove(validation.begin(), validation.end(), "none"), validation.end());
  flags.options.grammar_model = flags.language != "general";
  flags.options.general_model = flags.language != "grammar";
  auto result = eval::evaluate_speech(*table, flags.options,
                                      [](std::string_view line) { std::cerr << line; });
  if (!result) {
    std::cerr << "werkbank eval speech: " << result.error().message << "\n";
    return 1;
  }
  if (!flags.turns.empty()) {
    std::ofstream out(flags.turns);
    if (!out) {
      std::cerr << "werkbank eval speech: " << flags.turns << ": cannot write the turns\n";
      return 1;
    }
    for (const auto& t : result->turns) {
      const auto& c = result->conditions[t.condition];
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
  std::cout << result->table();
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* group = root.add_subcommand(
      "speech", "Speech in and out for the dialog: the grammar, recognising WAV files, speaking");
  group->require_subcommand(1);
  auto flags = std::make_shared<SpeechCommandFlags>();

  auto* grammar = group->add_subcommand(
      "grammar",
      "Print the recogniser's JSGF grammar: the sentence frames of "
      "data/speech/sentences.jsgf with the lexicon's words and the database's names");
  grammar->add_option("--db", flags->database, "Assembly database whose names the grammar holds");
  on_run(grammar, invocation, [flags] { return print_grammar(*flags); });

  auto* recognise = group->add_subcommand(
      "recognise", "Recognise 16-bit PCM WAV files (or folders of them) with the grammar");
  recognise->add_option("inputs", flags->inputs, "WAV files or folders")->required();
  recognise->add_option("--db", flags->database, "Assembly database whose names the grammar holds");
  recognise->add_flag("--general", flags->general,
                      "Use PocketSphinx's general English model instead of the grammar");
  recognise->add_flag("--json", flags->json, "One JSON line per file: file, text, confidence");
  on_run(recognise, invocation, [flags] { return recognise_files(*flags); });

  auto* speak =
      group->add_subcommand("say", "Speak a text with eSpeak NG, to a WAV file or the speaker");
  speak->add_option("text", flags->inputs, "The words to say")->required();
  speak->add_option("--out", flags->out, "WAV file to write (16 kHz mono); default: the speaker");
  speak->add_option("--voice", flags->voice, "eSpeak NG voice: en-us, en-gb-x-rp, en-us+f3, …");
  speak->add_option("--wpm", flags->words_per_minute, "Words per minute (80-450)");
  on_run(speak, invocation, [flags] { return say(*flags); });

  auto* eval = eval_group(root)->add_subcommand(
      "speech",
      "The dialog's utterances spoken by eSpeak NG (voices x speeds x noise) and "
      "recognised with the grammar and with the general model: WER and act + referents");
  auto e = std::make_shared<EvalSpeechFlags>();
  eval->add_option("--table", e->table, "Utterance table (default data/dialog/utterances.json)");
  eval->add_option("--voices", e->options.voices, "Reported eSpeak NG voices");
  eval->add_option("--validation-voices", e->options.validation_voices,
                   "Voices that choose the confidence threshold (never reported as results); "
                   "'none' for none");
  eval->add_option("--wpm", e->options.words_per_minute, "Speeds (words per minute)");
  eval->add_option("--snr", e->options.snr_db, "Signal-to-noise ratios (dB) of the white noise");
  eval->add_option("--threshold", e->options.threshold,
                   "Apply this confidence threshold instead of choosing one on the validation "
                   "voices");
  eval->add_option("--every", e->options.every, "Take every n-th utterance (default: all)");
  eval->add_option("--language", e->language,
                   "Which language models: grammar, general or both (default both)")
      ->check(CLI::IsMember({"grammar", "general", "both"}));
  eval->add_option("--turns", e->turns,
                   "Write every recognised utterance (said, heard, confidence, right) as JSON "
                   "lines to this file");
  eval->add_flag("--quick", e->quick,
                 "A small subset: en-us, 160 wpm, 20 dB, every 10th utterance");
  on_run(eval, invocation, [e] { return run_eval_speech(*e); });
}

const CommandRegistration registration{55, &setup};

}  // namespace
}  // namespace werkbank::app
