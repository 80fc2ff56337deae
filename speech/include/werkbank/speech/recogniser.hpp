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
};

struct Recognition {
  std::string text;          // the words heard, lower case; "" when nothing was heard
  double confidence = 0;     // the posterior probability of `text` (PocketSphinx's lattice)
  double audio_seconds = 0;  // how long the utterance was
};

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
  // Replaces the grammar (a new name was given). Fails, keeping the old one, when the text
  // is not a grammar PocketSphinx accepts.
  Status set_grammar(std::string_view jsgf);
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
