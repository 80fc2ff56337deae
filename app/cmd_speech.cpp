// `werkbank speech grammar|recognise|say` and `werkbank eval speech`: the speech front-end's
// parts on their own (speech/speech_files.hpp), and its evaluation (eval/speech_evaluation.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/speech_evaluation_table.hpp"
#include "werkbank/speech/speech_files.hpp"
#include "werkbank/speech/stored_names.hpp"

namespace werkbank::app {
namespace {

struct SpeechCommandFlags {
  std::string database, out, voice;
  std::vector<std::string> inputs;
  bool general = false, json = false;
  int words_per_minute = 0;
};

int print_grammar(const SpeechCommandFlags& flags) {
  auto names = speech::stored_assembly_names(flags.database);
  if (!names) return fail("speech grammar", names.error().message);
  auto grammar = speech::pronounceable_grammar(*names);
  if (!grammar) return fail("speech grammar", grammar.error().message);
  std::cout << grammar->jsgf;
  std::cerr << speech::grammar_word_note(*grammar);
  return 0;
}

int recognise_files(const SpeechCommandFlags& flags) {
  auto recogniser = speech::recogniser_with_names(flags.database, flags.general);
  if (!recogniser) return fail("speech recognise", recogniser.error().message);
  return speech::recognise_wav_files(recogniser.value(), flags.inputs, flags.json, std::cout,
                                     std::cerr)
             ? 1
             : 0;
}

void setup_eval(CLI::App& root, Invocation& invocation) {
  auto* eval = eval_group(root)->add_subcommand(
      "speech",
      "The dialog's utterances spoken by eSpeak NG (voices x speeds x noise) and "
      "recognised with the grammar and with the general model: WER and act + referents");
  auto e = std::make_shared<eval::SpeechEvaluationRequest>();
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
  eval->add_option("--every", e->options.every,
                   "Every n-th utterance from --first (default all; validation voices speak the "
                   "1st, 3rd, … of them, reported voices the others)");
  eval->add_option("--first", e->options.first, "The first utterance taken (default 0)");
  eval->add_option("--language", e->language,
                   "Which language models: grammar, general or both (default both)")
      ->check(CLI::IsMember({"grammar", "general", "both"}));
  eval->add_option("--turns", e->turns,
                   "Write every recognised utterance (said, heard, confidence, right) as JSON "
                   "lines to this file");
  eval->add_flag("--quick", e->quick, "A small subset: en-us, 160 wpm, 20 dB, every 10th");
  on_run(eval, invocation, [e] {
    const auto progress = [](std::string_view line) { std::cerr << line; };
    return printed(eval::speech_evaluation_table(*e, progress), "werkbank eval speech: ");
  });
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* group = root.add_subcommand(
      "speech", "Speech in and out for the dialog: the grammar, recognising WAV files, speaking");
  group->require_subcommand(1);
  auto flags = std::make_shared<SpeechCommandFlags>();
  const std::string names_help = "Assembly database whose names the grammar holds";
  auto* grammar = group->add_subcommand(
      "grammar",
      "Print the recogniser's JSGF grammar: the sentence frames of "
      "data/speech/sentences.jsgf with the lexicon's words and the database's names");
  grammar->add_option("--db", flags->database, names_help);
  on_run(grammar, invocation, [flags] { return print_grammar(*flags); });

  auto* recognise = group->add_subcommand(
      "recognise", "Recognise 16-bit PCM WAV files (or folders of them) with the grammar");
  recognise->add_option("inputs", flags->inputs, "WAV files or folders")->required();
  recognise->add_option("--db", flags->database, names_help);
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
  on_run(speak, invocation, [flags] {
    return exit_code(
        speech::say_words(flags->inputs, flags->voice, flags->words_per_minute, flags->out),
        "werkbank speech say: ");
  });
  setup_eval(root, invocation);
}

const CommandRegistration registration{55, &setup};

}  // namespace
}  // namespace werkbank::app
