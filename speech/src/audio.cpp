// 16-bit PCM WAV files, resampling and noise.
#include "werkbank/speech/audio.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>

namespace werkbank::speech {
namespace {

std::uint32_t le32(const unsigned char* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t le16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

void put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void put16(std::string& out, std::uint16_t v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>(v >> 8);
}

std::int16_t clamp16(double v) {
  return static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.0, 32767.0)));
}

}  // namespace

double Audio::seconds() const {
  return sample_rate > 0 ? static_cast<double>(samples.size()) / sample_rate : 0.0;
}

Result<Audio> read_wav(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<Audio>::failure(where + ": cannot open the sound file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 12 || std::memcmp(b, "RIFF", 4) != 0 || std::memcmp(b + 8, "WAVE", 4) != 0)
    return Result<Audio>::failure(where + ": not a WAV file (no RIFF/WAVE header)");
  int channels = 0, bits = 0, format = 0;
  Audio audio;
  bool have_format = false;
  std::size_t at = 12;
  while (at + 8 <= bytes.size()) {
    const std::uint32_t size = le32(b + at + 4);
    const std::size_t body = at + 8;
    if (std::memcmp(b + at, "fmt ", 4) == 0) {
      if (size < 16 || body + 16 > bytes.size())
        return Result<Audio>::failure(where + ": the fmt chunk is truncated");
      format = le16(b + body);
      channels = le16(b + body + 2);
      audio.sample_rate = static_cast<int>(le32(b + body + 4));
      bits = le16(b + body + 14);
      have_format = true;
    } else if (std::memcmp(b + at, "data", 4) == 0) {
      if (!have_format)
        return Result<Audio>::failure(where + ": the data chunk comes before the fmt chunk");
      // 1 = PCM; 0xFFFE = WAVE_FORMAT_EXTENSIBLE (PCM in the files many tools write).
      if ((format != 1 && format != 0xFFFE) || bits != 16 || channels < 1 || audio.sample_rate <= 0)
        return Result<Audio>::failure(
            where + ": only 16-bit PCM is read, this is format " + std::to_string(format) +
            " with " + std::to_string(bits) + " bits and " + std::to_string(channels) +
            " channel(s); convert it, e.g. sox IN -b 16 -c 1 -r 16000 OUT.wav");
      const std::size_t available = std::min<std::size_t>(size, bytes.size() - body);
      const std::size_t frames = available / (2 * static_cast<std::size_t>(channels));
      audio.samples.resize(frames);
      for (std::size_t i = 0; i < frames; ++i) {
        long sum = 0;
        for (int c = 0; c < channels; ++c)
          sum += static_cast<std::int16_t>(le16(b + body + 2 * (i * channels + c)));
        audio.samples[i] = static_cast<std::int16_t>(sum / channels);
      }
      return audio;
    }
    at = body + size + (size & 1);
  }
  return Result<Audio>::failure(where + ": no data chunk (the file is truncated?)");
}

Status write_wav(const std::filesystem::path& path, const Audio& audio) {
  std::string out;
  const auto data_bytes = static_cast<std::uint32_t>(audio.samples.size() * 2);
  out += "RIFF";
  put32(out, 36 + data_bytes);
  out += "WAVEfmt ";
  put32(out, 16);
  put16(out, 1);  // PCM
  put16(out, 1);  // mono
  put32(out, static_cast<std::uint32_t>(audio.sample_rate));
  put32(out, static_cast<std::uint32_t>(audio.sample_rate * 2));
  put16(out, 2);
  put16(out, 16);
  out += "data";
  put32(out, data_bytes);
  for (auto s : audio.samples) put16(out, static_cast<std::uint16_t>(s));
  std::ofstream file(path, std::ios::binary);
  if (!file) return Status::failure(path.string() + ": cannot write the sound file");
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!file) return Status::failure(path.string() + ": writing the sound file failed");
  return ok_status();
}

Audio resample(const Audio& audio, int sample_rate) {
  if (audio.sample_rate == sample_rate || audio.samples.empty()) {
    Audio same = audio;
    same.sample_rate = sample_rate;
    return same;
  }
  const double ratio = static_cast<double>(sample_rate) / audio.sample_rate;
  const double cutoff = std::min(1.0, ratio);  // of the input's Nyquist frequency
  constexpr int kHalfWidth = 16;               // taps on each side, at the input's rate
  const double width = kHalfWidth / cutoff;
  const auto n_in = static_cast<long>(audio.samples.size());
  const auto n_out = static_cast<long>(std::floor(static_cast<double>(n_in) * ratio));
  Audio out;
  out.sample_rate = sample_rate;
  out.samples.resize(static_cast<std::size_t>(std::max(0L, n_out)));
  for (long i = 0; i < n_out; ++i) {
    const double centre = static_cast<double>(i) / ratio;
    const long first = std::max(0L, static_cast<long>(std::ceil(centre - width)));
    const long last = std::min(n_in - 1, static_cast<long>(std::floor(centre + width)));
    double sum = 0;
    for (long k = first; k <= last; ++k) {
      const double x = (static_cast<double>(k) - centre) * cutoff;
      const double sinc = x == 0 ? 1.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
      const double window =
          0.5 + 0.5 * std::cos(std::numbers::pi * (static_cast<double>(k) - centre) / width);
      sum += audio.samples[static_cast<std::size_t>(k)] * sinc * window * cutoff;
    }
    out.samples[static_cast<std::size_t>(i)] = clamp16(sum);
  }
  return out;
}

Audio with_noise(const Audio& audio, double snr_db, std::uint32_t seed) {
  Audio out = audio;
  if (audio.samples.empty()) return out;
  // The speaking frames: 20 ms frames within 30 dB of the loudest frame.
  const std::size_t frame =
      std::max<std::size_t>(1, static_cast<std::size_t>(audio.sample_rate) / 50);
  std::vector<double> energies;
  for (std::size_t at = 0; at < audio.samples.size(); at += frame) {
    double e = 0;
    const std::size_t end = std::min(audio.samples.size(), at + frame);
    for (std::size_t i = at; i < end; ++i)
      e += static_cast<double>(audio.samples[i]) * audio.samples[i];
    energies.push_back(e / static_cast<double>(end - at));
  }
  const double loudest = *std::max_element(energies.begin(), energies.end());
  double power = 0;
  int speaking = 0;
  for (double e : energies)
    if (e >= loudest * 1e-3) {
      power += e;
      ++speaking;
    }
  if (speaking == 0 || power <= 0) return out;
  power /= speaking;
  const double sigma = std::sqrt(power / std::pow(10.0, snr_db / 10.0));
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (auto& s : out.samples) s = clamp16(s + noise(random));
  return out;
}

}  // namespace werkbank::speech
