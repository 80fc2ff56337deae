#pragma once
// Speech recognition with PocketSphinx (Debian's 5prealpha, its US English acoustic model):
// an utterance's audio in, the words heard and a confidence out. The language is either
// werkbank's grammar (speech/grammar.hpp: only what the dialog understands) or PocketSphinx's
// general English trigram model (the baseline of the evaluation).
//
//   auto recogniser = Recogniser::create({});                         // the grammar
//   auto heard = recogniser->recognise(*read_wav("take-the-red-bolt.wav"));
//   heard->text;         // "take the red bolt"
//   heard->confidence;   // posterior probability of the words, in [0, 1]
//
// Built without the engines (speech_engines_available() false), create() fails with
// speech_engines_missing_message().

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/speech/audio.hpp"

namespace werkbank::speech {

// Whether werkbank was built with PocketSphinx and eSpeak NG; and what to do when not.
bool speech_engines_available();
std::string speech_engines_missing_message();

enum class LanguageModel { grammar, general };

// The pruning of one decoding, as PocketSphinx's beams: the probability below the frame's
// best at which a path (beam), a phone transition (phone_beam) or a word exit (word_beam) is
// dropped; larger is narrower and faster. {} is PocketSphinx's default.
struct SearchBeams {
  double beam = 1e-48;
  double phone_beam = 1e-48;
  double word_beam = 7e-29;
};

struct RecogniserOptions {
  LanguageModel language = LanguageModel::grammar;
  // The JSGF text for LanguageModel::grammar; "" means Grammar::generate over the standard
  // lexicon with `names`.
  std::string grammar;
  std::vector<std::string> names;  // the stored assemblies' names
  // The acoustic model folder; "" means the installed en-us model.
  std::filesystem::path model_directory;
  // PocketSphinx's own log on stderr (off: it logs every utterance).
  bool engine_log = false;
  // The beams of the grammar's decoding; default: PocketSphinx's own (why not narrower:
  // docs/results.md, "Speech").
  SearchBeams grammar_beams = {};
  // The beams of the word loop's decoding (the confidence's second decoding,
  // Recognition::loop_margin); narrower than PocketSphinx's defaults, so the loop costs about
  // a third of the grammar's decoding (their choice: docs/results.md, "Speech").
  SearchBeams loop_beams = {1e-25, 1e-25, 1e-15};
};

struct Recognition {
  std::string text;  // the words heard, lower case; "" when nothing was heard
  // In [0, 1]. With a grammar set from words (set_names, or set_grammar with words):
  // exp(kMarginScale * loop_margin). Otherwise the posterior of `text` in PocketSphinx's
  // lattice (1 for nearly every grammar utterance).
  double confidence = 0;
  double audio_seconds = 0;  // how long the utterance was
  // The same audio decoded again with the grammar's words in any order (a word loop): what
  // it heard, and the grammar path's log score minus the loop's, per 10 ms frame (<= 0).
  std::string loop_text;
  double loop_margin = 0;
  long score = 0;  // PocketSphinx's path score of `text` (its log base)
};

// How steeply the confidence falls with the word loop's margin, per unit of margin
// (confidence = exp(kMarginScale * loop_margin); its choice: docs/results.md, "Speech").
inline constexpr double kMarginScale = 1000.0;

class Microphone;

class Recogniser {
 public:
  static Result<Recogniser> create(const RecogniserOptions& options);
  Recogniser(Recogniser&&) noexcept;
  Recogniser& operator=(Recogniser&&) noexcept;
  ~Recogniser();

  // One utterance (any rate; resampled to 16 kHz).
  Result<Recognition> recognise(const Audio& audio);
  // The next utterance from the microphone: reads until speech started and ended again.
  Result<Recognition> listen(Microphone& microphone);
  // Replaces the grammar (a new name was given). Fails when the text is not a grammar
  // PocketSphinx accepts. With the grammar's `words`, every utterance is decoded a second
  // time with a loop over them, for the confidence (Recognition::loop_margin).
  Status set_grammar(std::string_view jsgf, const std::vector<std::string>& words = {});
  // Regenerates the grammar over the standard lexicon with these names (a new name was given).
  Status set_names(const std::vector<std::string>& names);
  // Adds the pronunciations of a dictionary file ("word PHONE PHONE …" lines, ';' comments)
  // that the dictionary lacks; create() adds data/speech/words.dict.
  Status add_words(const std::filesystem::path& dictionary);
  // Whether the pronunciation dictionary has the word (Grammar::generate's Pronounceable).
  bool knows_word(std::string_view word) const;

 private:
  struct Impl;
  explicit Recogniser(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The default audio input through PocketSphinx's own audio layer (sphinxad: PulseAudio on
// Debian), 16 kHz mono.
class Microphone {
 public:
  static Result<Microphone> open();
  Microphone(Microphone&&) noexcept;
  Microphone& operator=(Microphone&&) noexcept;
  ~Microphone();

 private:
  friend class Recogniser;
  struct Impl;
  explicit Microphone(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::speech
