// Recognition with Debian's PocketSphinx 5prealpha (libpocketsphinx-dev, pocketsphinx-en-us).
// PocketSphinx's types stay in this file.
#include <pocketsphinx.h>
#include <sphinxbase/ad.h>
#include <sphinxbase/cmn.h>
#include <sphinxbase/err.h>
#include <sphinxbase/feat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "werkbank/core/data_files.hpp"

#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"

namespace werkbank::speech {
namespace {

constexpr int kRate = 16000;
constexpr const char* kGrammarSearch = "werkbank";
constexpr const char* kLoopSearch = "word_loop";

std::filesystem::path model_directory(const RecogniserOptions& options) {
  if (!options.model_directory.empty()) return options.model_directory;
  return WERKBANK_SPEECH_MODEL_DIR;
}

}  // namespace

bool speech_engines_available() { return true; }
std::string speech_engines_missing_message() { return ""; }

// The live cepstral mean normalisation of PocketSphinx's feature computation, which every
// utterance updates: saved before the grammar's decoding and restored before the word loop's,
// so that the loop does not start from a mean that has already heard the utterance. (The
// front end's noise statistics, not reachable through the API, still carry over: a decoding
// after a loop scores a few units different from one after none.)
class CepstralMean {
 public:
  explicit CepstralMean(ps_decoder_t* decoder) : cmn_(ps_get_feat(decoder)->cmn_struct) {
    const auto n = static_cast<std::size_t>(cmn_->veclen);
    mean_.assign(cmn_->cmn_mean, cmn_->cmn_mean + n);
    sum_.assign(cmn_->sum, cmn_->sum + n);
    frames_ = cmn_->nframe;
  }
  void restore() const {
    std::memcpy(cmn_->cmn_mean, mean_.data(), mean_.size() * sizeof(mfcc_t));
    std::memcpy(cmn_->sum, sum_.data(), sum_.size() * sizeof(mfcc_t));
    cmn_->nframe = frames_;
  }

 private:
  cmn_t* cmn_;
  std::vector<mfcc_t> mean_, sum_;
  int32 frames_;
};

struct Recogniser::Impl {
  ps_decoder_t* decoder = nullptr;
  cmd_ln_t* config = nullptr;
  bool word_loop = false;  // the grammar's words in any order, for the confidence
  SearchBeams grammar_beams, loop_beams;
  ~Impl() {
    if (decoder) ps_free(decoder);
    if (config) cmd_ln_free_r(config);
  }

  // Feeds one utterance to the active search, in blocks as from a microphone: PocketSphinx's
  // full-utterance mode (full_utt) loses words of eSpeak NG's loud, silence-free audio.
  Status decode(const std::vector<std::int16_t>& samples) {
    if (ps_start_utt(decoder) < 0)
      return Status::failure("PocketSphinx could not start an utterance");
    constexpr std::size_t kBlock = 2048;
    for (std::size_t at = 0; at < samples.size(); at += kBlock)
      ps_process_raw(decoder, samples.data() + at, std::min(kBlock, samples.size() - at), FALSE,
                     FALSE);
    ps_end_utt(decoder);
    return ok_status();
  }

  // `posterior`: also the posterior of the words in PocketSphinx's lattice (it builds the
  // lattice). For the grammar search of this version it is 1 for nearly every utterance (its
  // lattice holds little beside the best path): the word loop's margin below replaces it
  // where there is a loop.
  Recognition result(double seconds, bool posterior) {
    Recognition r;
    r.audio_seconds = seconds;
    int32 score = 0;
    const char* hypothesis = ps_get_hyp(decoder, &score);
    if (hypothesis) r.text = hypothesis;
    if (posterior && !r.text.empty())
      r.confidence = logmath_exp(ps_get_logmath(decoder), ps_get_prob(decoder));
    r.score = score;
    return r;
  }

  // Adds a JSGF search with its own beams: PocketSphinx reads a search's beams from the
  // configuration when the search is made. `lattice`: whether its lattice is ever asked for
  // (PocketSphinx's bestpath pass builds it after every utterance).
  Status add_search(const char* name, const std::string& jsgf, const SearchBeams& beams,
                    bool lattice) {
    cmd_ln_set_float64_r(config, "-beam", beams.beam);
    cmd_ln_set_float64_r(config, "-pbeam", beams.phone_beam);
    cmd_ln_set_float64_r(config, "-wbeam", beams.word_beam);
    cmd_ln_set_int_r(config, "-bestpath", lattice);
    return ps_set_jsgf_string(decoder, name, jsgf.c_str()) < 0 ? Status::failure("") : ok_status();
  }

