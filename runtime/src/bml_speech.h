#pragma once
// Speech with a voice: eSpeak NG (Debian libespeak-ng-dev) synthesises a
// speech behaviour's words; its word events time the <sync> points and its
// length is the speech's duration. Deterministic: the same words give the
// same samples.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vh::runtime {

struct SpeechAudio {
  int rate = 22050;                    // samples per second (eSpeak NG's)
  std::vector<std::int16_t> samples;   // mono, 16-bit
  std::vector<double> word_starts;     // seconds from the start, one per word given
  double duration = 0.0;               // seconds
};

// nullopt when eSpeak NG cannot start (its voice data missing) or gives no
// audio; the caller then times speech by its words.
std::optional<SpeechAudio> synthesize(const std::vector<std::string>& words);

// A mono 16-bit PCM RIFF/WAVE file. Throws std::runtime_error if it cannot be written.
void write_wav(const std::string& path, int rate, const std::vector<std::int16_t>& samples);

}  // namespace vh::runtime
