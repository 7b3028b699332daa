#pragma once
// A BML 1.0 realizer (docs/bml.md): Behavior Markup Language blocks, read with
// pugixml, scheduled before they start, and performed by the agents' own
// tasks — each behaviour becomes a PAR the planner expands (or, for head
// movements and gaze shifts, a small task over the motion and attention
// APIs) on the same per-agent task manager as English instructions, so a BML
// gaze and a walk told in English arbitrate as any two requests do. The
// realizer reports BML feedback (io::BmlFeedback): blockProgress,
// syncPointProgress with the global time each sync point was reached, and
// warningFeedback for what it could not do.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vh/base/diagnostic.h"
#include "vh/io/bml_feedback.h"

namespace vh::planner {
class Task;
}

namespace vh::runtime {

class Simulation;
struct Agent;

// Bounds on a BML input, so that a wrong file cannot flood memory or the
// terminal: a block's text (file or inline) up to 1 MiB, at most 256
// behaviours and 256 constraint references in a block, a speech text up to
// 4096 words.
inline constexpr std::size_t kMaxBmlBytes = 1u << 20;
inline constexpr std::size_t kMaxBmlBehaviours = 256;
inline constexpr std::size_t kMaxBmlConstraintRefs = 256;
inline constexpr std::size_t kMaxBmlWords = 4096;
// Speech timing when eSpeak NG cannot start: seconds per word, the rate (≈ 171
// words a minute) at which the agents' say task holds the voice.
inline constexpr double kBmlSecondsPerWord = 0.35;
// The XML namespace of vhuman's extension attributes (vh:manner, vh:effort).
inline constexpr std::string_view kVhBmlNamespace = "http://vhuman.org/bml";
inline constexpr std::string_view kBmlNamespace = "http://www.bml-initiative.org/bml/bml-1.0";

// The standard sync points, in the order they occur in a behaviour (BML 1.0
// spelling; the reader also takes stroke_start / stroke-start and the like).
// Face behaviours have attackPeak (the expression at its height) in place of
// ready and the stroke.
inline constexpr std::string_view kBmlSyncs[] = {"start", "ready", "attackPeak", "strokeStart", "stroke",
                                                 "strokeEnd", "relax", "end"};

// A time in a block: "beh1:stroke+0.5" (a behaviour's sync point plus an
// offset in seconds) or "2.5" (seconds after the block starts).
struct BmlRef {
  std::string behaviour;  // empty: an absolute block time
  std::string sync;       // a standard sync ("stroke") or a speech's <sync id>
  double offset = 0.0;    // seconds
  SourceLoc loc;
  std::string text;       // as written, for messages
};

struct BmlBehaviour {
  enum class Kind : std::uint8_t { Gaze, GazeShift, Locomotion, Gesture, Pointing, Head, Speech, Wait, Posture, Face };
  Kind kind = Kind::Wait;
  std::string id;
  std::string element;    // the XML name as written ("gazeShift")
  std::string target;     // gaze, gazeShift, locomotion, pointing, posture (a chair): a scene object or agent
  // gesture: BEAT, WAVE, …; head: NOD, SHAKE; locomotion: manner (WALK, RUN);
  // posture: the stance (STANDING, SITTING, …); faceLexeme and faceShift:
  // the lexeme (OPEN_MOUTH, RAISE_BROWS, …); faceFacs: "AU26" (its au)
  std::string lexeme;
  std::string mode;       // gesture, pointing: LEFT_HAND, RIGHT_HAND, BOTH_HANDS
  std::string influence;  // gaze: EYES, HEAD, NECK, SHOULDER, WAIST, WHOLE
  std::string manner;     // vh:manner words ("slowly and carefully"); vh:effort the same
  int repetition = 1;     // head: how many nods, [1, 10]
  double amount = 0.5;    // head, face: [0, 1]
  std::optional<double> duration;  // wait: seconds
  std::vector<std::string> words;  // speech: the text's words
  // speech: each <sync id> and the number of words before it
  std::vector<std::pair<std::string, std::size_t>> text_syncs;
  // Sync attributes: which of this behaviour's syncs is tied to what.
  std::vector<std::pair<std::string, BmlRef>> syncs;
  bool required = false;  // inside <required>: the block fails without it
  SourceLoc loc;
};

struct BmlConstraint {
  enum class Kind : std::uint8_t { Synchronize, Before, After };
  Kind kind = Kind::Synchronize;
  std::optional<BmlRef> ref;  // synchronize: optional (then the first sync is the anchor)
  std::vector<BmlRef> syncs;  // the <sync ref> children
  SourceLoc loc;
};

struct BmlBlock {
  enum class Composition : std::uint8_t { Merge, Append, Replace };
  std::string id;
  std::string character;  // characterId; empty: the addressee
  Composition composition = Composition::Merge;
  std::vector<BmlBehaviour> behaviours;
  std::vector<BmlConstraint> constraints;
  std::vector<std::string> interrupts;  // <interrupt target="BLOCK"/>: blocks to stop first
  // BMLA's appendAfter="b1,b2": start once those blocks (of any character)
  // have ended; blocks not running are not waited for.
  std::vector<std::string> append_after;
  // What the reader skipped (unknown behaviours, namespaces, attributes):
  // warningFeedback when the block is posted. type + text.
  std::vector<std::pair<std::string, std::string>> warnings;
  SourceLoc loc;
};

// Reads one <bml> block. Throws InputError at file:line:column for malformed
// XML, a root that is not <bml>, a block or behaviour without an id, a
// duplicate id, a bad sync reference or attribute value, or a text over
// kMaxBmlBytes; `first` is where the text starts in its file (an inline block
// in a story line), for the messages' lines and columns.
BmlBlock parse_bml(std::string_view text, const std::string& file, SourceLoc first = {});
// Reads a file (at most kMaxBmlBytes) and parses it.
BmlBlock load_bml_file(const std::string& path);

// A behaviour's timing: each sync point's offset from the behaviour's start,
// seconds, in the order they occur (speech adds its <sync id> points).
struct BmlTiming {
  std::vector<std::pair<std::string, double>> syncs;
  bool stretchable = false;  // gaze and wait: the hold between ready and relax may change
  // locomotion and posture: relax and end are when the body is measured to
  // arrive, not the model's prediction; what is tied to them waits for it.
  bool measured_end = false;
  std::optional<double> offset(std::string_view sync) const;
};

// The solved block: each behaviour's start in block time (seconds, >= 0) and
// its timing after stretching.
struct BmlSchedule {
  std::vector<double> start;
  std::vector<BmlTiming> timing;
  std::vector<std::string> warnings;  // constraints met only approximately
  // Per behaviour: the behaviour with a measured end (see BmlTiming) its
  // start was placed from, directly or through others (-1: none), and the
  // one a stretched relax/end was tied to. At run time such a start or end
  // moves by how much later (or earlier) that end really came.
  std::vector<int> start_anchor, end_anchor;
};

// Solves the sync references and constraints. Each behaviour is placed by its
// first tied sync (a behaviour tied to nothing starts with the block); gaze
// and wait stretch to meet a second tie; before/after delay a behaviour that
// is free to move. If a behaviour would start before the block, the whole
// block shifts later. Throws InputError naming the behaviours for a
// reference to an unknown behaviour or sync, a cycle, or a constraint that
// cannot hold.
BmlSchedule schedule_bml(const BmlBlock& block, const std::vector<BmlTiming>& timings);

// The jaw/viseme channel (docs/bml.md, "Lip movement").
// The mouth while one phoneme sounds: a few visemes of the phoneme classes
// (silence, lips closed, lip on teeth, tongue on teeth, other consonants,
// open, mid and close vowels), each with the jaw's opening in [0, 1]
// (0 closed … 1 the widest of speech, an open vowel).
struct Viseme {
  double start = 0.0;  // seconds from the line's start
  double end = 0.0;
  const char* name = "sil";  // "sil", "PP", "FF", "TH", "DD", "aa", "E", "I"
  float jaw = 0.0f;
};

// The viseme of an eSpeak NG phoneme mnemonic ("aI", "m", "_:").
Viseme viseme_of(const std::string& phoneme);

// An agent's jaw over a run: keys of (simulated seconds, opening in [0, 1]),
// linearly interpolated, closed (0) outside them. A voiced phoneme opens the
// jaw from its start (half its opening, at least kJawVoicedMin) to its full
// opening at its middle; a pause holds it closed but for kJawRampS at either
// edge, as the jaw closes after the voice stops and opens just before it
// starts again. So the jaw is open while the voice sounds, within a tick.
class JawTrack {
 public:
  // A line whose audio starts at `now`; whatever still sounded is cut there.
  void place(const std::vector<Viseme>& visemes, double now);
  // The voice stops at `now` (an interrupted line): the jaw closes over kJawCloseS.
  void cut(double now);
  float at(double t) const;

