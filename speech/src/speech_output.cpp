// SpeechOutput: replies spoken on a thread of their own, so the dialog never waits for them.
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <iostream>
#include <mutex>
#include <thread>

#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {

Status Voice::validate() const {
  if (name.empty()) return Status::failure("voice.name must not be empty");
  if (words_per_minute < 80 || words_per_minute > 450)
    return Status::failure("voice.words_per_minute must be in [80, 450], got " +
                           std::to_string(words_per_minute));
  return ok_status();
}

struct SpeechOutput::Impl {
  std::filesystem::path folder;  // empty: the speaker
  Voice voice;
  int count = 0;
  std::mutex lock;
  std::condition_variable changed;
  std::deque<std::pair<std::string, std::filesystem::path>> queue;
  bool busy = false, stopping = false;
  std::thread worker;

  void run() {
    for (;;) {
      std::pair<std::string, std::filesystem::path> job;
      {
        std::unique_lock l(lock);
        changed.wait(l, [this] { return stopping || !queue.empty(); });
        if (queue.empty()) return;
        job = std::move(queue.front());
        queue.pop_front();
        busy = true;
      }
      Status done = ok_status();
      if (job.second.empty()) {
        done = play(job.first, voice);
      } else if (auto audio = synthesise(job.first, voice); audio) {
        done = write_wav(job.second, *audio);
      } else {
        done = Status::failure(audio.error().message);
      }
      if (!done) std::cerr << "werkbank speech: " << done.error().message << "\n";
      {
        std::lock_guard l(lock);
        busy = false;
      }
      changed.notify_all();
    }
  }

  void finish() {
    std::unique_lock l(lock);
    changed.wait(l, [this] { return queue.empty() && !busy; });
  }

  ~Impl() {
    {
      std::lock_guard l(lock);
      stopping = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
  }
};

SpeechOutput::SpeechOutput(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  impl_->worker = std::thread([impl = impl_.get()] { impl->run(); });
}
SpeechOutput::SpeechOutput(SpeechOutput&&) noexcept = default;
SpeechOutput& SpeechOutput::operator=(SpeechOutput&&) noexcept = default;
SpeechOutput::~SpeechOutput() = default;  // Impl's destructor speaks what is queued, then stops

Result<SpeechOutput> SpeechOutput::to_folder(const std::filesystem::path& folder, Voice voice) {
  if (auto valid = voice.validate(); !valid)
    return Result<SpeechOutput>::failure(valid.error().message);
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    return Result<SpeechOutput>::failure(folder.string() +
                                         ": cannot make the folder for the replies");
  // A synthesis now says at once whether eSpeak NG works, rather than on every reply.
  if (auto probe = synthesise("", voice); !probe)
    return Result<SpeechOutput>::failure(probe.error().message);
  auto impl = std::make_unique<Impl>();
  impl->folder = folder;
  impl->voice = std::move(voice);
  return SpeechOutput(std::move(impl));
}

Result<SpeechOutput> SpeechOutput::to_speaker(Voice voice) {
  if (auto valid = voice.validate(); !valid)
    return Result<SpeechOutput>::failure(valid.error().message);
  auto impl = std::make_unique<Impl>();
  impl->voice = std::move(voice);
  return SpeechOutput(std::move(impl));
}

std::string SpeechOutput::say(std::string_view text) {
  std::filesystem::path file;
  {
    std::lock_guard l(impl_->lock);
    if (!impl_->folder.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "reply-%04d.wav", ++impl_->count);
      file = impl_->folder / name;
    }
    impl_->queue.emplace_back(std::string(text), file);
  }
  impl_->changed.notify_all();
  return file.string();
}

void SpeechOutput::finish() {
  if (impl_) impl_->finish();
}

}  // namespace werkbank::speech
