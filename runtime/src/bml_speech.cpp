#include "bml_speech.h"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

#include "vh/io/file_output.h"

namespace vh::runtime {
namespace {

// eSpeak NG keeps global state: it is started once, on first use, with the
// default English voice at its normal rate (175 words a minute). A line
// synthesised after others can come out slightly different from the same
// line synthesised first, so each text is synthesised once per process and
// kept: the same words give the same samples within a run, and the same
// input gives the same bytes run after run. The store is bounded (a long
// `vhuman serve` session would otherwise grow with every new line): past
// kSpeechStoreBytes of samples, new texts are synthesised each time and not
// kept, so only such a session can hear a repeated line differ slightly.
constexpr std::size_t kSpeechStoreBytes = std::size_t{64} << 20;  // about 25 minutes at 22 kHz
struct Engine {
  int rate = 0;  // 0: could not start
  Engine() {
    const int r = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_DONT_EXIT | espeakINITIALIZE_PHONEME_EVENTS);
    if (r <= 0) return;
    if (espeak_SetVoiceByName("en") != EE_OK) return;
    espeak_SetParameter(espeakRATE, espeakRATE_NORMAL, 0);
    rate = r;
  }
};

struct Collect {
  std::vector<std::int16_t>* samples;
  std::vector<std::pair<int, int>>* words;  // (character position, ms)
  std::vector<std::pair<int, std::string>>* phonemes;  // (ms, mnemonic)
};

int on_synth(short* wav, int n, espeak_EVENT* events) {
  auto* c = static_cast<Collect*>(events->user_data);
  if (wav && n > 0) c->samples->insert(c->samples->end(), wav, wav + n);
  for (espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e)
    if (e->type == espeakEVENT_WORD) c->words->emplace_back(e->text_position, e->audio_position);
    else if (e->type == espeakEVENT_PHONEME)
      c->phonemes->emplace_back(e->audio_position, std::string(e->id.string, strnlen(e->id.string, sizeof e->id.string)));
  return 0;
}

// Characters (UTF-8 code points) in s: eSpeak NG counts text positions so.
int chars(const std::string& s) {
  int n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

// Each phoneme from its event to the next one's (the last to the audio's
// end), the time before the first a silence.
std::vector<Viseme> visemes_of(const std::vector<std::pair<int, std::string>>& phonemes, double duration) {
  std::vector<Viseme> out;
  double t = 0.0;
  for (std::size_t i = 0; i < phonemes.size(); ++i) {
    const double start = std::clamp(phonemes[i].first / 1000.0, t, duration);
    const double end = i + 1 < phonemes.size() ? std::clamp(phonemes[i + 1].first / 1000.0, start, duration) : duration;
    if (start > t) out.push_back({t, start, "sil", 0.0f});
    if (end <= start) continue;
    Viseme v = viseme_of(phonemes[i].second);
    v.start = start;
    v.end = end;
    out.push_back(v);
    t = end;
  }
  if (t < duration) out.push_back({t, duration, "sil", 0.0f});
  return out;
}

// eSpeak NG's phoneme events can run a tick or so behind its samples, so
// the samples have the last word on where the voice is silent: each run of
// digital silence of kPauseS or more is a pause, carved out of the visemes
// it overlaps (a viseme it splits keeps both sides).
constexpr double kPauseS = 0.03;
constexpr int kSilentLevel = 8;  // |sample| at or below: silence (-72 dBFS)

std::vector<Viseme> carve_pauses(std::vector<Viseme> visemes, const std::vector<std::int16_t>& samples, int rate) {
  std::vector<std::pair<double, double>> pauses;
  const auto min_run = static_cast<std::size_t>(kPauseS * rate);
  for (std::size_t i = 0; i < samples.size();) {
    std::size_t e = i;
    while (e < samples.size() && std::abs(samples[e]) <= kSilentLevel) ++e;
    if (e - i >= min_run) pauses.emplace_back(static_cast<double>(i) / rate, static_cast<double>(e) / rate);
    i = std::max(e, i + 1);
  }
  for (const auto& [a, b] : pauses) {
    std::vector<Viseme> out;
    for (const Viseme& v : visemes) {
      if (v.jaw <= 0.0f || v.end <= a || v.start >= b) {
        out.push_back(v);
        continue;
      }
      if (v.start < a) out.push_back({v.start, a, v.name, v.jaw});
      if (v.end > b) out.push_back({b, v.end, v.name, v.jaw});
    }
    out.push_back({a, b, "sil", 0.0f});
    std::stable_sort(out.begin(), out.end(), [](const Viseme& x, const Viseme& y) { return x.start < y.start; });
    visemes = std::move(out);
  }
  return visemes;
}

// Little-endian words of the RIFF header and samples.
void put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}
void put16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v));
  out.push_back(static_cast<char>(v >> 8));
}

}  // namespace

Viseme viseme_of(const std::string& p) {
  // A few visemes by phoneme class, as lip-sync practice groups them: open
  // vowels drop the jaw furthest, mid and close vowels less, consonants
  // little, bilabials shut the lips with the jaw nearly closed; a pause
  // closes it. eSpeak NG's English mnemonics: vowels begin with a, A, &, 0,
  // O, V, @, 3, e, E, o, i, I, u, U, y; consonants with a lower-case letter or
  // T, D, S, Z, N.
  if (p.empty() || p[0] == '_') return {0.0, 0.0, "sil", 0.0f};
  const char c = p[0];
  if (c == 'a' || c == 'A' || c == '&') return {0.0, 0.0, "aa", 0.9f};
  if (c == '0' || c == 'O' || c == 'V') return {0.0, 0.0, "aa", 0.75f};
  if (c == '@' || c == '3' || c == 'e' || c == 'E' || c == 'o') return {0.0, 0.0, "E", 0.55f};
  if (c == 'i' || c == 'I' || c == 'u' || c == 'U' || c == 'y') return {0.0, 0.0, "I", 0.35f};
  if (c == 'p' || c == 'b' || c == 'm') return {0.0, 0.0, "PP", 0.08f};
  if (c == 'f' || c == 'v') return {0.0, 0.0, "FF", 0.12f};
  if (c == 'T' || c == 'D') return {0.0, 0.0, "TH", 0.2f};
  return {0.0, 0.0, "DD", 0.18f};
}