  // How long the jaw takes to close when a line is cut off, s.
  static constexpr double kJawCloseS = 0.08;
  // The ramps into and out of a pause, s; the least opening of a voiced phoneme.
  static constexpr double kJawRampS = 0.02;
  static constexpr float kJawVoicedMin = 0.06f;

 private:
  // Keys before this long ago are dropped (a long serve session), s.
  static constexpr double kKeepS = 1.0;
  std::vector<std::pair<double, float>> keys_;
};

struct BmlPlanning;  // bml_realizer.cpp: what a block is planned against

// Runs blocks for a Simulation (which owns one: Simulation::bml()).
class BmlRealizer {
 public:
  explicit BmlRealizer(Simulation& sim);
  ~BmlRealizer();
  BmlRealizer(const BmlRealizer&) = delete;
  BmlRealizer& operator=(const BmlRealizer&) = delete;

  // Takes a block for `character` (used when the block names none). What is
  // wrong with it at this point (an unknown character or target, an
  // infeasible schedule) is warningFeedback, not an exception.
  void post(BmlBlock block, const std::string& character = {});
  // Called by Simulation::step before the tasks run: starts blocks and
  // submits the behaviours due this tick.
  void before_tasks();
  // Called after the tasks ran: the sync points reached become feedback.
  void after_tasks();
  // No block waiting, running or with feedback still to give.
  bool idle() const;
  // Every feedback so far, in order.
  const std::vector<io::BmlFeedback>& feedback() const { return feedback_; }
  // When a feedback id ("bml1:g1:stroke", "bml1:end") was reached, seconds.
  std::optional<double> reached(std::string_view id) const;
  // Each agent's speech audio so far (eSpeak NG): mono 16-bit samples from
  // 0 s at audio_rate() a second; empty when nothing was said (or eSpeak NG
  // could not start; speech is then timed at kBmlSecondsPerWord).
  const std::map<std::string, std::vector<std::int16_t>>& audio() const { return audio_; }
  int audio_rate() const { return audio_rate_; }
  // How far `agent`'s jaw is open at simulated time t, in [0, 1]: the
  // visemes of what it is saying or an open-mouth face behaviour, whichever
  // is wider. Simulation sets it into motion::PoseJob::jaw_open and records
  // it in the trace's frames.
  float jaw_open(const std::string& agent, double t) const;
  // A line said outside BML (a say task's), spoken from `now`: synthesised
  // into the agent's voice track and jaw, unless a BML speech placed its own
  // audio this tick (it is that line) or eSpeak NG cannot start.
  void voice_line(const std::string& agent, const std::string& text, double now);
  // Writes samples as a mono 16-bit PCM WAV file (a track of audio()).
  // Throws std::runtime_error if it cannot.
  static void write_wav(const std::string& path, int rate, const std::vector<std::int16_t>& samples);