  // The grammar's best path against the best path through the same words in any order, per
  // frame: a sentence the grammar forced onto the sound scores well below the free loop.
  // `heard` is the grammar's result for `samples`, the utterance just decoded.
  // `before`: the cepstral mean before the grammar's decoding.
  Result<Recognition> with_loop(Recognition heard, const std::vector<std::int16_t>& samples,
                                const CepstralMean& before) {
    if (!word_loop) return heard;
    const double seconds = heard.audio_seconds;
    const int frames = ps_get_n_frames(decoder);
    if (ps_set_search(decoder, kLoopSearch) < 0)
      return Result<Recognition>::failure("PocketSphinx could not switch to the word loop");
    before.restore();
    auto loop_decoded = decode(samples);
    const Recognition loop = result(seconds, false);
    if (ps_set_search(decoder, kGrammarSearch) < 0)
      return Result<Recognition>::failure("PocketSphinx could not switch back to the grammar");
    if (!loop_decoded) return Result<Recognition>::failure(loop_decoded.error().message);
    heard.loop_text = loop.text;
    if (heard.text.empty() || frames <= 0) {
      heard.confidence = 0;
      return heard;
    }
    // Scores are logarithms in PocketSphinx's base; the margin per frame in natural log units.
    const double margin =
        std::min(0.0, logmath_log_to_ln(ps_get_logmath(decoder), heard.score - loop.score)) /
        frames;
    heard.loop_margin = margin;
    heard.confidence = std::exp(kMarginScale * margin);
    return heard;
  }
};

struct Microphone::Impl {
  ad_rec_t* device = nullptr;
  ~Impl() {
    if (device) {
      ad_stop_rec(device);
      ad_close(device);
    }
  }
};

Recogniser::Recogniser(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Recogniser::Recogniser(Recogniser&&) noexcept = default;
Recogniser& Recogniser::operator=(Recogniser&&) noexcept = default;
Recogniser::~Recogniser() = default;

Result<Recogniser> Recogniser::create(const RecogniserOptions& options) {
  const auto model = model_directory(options);
  const auto acoustic = model / "en-us";
  const auto dictionary = model / "cmudict-en-us.dict";
  const auto general = model / "en-us.lm.bin";
  for (const auto& p : {acoustic, dictionary})
    if (!std::filesystem::exists(p))
      return Result<Recogniser>::failure(p.string() +
                                         ": the PocketSphinx model is missing (apt-get install "
                                         "pocketsphinx-en-us)");
  if (!options.engine_log) err_set_logfp(nullptr);
  auto impl = std::make_unique<Impl>();
  impl->grammar_beams = options.grammar_beams;
  impl->loop_beams = options.loop_beams;
  const std::string hmm = acoustic.string(), dict = dictionary.string(), lm = general.string();
  if (options.language == LanguageModel::general) {
    impl->config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", dict.c_str(),
                               "-lm", lm.c_str(), nullptr);
  } else {
    impl->config =
        cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", dict.c_str(), nullptr);
  }
  if (!impl->config) return Result<Recogniser>::failure("PocketSphinx refused its configuration");
  impl->decoder = ps_init(impl->config);
  if (!impl->decoder)
    return Result<Recogniser>::failure("PocketSphinx could not load its model from " +
                                       model.string());
  Recogniser recogniser(std::move(impl));
  if (auto added = recogniser.add_words(data_file("speech/words.dict")); !added)
    return Result<Recogniser>::failure(added.error().message);
  if (options.language == LanguageModel::grammar) {
    auto set = options.grammar.empty() ? recogniser.set_names(options.names)
                                       : recogniser.set_grammar(options.grammar);
    if (!set) return Result<Recogniser>::failure(set.error().message);
  }
  return recogniser;
}

Status Recogniser::add_words(const std::filesystem::path& dictionary) {
  std::ifstream in(dictionary);
  if (!in) return Status::failure(dictionary.string() + ": cannot open the pronunciations");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string word, phone, phones;
    if (!(words >> word) || word[0] == ';') continue;
    while (words >> phone) phones += (phones.empty() ? "" : " ") + phone;
    if (phones.empty())
      return Status::failure(dictionary.string() + ":" + std::to_string(number) + ": '" + word +
                             "' has no phones");
    if (knows_word(word)) continue;
    if (ps_add_word(impl_->decoder, word.c_str(), phones.c_str(), FALSE) < 0)
      return Status::failure(dictionary.string() + ":" + std::to_string(number) +
                             ": PocketSphinx refused the phones of '" + word + "'");
  }
  return ok_status();
}

