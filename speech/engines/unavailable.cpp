// The speech engines when werkbank was built without PocketSphinx or eSpeak NG: every factory
// says what to install.
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {

bool speech_engines_available() { return false; }
std::string speech_engines_missing_message() {
  return "this werkbank was built without speech: install the Debian packages "
         "libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us libespeak-ng-dev "
         "(scripts/install-deps.sh) and configure and build again (cmake -DWERKBANK_SPEECH=ON)";
}

struct Recogniser::Impl {};
struct Microphone::Impl {};
Recogniser::Recogniser(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Recogniser::Recogniser(Recogniser&&) noexcept = default;
Recogniser& Recogniser::operator=(Recogniser&&) noexcept = default;
Recogniser::~Recogniser() = default;
Result<Recogniser> Recogniser::create(const RecogniserOptions&) {
  return Result<Recogniser>::failure(speech_engines_missing_message());
}
Result<Recognition> Recogniser::recognise(const Audio&) {
  return Result<Recognition>::failure(speech_engines_missing_message());
}
Result<Recognition> Recogniser::listen(Microphone&) {
  return Result<Recognition>::failure(speech_engines_missing_message());
}
Status Recogniser::set_grammar(std::string_view, const std::vector<std::string>&) {
  return Status::failure(speech_engines_missing_message());
}
Status Recogniser::set_names(const std::vector<std::string>&) {
  return Status::failure(speech_engines_missing_message());
}
Status Recogniser::add_words(const std::filesystem::path&) {
  return Status::failure(speech_engines_missing_message());
}
bool Recogniser::knows_word(std::string_view) const { return false; }

Microphone::Microphone(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Microphone::Microphone(Microphone&&) noexcept = default;
Microphone& Microphone::operator=(Microphone&&) noexcept = default;
Microphone::~Microphone() = default;
Result<Microphone> Microphone::open() {
  return Result<Microphone>::failure(speech_engines_missing_message());
}

Result<Audio> synthesise(std::string_view, const Voice&) {
  return Result<Audio>::failure(speech_engines_missing_message());
}
Status play(std::string_view, const Voice&) {
  return Status::failure(speech_engines_missing_message());
}

}  // namespace werkbank::speech
