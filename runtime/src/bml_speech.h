#pragma once
// Speech with a voice: eSpeak NG (Debian libespeak-ng-dev) synthesises a
// speech behaviour's words; its word events time the <sync> points and its
// length is the speech's duration. Deterministic: the same words give the
// same samples. Its phoneme events give the visemes, and so the jaw.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vh/runtime/bml.h"

namespace vh::runtime {

struct SpeechAudio {
  int rate = 22050;                    // samples per second (eSpeak NG's)
  std::vector<std::int16_t> samples;   // mono, 16-bit
  std::vector<double> word_starts;     // seconds from the start, one per word given
  double duration = 0.0;               // seconds
  std::vector<Viseme> visemes;         // in order, covering [0, duration]
};

// nullopt when eSpeak NG cannot start (its voice data missing) or gives no
// audio; the caller then times speech by its words.
std::optional<SpeechAudio> synthesize(const std::vector<std::string>& words);

// How long a voice track (from 0 s) may get, s: 30 minutes, about 80 MB of
// 16-bit samples at 22 kHz.
inline constexpr double kMaxTrackS = 30.0 * 60.0;
// Writes a line's samples into an agent's track (from 0 s, at the line's
// rate) from `now` on, over whatever was there; returns the first sample's
// index. A line ending past kMaxTrackS is not written.
std::size_t place_audio(std::vector<std::int16_t>& track, const SpeechAudio& audio, double now);

// A mono 16-bit PCM RIFF/WAVE file. Throws std::runtime_error if it cannot be written.
void write_wav(const std::string& path, int rate, const std::vector<std::int16_t>& samples);

}  // namespace vh::runtime