Status Recogniser::set_grammar(std::string_view jsgf, const std::vector<std::string>& words) {
  const std::string text(jsgf);
  impl_->word_loop = false;
  if (!words.empty()) {
    std::string loop = "#JSGF V1.0;\ngrammar word_loop;\npublic <loop> = (";
    for (std::size_t i = 0; i < words.size(); ++i) loop += (i ? " | " : "") + words[i];
    loop += ")+;\n";
    if (!impl_->add_search(kLoopSearch, loop, impl_->loop_beams, false))
      return Status::failure("PocketSphinx refused the word loop of the grammar's words");
    impl_->word_loop = true;
  }
  if (!impl_->add_search(kGrammarSearch, text, impl_->grammar_beams, true))
    return Status::failure(
        "PocketSphinx refused the grammar (a syntax error, or a word missing from its "
        "dictionary; run with the engine log to see which)");
  if (ps_set_search(impl_->decoder, kGrammarSearch) < 0)
    return Status::failure("PocketSphinx could not switch to the grammar");
  return ok_status();
}

Status Recogniser::set_names(const std::vector<std::string>& names) {
  auto grammar = Grammar::generate(dialog::Lexicon::standard(), names,
                                   [this](std::string_view w) { return knows_word(w); });
  if (!grammar) return Status::failure(grammar.error().message);
  return set_grammar(grammar->jsgf, grammar->words);
}

bool Recogniser::knows_word(std::string_view word) const {
  const std::string w(word);
  char* pronunciation = ps_lookup_word(impl_->decoder, w.c_str());
  if (!pronunciation) return false;
  std::free(pronunciation);
  return true;
}

Result<Recognition> Recogniser::recognise(const Audio& audio) {
  const Audio heard = audio.sample_rate == kRate ? audio : resample(audio, kRate);
  const CepstralMean before(impl_->decoder);
  if (auto decoded = impl_->decode(heard.samples); !decoded)
    return Result<Recognition>::failure(decoded.error().message);
  return impl_->with_loop(impl_->result(heard.seconds(), !impl_->word_loop), heard.samples, before);
}

Result<Recognition> Recogniser::listen(Microphone& microphone) {
  const CepstralMean before(impl_->decoder);
  if (ps_start_utt(impl_->decoder) < 0)
    return Result<Recognition>::failure("PocketSphinx could not start an utterance");
  std::int16_t buffer[2048];
  bool speaking = false;
  std::vector<std::int16_t> samples;
  for (;;) {
    const int32 n = ad_read(microphone.impl_->device, buffer, 2048);
    if (n < 0) {
      ps_end_utt(impl_->decoder);
      return Result<Recognition>::failure("the microphone stopped delivering sound");
    }
    ps_process_raw(impl_->decoder, buffer, static_cast<std::size_t>(n), FALSE, FALSE);
    samples.insert(samples.end(), buffer, buffer + n);
    const bool in_speech = ps_get_in_speech(impl_->decoder) != 0;
    if (in_speech) speaking = true;
    if (speaking && !in_speech) break;
  }
  ps_end_utt(impl_->decoder);
  return impl_->with_loop(
      impl_->result(static_cast<double>(samples.size()) / kRate, !impl_->word_loop), samples,
      before);
}

Microphone::Microphone(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Microphone::Microphone(Microphone&&) noexcept = default;
Microphone& Microphone::operator=(Microphone&&) noexcept = default;
Microphone::~Microphone() = default;

Result<Microphone> Microphone::open() {
  auto impl = std::make_unique<Impl>();
  impl->device = ad_open_dev(nullptr, kRate);
  if (!impl->device)
    return Result<Microphone>::failure(
        "cannot open the microphone (PocketSphinx's audio through PulseAudio, 16 kHz mono); "
        "is a sound server running?");
  if (ad_start_rec(impl->device) < 0)
    return Result<Microphone>::failure("the microphone refused to start recording");
  return Microphone(std::move(impl));
}

}  // namespace werkbank::speech