  struct Running;

 private:
  void warn(const std::string& character, const std::string& id, const std::string& type, const std::string& text);
  // A block not performed: its warning, reported at once.
  void refuse(const Running& r, const std::string& type, const std::string& why);
  // The block's character if she can take it (none: refused).
  Agent* admit(Running& r);
  // Behaviour i's timing and chain; warns what it cannot perform (skip).
  BmlTiming plan_behaviour(Running& r, std::size_t i, BmlPlanning& pl);
  BmlTiming plan_speech(const BmlBehaviour& b, BmlPlanning& pl, const std::string& character,
                        std::vector<std::unique_ptr<planner::Task>>& chain, std::string& problem);
  void emit(const std::string& character, io::BmlFeedback f);
  void start_block(Running& r);
  void stop_block(Running& r, const std::string& why);

  Simulation& sim_;
  std::vector<std::unique_ptr<Running>> blocks_;
  std::vector<io::BmlFeedback> feedback_;
  std::map<std::string, double, std::less<>> reached_;
  std::map<std::string, int> standing_gaze_;  // by agent: the gazeShift's attention request
  std::map<std::string, std::vector<std::int16_t>> audio_;  // by agent
  std::map<std::string, JawTrack, std::less<>> jaw_;          // by agent: speech's visemes
  std::map<std::string, float, std::less<>> face_jaw_;        // by agent: an open-mouth face behaviour, [0, 1]
  std::map<std::string, double> voiced_at_;                   // by agent: when BML speech last placed its audio
  int audio_rate_ = 0;
  std::map<std::string, int> head_owner_;  // by agent: the head task moving the head (0: none)
  int head_serial_ = 0;
};

}  // namespace vh::runtime
