#include "bml_speech.h"

#include <espeak-ng/speak_lib.h>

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
    const int r = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_DONT_EXIT);
    if (r <= 0) return;
    if (espeak_SetVoiceByName("en") != EE_OK) return;
    espeak_SetParameter(espeakRATE, espeakRATE_NORMAL, 0);
    rate = r;
  }
};

struct Collect {
  std::vector<std::int16_t>* samples;
  std::vector<std::pair<int, int>>* words;  // (character position, ms)
};

int on_synth(short* wav, int n, espeak_EVENT* events) {
  auto* c = static_cast<Collect*>(events->user_data);
  if (wav && n > 0) c->samples->insert(c->samples->end(), wav, wav + n);
  for (espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e)
    if (e->type == espeakEVENT_WORD) c->words->emplace_back(e->text_position, e->audio_position);
  return 0;
}

// Characters (UTF-8 code points) in s: eSpeak NG counts text positions so.
int chars(const std::string& s) {
  int n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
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
  Collect c{&a.samples, &events};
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
  const std::size_t bytes = a.samples.size() * sizeof(std::int16_t);
  if (kept_bytes + bytes <= kSpeechStoreBytes) {
    done.emplace(text, a);
    kept_bytes += bytes;
  }
  return a;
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