void JawTrack::place(const std::vector<Viseme>& visemes, double now) {
  std::erase_if(keys_, [&](const auto& k) { return k.first >= now || k.first < now - kKeepS; });
  keys_.emplace_back(now, 0.0f);
  for (const Viseme& v : visemes) {
    if (v.jaw <= 0.0f) {
      // Closed through a pause but for the ramps at its edges.
      const double ramp = std::min(kJawRampS, (v.end - v.start) / 3.0);
      keys_.emplace_back(now + v.start + ramp, 0.0f);
      keys_.emplace_back(now + v.end - ramp, 0.0f);
    } else {
      // Open from the phoneme's start, widest at its middle.
      keys_.emplace_back(now + v.start, std::min(v.jaw, std::max(0.5f * v.jaw, kJawVoicedMin)));
      keys_.emplace_back(now + 0.5 * (v.start + v.end), v.jaw);
    }
  }
  if (!visemes.empty()) keys_.emplace_back(now + visemes.back().end + kJawRampS, 0.0f);
  // Keys of the same time (a silence after a silence) are kept in order.
  std::stable_sort(keys_.begin(), keys_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

void JawTrack::cut(double now) {
  const float open = at(now);
  std::erase_if(keys_, [&](const auto& k) { return k.first > now; });
  keys_.emplace_back(now, open);
  keys_.emplace_back(now + kJawCloseS, 0.0f);
}

float JawTrack::at(double t) const {
  auto after = std::upper_bound(keys_.begin(), keys_.end(), t, [](double x, const auto& k) { return x < k.first; });
  if (after == keys_.begin() || after == keys_.end()) return 0.0f;
  const auto& [t1, j1] = *after;
  const auto& [t0, j0] = *std::prev(after);
  if (t1 - t0 < 1e-9) return j1;
  return static_cast<float>(j0 + (j1 - j0) * (t - t0) / (t1 - t0));
}

std::optional<SpeechAudio> synthesize(const std::vector<std::string>& words) {
  static Engine engine;
  static std::map<std::string, SpeechAudio> done;
  static std::size_t kept_bytes = 0;
  if (engine.rate <= 0 || words.empty()) return std::nullopt;
  std::string text;
  std::vector<int> starts;  // 1-based character position of each word
  for (const std::string& w : words) {
    if (!text.empty()) text += ' ';
    starts.push_back(chars(text) + 1);
    text += w;
  }
  if (auto it = done.find(text); it != done.end()) return it->second;
  SpeechAudio a;
  a.rate = engine.rate;
  std::vector<std::pair<int, int>> events;
  std::vector<std::pair<int, std::string>> phonemes;
  Collect c{&a.samples, &events, &phonemes};
  espeak_SetSynthCallback(on_synth);
  if (espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, &c) != EE_OK ||
      espeak_Synchronize() != EE_OK || a.samples.empty())
    return std::nullopt;
  a.duration = static_cast<double>(a.samples.size()) / a.rate;
  // Each word starts at the first word event at or after its first
  // character (eSpeak may read "42" as two words, or skip punctuation).
  std::size_t e = 0;
  double last = 0.0;
  for (int s : starts) {
    while (e < events.size() && events[e].first < s) ++e;
    const double t = e < events.size() ? events[e].second / 1000.0 : a.duration;
    last = std::max(last, std::min(t, a.duration));
    a.word_starts.push_back(last);
  }
  a.visemes = carve_pauses(visemes_of(phonemes, a.duration), a.samples, a.rate);
  const std::size_t bytes = a.samples.size() * sizeof(std::int16_t);
  if (kept_bytes + bytes <= kSpeechStoreBytes) {
    done.emplace(text, a);
    kept_bytes += bytes;
  }
  return a;
}

std::size_t place_audio(std::vector<std::int16_t>& track, const SpeechAudio& audio, double now) {
  const auto from = static_cast<std::size_t>(std::llround(now * audio.rate));
  // A track is kept from 0 s; a line past kMaxTrackS (a long serve session)
  // is heard by the jaw only, so that the track stays bounded.
  if (static_cast<double>(from + audio.samples.size()) > kMaxTrackS * audio.rate) return from;
  if (track.size() < from + audio.samples.size()) track.resize(from + audio.samples.size(), 0);
  std::copy(audio.samples.begin(), audio.samples.end(), track.begin() + static_cast<std::ptrdiff_t>(from));
  return from;
}

void write_wav(const std::string& path, int rate, const std::vector<std::int16_t>& samples) {
  const auto bytes = static_cast<std::uint32_t>(samples.size() * 2);
  std::string out = "RIFF";
  out.reserve(44 + bytes);
  put32(out, 36 + bytes);
  out += "WAVEfmt ";
  put32(out, 16);
  put16(out, 1);  // PCM
  put16(out, 1);  // mono
  put32(out, static_cast<std::uint32_t>(rate));
  put32(out, static_cast<std::uint32_t>(rate) * 2);
  put16(out, 2);
  put16(out, 16);
  out += "data";
  put32(out, bytes);
  for (std::int16_t s : samples) put16(out, static_cast<std::uint16_t>(s));
  // As every output: a temporary made exclusively, then renamed.
  io::write_file_atomic(path, out);
}

}  // namespace vh::runtime
