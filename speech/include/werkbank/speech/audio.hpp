#pragma once
// Sound as werkbank's speech front-end passes it around: 16-bit mono samples at a rate, the
// WAV files they are read from and written to, a resampler (eSpeak NG speaks at 22050 Hz,
// PocketSphinx's model hears 16 kHz) and white noise at a signal-to-noise ratio for the
// evaluation.
//
//   auto audio = read_wav("take-the-red-bolt.wav");      // any rate, mono or stereo
//   auto heard = resample(*audio, 16000);
//   auto noisy = with_noise(heard, 10.0, /*seed=*/7);    // 10 dB SNR

#include <cstdint>
#include <filesystem>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::speech {

struct Audio {
  int sample_rate = 16000;            // samples per second
  std::vector<std::int16_t> samples;  // mono
  double seconds() const;
};

// A RIFF/WAVE file of 16-bit PCM (mono, or several channels mixed down). Other encodings,
// a truncated file or a missing "data" chunk are errors that name the file.
Result<Audio> read_wav(const std::filesystem::path& path);
// Writes 16-bit mono PCM; the folder must exist.
Status write_wav(const std::filesystem::path& path, const Audio& audio);

// The same sound at another rate (windowed-sinc interpolation, low-passed below the lower
// Nyquist frequency).
Audio resample(const Audio& audio, int sample_rate);

// The sound with white Gaussian noise added so that the signal's power over the noise's is
// `snr_db` decibels. The signal's power is taken over the samples where it speaks (frames of
// 20 ms within 30 dB of the loudest), so leading and trailing silence does not lower it.
// Deterministic for a seed.
Audio with_noise(const Audio& audio, double snr_db, std::uint32_t seed);

}  // namespace werkbank::speech
