// vh_bench_report: turns Google Benchmark JSON files (written with
// --benchmark_out_format=json --benchmark_repetitions=N) into the generated
// section of docs/performance.md and the crowd-scaling plot.
//
// Per benchmark it takes the N repetition runs (aggregate rows are ignored and
// recomputed) and reports the median, min, max and coefficient of variation
// (sample standard deviation / mean) of the CPU time and of every user counter.
// The summary compares the medians against the project's targets, which live
// in one table below (kTargets). Everything written depends only on the input
// files (dates come from their "context"), so the same input gives the same
// bytes out.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "vh/base/diagnostic.h"

// Both set by bench/CMakeLists.txt from the build tree that built the benchmarks.
#ifndef VH_COMPILER
#define VH_COMPILER "unknown compiler"
#endif
#ifndef VH_BUILD_TYPE
#define VH_BUILD_TYPE "unknown"
#endif

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kBegin = "<!-- bench:table:begin -->";
constexpr const char* kEnd = "<!-- bench:table:end -->";

// ---------------------------------------------------------------- statistics

struct Stats {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  double cv = 0.0;  // sample standard deviation / mean; 0 with one sample
  std::size_t n = 0;
};

// Requires at least one value.
Stats stats_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Stats s;
  s.n = v.size();
  s.min = v.front();
  s.max = v.back();
  const std::size_t h = v.size() / 2;
  s.median = v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  if (v.size() > 1 && mean != 0.0) {
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    s.cv = std::sqrt(ss / static_cast<double>(v.size() - 1)) / std::fabs(mean);
  }
  return s;
}

// ---------------------------------------------------------------- input

// One benchmark of one binary, with its repetitions in the order run.
struct Benchmark {
  std::string binary;  // "bench_runtime"
  std::string name;    // "BM_Crowd/100"
  std::string file;    // the JSON file it came from
  std::string time_unit = "ns";
  std::string label;
  std::string error;                 // Google Benchmark's error message, if any repetition failed
  std::vector<double> cpu_s;         // CPU time per iteration, seconds, per repetition
  std::vector<std::pair<std::string, std::vector<double>>> counters;  // in first-seen order

  const std::vector<double>* counter(const std::string& key) const {
    for (const auto& [k, v] : counters)
      if (k == key) return &v;
    return nullptr;
  }
};

struct RunContext {
  std::string date;  // "YYYY-MM-DD"
  double load_1min = -1.0;  // negative: not given
  double mhz = 0.0;
};

struct Input {
  std::vector<Benchmark> benchmarks;
  std::vector<RunContext> contexts;

  const Benchmark* find(const std::string& binary, const std::string& name) const {
    for (const Benchmark& b : benchmarks)
      if (b.binary == binary && b.name == name) return &b;
    return nullptr;
  }
};

double unit_seconds(const std::string& unit, const std::string& where) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  throw vh::InputError({where, 0, 0}, "time_unit \"" + unit + "\": expected ns, us, ms or s");
}

// Keys of a run object that are Google Benchmark's own; every other numeric
// key is a user counter (items_per_second and bytes_per_second included).
bool is_builtin_key(const std::string& k) {
  static const char* kKeys[] = {"name",        "family_index",  "per_family_instance_index",
                                "run_name",    "run_type",      "repetitions",
                                "repetition_index", "threads",  "iterations",
                                "real_time",   "cpu_time",      "time_unit",
                                "label",       "error_occurred", "error_message",
                                "aggregate_name", "aggregate_unit", "big_o",
                                "rms",         "complexity"};
  for (const char* key : kKeys)
    if (k == key) return true;
  return false;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw vh::InputError({p.string(), 0, 0}, "cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double number_at(const json& run, const char* key, const std::string& where) {
  auto it = run.find(key);
  if (it == run.end() || !it->is_number())
    throw vh::InputError({where, 0, 0}, std::string("\"") + key + "\": expected a number");
  return it->get<double>();
}

// One run object of file `file` into `mine` (this file's benchmarks so far).
void add_run(const json& run, const std::string& binary, const std::string& file, const std::string& where,
             const Input& input, std::vector<Benchmark>& mine) {
  if (!run.is_object()) throw vh::InputError({where, 0, 0}, "expected an object");
  if (run.value("run_type", std::string("iteration")) != "iteration") return;
  std::string name;
  if (run.contains("run_name") && run["run_name"].is_string())
    name = run["run_name"].get<std::string>();
  else if (run.contains("name") && run["name"].is_string())
    name = run["name"].get<std::string>();
  else
    throw vh::InputError({where, 0, 0}, "expected a \"name\" string");

  auto it = std::find_if(mine.begin(), mine.end(), [&](const Benchmark& b) { return b.name == name; });
  if (it == mine.end()) {
    if (const Benchmark* other = input.find(binary, name))
      throw vh::InputError({file, 0, 0}, name + " of " + binary + " is also in " + other->file +
                                             "; expected each benchmark in one file");
    mine.push_back(Benchmark{});
    it = mine.end() - 1;
    it->binary = binary;
    it->name = name;
    it->file = file;
  }
  Benchmark& b = *it;
  if (run.value("error_occurred", false)) {
    b.error = run.value("error_message", std::string("error"));
    return;
  }
  b.time_unit = run.value("time_unit", std::string("ns"));
  b.label = run.value("label", std::string());
  b.cpu_s.push_back(number_at(run, "cpu_time", where) * unit_seconds(b.time_unit, where));
  for (const auto& [key, value] : run.items()) {
    if (is_builtin_key(key) || !value.is_number()) continue;
    auto c = std::find_if(b.counters.begin(), b.counters.end(), [&](const auto& kv) { return kv.first == key; });
    if (c == b.counters.end()) {
      b.counters.emplace_back(key, std::vector<double>{});
      c = b.counters.end() - 1;
    }
    c->second.push_back(value.get<double>());
  }
}

// Google Benchmark writes a NaN or infinite counter (e.g. the CV of a counter
// that is 0 in every repetition) as a bare NaN / Infinity, which is not JSON.
// Those become null, a value the report treats as absent. `shifts` records
// (offset in the result, bytes added so far) to map error offsets back.
std::string nulls_for_non_finite(const std::string& text, std::vector<std::pair<std::size_t, long>>& shifts) {
  static const char* kTokens[] = {"-Infinity", "Infinity", "-NaN", "NaN"};
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  long added = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size())
        out += text[++i];
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    bool replaced = false;
    for (const char* t : kTokens) {
      const std::size_t n = std::char_traits<char>::length(t);
      if (text.compare(i, n, t) == 0) {
        out += "null";
        added += 4 - static_cast<long>(n);
        shifts.emplace_back(out.size(), added);
        i += n - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

void load_file(const fs::path& path, Input& input) {
  const std::string file = path.string();
  const std::string text = read_text(path);
  json doc;
  {
    std::vector<std::pair<std::size_t, long>> shifts;
    const std::string clean = nulls_for_non_finite(text, shifts);
    try {
      doc = json::parse(clean);
    } catch (const json::parse_error& e) {
      std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
      long added = 0;
      for (const auto& [offset, total] : shifts)
        if (offset <= at) added = total;
      at = static_cast<std::size_t>(std::max(0L, static_cast<long>(at) - added));
      throw vh::InputError(vh::locate(file, text, at),
                           "not JSON (" + std::string(e.what()) + "); expected Google Benchmark JSON output");
    }
  }
  if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array())
    throw vh::InputError({file, 0, 0}, "expected a Google Benchmark JSON object with a \"benchmarks\" array");

  std::string binary = path.stem().string();
  RunContext ctx;
  if (doc.contains("context") && doc["context"].is_object()) {
    const json& c = doc["context"];
    if (c.contains("executable") && c["executable"].is_string())
      binary = fs::path(c["executable"].get<std::string>()).filename().string();
    if (c.contains("date") && c["date"].is_string()) ctx.date = c["date"].get<std::string>().substr(0, 10);
    if (c.contains("load_avg") && c["load_avg"].is_array() && !c["load_avg"].empty() &&
        c["load_avg"][0].is_number())
      ctx.load_1min = c["load_avg"][0].get<double>();
    if (c.contains("mhz_per_cpu") && c["mhz_per_cpu"].is_number()) ctx.mhz = c["mhz_per_cpu"].get<double>();
  }
  input.contexts.push_back(ctx);

  std::vector<Benchmark> mine;
  const json& runs = doc["benchmarks"];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = file + ": benchmarks[" + std::to_string(i) + "]";
    try {
      add_run(runs[i], binary, file, where, input, mine);
    } catch (const json::exception& e) {
      // A field of the wrong type ("run_type": 3).
      throw vh::InputError({where, 0, 0}, std::string(e.what()) + "; expected Google Benchmark's field types");
    }
  }
  for (Benchmark& b : mine) input.benchmarks.push_back(std::move(b));
}

// ---------------------------------------------------------------- formatting

std::string with_commas(long long n) {
  const std::string digits = std::to_string(n < 0 ? -n : n);
  std::string out = n < 0 ? "-" : "";
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// Three significant figures, thousands separated by commas, millions as "M"
// and below 0.001 in powers of ten (e.g. 2.25e-6 / 0.243 / 33.6 / 201,000 / 11.4 M).
std::string fmt(double x) {
  if (!std::isfinite(x)) return "—";
  if (x == 0.0) return "0";
  const double step = std::pow(10.0, std::floor(std::log10(std::fabs(x))) - 2.0);
  const double r = std::round(std::fabs(x) / step) * step;  // |x| to three figures
  const std::string sign = x < 0 ? "-" : "";
  if (r >= 1e6) return sign + fmt(r / 1e6) + " M";
  if (r < 1e-3) {
    const int e = static_cast<int>(std::floor(std::log10(r) + 1e-9));
    return sign + fmt(r / std::pow(10.0, e)) + "e" + std::to_string(e);
  }
  if (r >= 1000.0) return sign + with_commas(std::llround(r));
  const int decimals = std::max(0, 2 - static_cast<int>(std::floor(std::log10(r) + 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, r);
  return sign + buf;
}

// A number as written, not rounded: shortest form, thousands separated
// (50,000 / 1.5 / 300 / 2,096).
std::string fmt_threshold(double x) {
  if (std::fabs(x) >= 1000.0 && x == std::round(x)) return with_commas(std::llround(x));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string fmt_cv(double cv) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * cv);
  return buf;
}

std::string spread(const Stats& s, const std::string& unit) {
  return fmt(s.min) + "–" + fmt(s.max) + unit + ", CV " + fmt_cv(s.cv);
}

std::string md_cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

const char* unit_symbol(const std::string& unit) {
  if (unit == "us") return "µs";
  return unit == "ns" ? "ns" : unit == "ms" ? "ms" : "s";
}

std::string counter_title(const std::string& key) {
  if (key == "items_per_second") return "items/s";
  if (key == "bytes_per_second") return "bytes/s";
  return key;
}

// ---------------------------------------------------------------- targets

// How a figure is read from one repetition of a benchmark.
enum class Source {
  CpuTime,         // CPU time per iteration, in `unit` (scale: seconds -> unit)
  Counter,         // counter value times scale
  InverseCounter,  // scale / counter value (a rate turned into a cost)
};

enum class Cmp { None, AtLeast, AtMost };

// Which repetition statistic the target is judged on.
enum class Judge { Median, Max };

struct Target {
  const char* figure;
  const char* binary;
  const char* pattern;  // regular expression, whole benchmark name (options such as /iterations:1 may follow)
  Source source;
  const char* counter;  // for Counter / InverseCounter
  double scale;
  const char* unit;     // appended to the figures, e.g. " µs"
  Cmp cmp;
  double threshold;     // in the displayed unit
  const char* baseline = nullptr;  // if set: figure = this benchmark's / baseline's (same binary), a ratio
  Judge judge = Judge::Median;
};

// The project's targets (docs/DESIGN.md and the issues), and the figures
// worth reading beside them. A pattern matching several benchmarks gives one
// row each; one matching none gives a "not measured" row.
const Target kTargets[] = {
    {"parse throughput, default scene, one core", "bench_parser", "BM_Parse", Source::Counter,
     "items_per_second", 1.0, " instructions/s", Cmp::AtLeast, 50000.0},
    // Only the first repetition of a process opens WordNet; the others hit the
    // cache, so the target is judged on the slowest repetition.
    {"WordNet load (first use, judged on the slowest repetition)", "bench_parser", "BM_WordNetLoad",
     Source::Counter, "first_use_ms", 1.0, " ms", Cmp::AtMost, 300.0, nullptr, Judge::Max},
    {"arm motion evaluation, per arm per frame", "bench_motion", "BM_ArmEvaluate.*", Source::CpuTime, nullptr, 1e6,
     " µs", Cmp::AtMost, 2.0},
    {"full-body pose (2 arms, layers, limits, FK, capsules), per agent per frame", "bench_motion", "BM_AgentFrame",
     Source::CpuTime, nullptr, 1e6, " µs", Cmp::AtMost, 10.0},
    {"GazeNet + visibility, 200 agents, per agent-step", "bench_attention", "BM_Crowd", Source::Counter,
     "agent_step", 1e6, " µs", Cmp::None, 0.0},
    {"GazeNet + visibility, 200 agents, real-time factor", "bench_attention", "BM_Crowd", Source::Counter,
     "x_realtime", 1.0, "×", Cmp::AtLeast, 5.0},
    {"render 1000 × 400 vs bare Embree loop (ratio of CPU times)", "bench_world", "BM_Render", Source::CpuTime,
     nullptr, 1.0, "×", Cmp::AtMost, 1.5, "BM_BareEmbreeLoop"},
    {"spontaneous-looking view (render + conspicuity) vs bare Embree (ratio of CPU times)", "bench_attention",
     "BM_SpontaneousView", Source::CpuTime, nullptr, 1.0, "×", Cmp::AtMost, 1.5, "BM_BareEmbreeView"},
    {"whole simulation, default scene (2 agents), per agent-step", "bench_runtime", "BM_Tick_DefaultScene",
     Source::InverseCounter, "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 1 agent, per agent-step", "bench_runtime", "BM_Crowd/1", Source::InverseCounter,
     "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 1 agent, real-time factor", "bench_runtime", "BM_Crowd/1", Source::Counter, "x_real_time",
     1.0, "×", Cmp::None, 0.0},
    {"whole simulation, 10 agents, per agent-step", "bench_runtime", "BM_Crowd/10", Source::InverseCounter,
     "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 10 agents, real-time factor", "bench_runtime", "BM_Crowd/10", Source::Counter,
     "x_real_time", 1.0, "×", Cmp::None, 0.0},
    {"whole simulation, 100 agents, per agent-step", "bench_runtime", "BM_Crowd/100", Source::InverseCounter,
     "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 100 agents, real-time factor", "bench_runtime", "BM_Crowd/100", Source::Counter,
     "x_real_time", 1.0, "×", Cmp::None, 0.0},
    {"whole simulation, 500 agents, per agent-step", "bench_runtime", "BM_Crowd/500", Source::InverseCounter,
     "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 500 agents, real-time factor", "bench_runtime", "BM_Crowd/500", Source::Counter,
     "x_real_time", 1.0, "×", Cmp::AtLeast, 2.0},
    {"whole simulation, 1000 agents, per agent-step", "bench_runtime", "BM_Crowd/1000", Source::InverseCounter,
     "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 1000 agents, real-time factor", "bench_runtime", "BM_Crowd/1000", Source::Counter,
     "x_real_time", 1.0, "×", Cmp::AtLeast, 2.0},
    {"whole simulation, 2000 agents, per agent-step", "bench_runtime", "BM_Crowd/2000", Source::InverseCounter,
     "agent_steps/s", 1e6, " µs", Cmp::None, 0.0},
    {"whole simulation, 2000 agents, real-time factor", "bench_runtime", "BM_Crowd/2000", Source::Counter,
     "x_real_time", 1.0, "×", Cmp::None, 0.0},
    // The floor any crowd runtime pays (issue #13): DetourCrowd alone moving
    // the same agents on the same nav mesh; the whole tick as a ratio of it.
    {"bare DetourCrowd, 1000 agents, real-time factor", "bench_runtime", "BM_BareDetourCrowd/1000", Source::Counter,
     "x_real_time", 1.0, "×", Cmp::None, 0.0},
    {"whole simulation vs bare DetourCrowd, 100 agents (ratio of CPU times)", "bench_runtime", "BM_Crowd/100",
     Source::CpuTime, nullptr, 1.0, "×", Cmp::None, 0.0, "BM_BareDetourCrowd/100"},
    {"whole simulation vs bare DetourCrowd, 500 agents (ratio of CPU times)", "bench_runtime", "BM_Crowd/500",
     Source::CpuTime, nullptr, 1.0, "×", Cmp::None, 0.0, "BM_BareDetourCrowd/500"},
    {"whole simulation vs bare DetourCrowd, 1000 agents (ratio of CPU times)", "bench_runtime", "BM_Crowd/1000",
     Source::CpuTime, nullptr, 1.0, "×", Cmp::None, 0.0, "BM_BareDetourCrowd/1000"},
    {"whole simulation vs bare DetourCrowd, 2000 agents (ratio of CPU times)", "bench_runtime", "BM_Crowd/2000",
     Source::CpuTime, nullptr, 1.0, "×", Cmp::None, 0.0, "BM_BareDetourCrowd/2000"},
    {"instruction to first motion (parse, plan, first tick)", "bench_runtime", "BM_InstructionToFirstMotion",
     Source::CpuTime, nullptr, 1e3, " ms", Cmp::AtMost, 5.0},
    // Start-up (issue #13): whole processes, timed by the wall clock since
    // loading and page faults are what is measured; x_true divides by
    // /bin/true run between the same iterations.
    {"start-up floor: `/bin/true`, wall time per run", "bench_startup", "BM_True", Source::Counter, "wall_ms", 1.0,
     " ms", Cmp::None, 0.0},
    {"`vhuman --version`, wall time per run", "bench_startup", "BM_Version", Source::Counter, "wall_ms", 1.0, " ms",
     Cmp::AtMost, 30.0},
    {"`vhuman --version`, max RSS", "bench_startup", "BM_Version", Source::Counter, "max_rss_mb", 1.0, " MB",
     Cmp::AtMost, 30.0},
    {"`vhuman --version` vs `/bin/true` (ratio of wall times)", "bench_startup", "BM_Version", Source::Counter,
     "x_true", 1.0, "×", Cmp::None, 0.0},
    {"`vhuman parse 'walk to the door'`, wall time per run", "bench_startup", "BM_Parse", Source::Counter, "wall_ms",
     1.0, " ms", Cmp::AtMost, 30.0},
    {"`vhuman parse 'walk to the door'`, max RSS", "bench_startup", "BM_Parse", Source::Counter, "max_rss_mb", 1.0,
     " MB", Cmp::AtMost, 30.0},
    {"`vhuman parse 'walk to the door'` vs `/bin/true` (ratio of wall times)", "bench_startup", "BM_Parse",
     Source::Counter, "x_true", 1.0, "×", Cmp::None, 0.0},
    {"`vhuman test` of a 10 s story (bench/startup.story), wall time per run", "bench_startup", "BM_Test",
     Source::Counter, "wall_ms", 1.0, " ms", Cmp::AtMost, 150.0},
    {"`vhuman test` of a 10 s story, max RSS", "bench_startup", "BM_Test", Source::Counter, "max_rss_mb", 1.0, " MB",
     Cmp::None, 0.0},
    {"`vhuman test` of a 10 s story vs `/bin/true` (ratio of wall times)", "bench_startup", "BM_Test",
     Source::Counter, "x_true", 1.0, "×", Cmp::None, 0.0},
};

// The figure's value in each repetition; empty when the benchmark lacks it.
std::vector<double> values_of(const Benchmark& b, Source source, const char* counter, double scale) {
  std::vector<double> out;
  if (source == Source::CpuTime) {
    for (double t : b.cpu_s) out.push_back(t * scale);
    return out;
  }
  const std::vector<double>* c = b.counter(counter);
  if (c == nullptr) return out;
  for (double x : *c) {
    if (source == Source::Counter)
      out.push_back(x * scale);
    else if (x > 0.0)
      out.push_back(scale / x);
  }
  return out;
}

struct SummaryRow {
  std::string figure;
  std::string benchmark;  // "bench_x BM_y", or the pattern when not measured
  std::optional<Stats> stats;
  std::string median_text;
  std::string unit;  // of the spread's min and max
  std::string target_text;
  std::string met;  // "yes", "**no**", "—" (no target) or "not measured"
};

std::string target_text(const Target& t) {
  if (t.cmp == Cmp::None) return "—";
  return std::string(t.cmp == Cmp::AtLeast ? "≥ " : "≤ ") + fmt_threshold(t.threshold) + t.unit;
}

// Google Benchmark appends the options a benchmark was registered with to its
// name ("BM_WordNetLoad/iterations:1", "BM_X/real_time").
constexpr const char* kOptionSuffix =
    "(/(iterations|repeats|min_time|min_warmup_time|real_time|manual_time|threads)(:[^/]*)?)*";

// A ratio of two benchmarks' figures: the ratio of their medians, with the
// spread of the ratios of repetitions run in the same order (repetition i of each).
Stats ratio_stats(const std::vector<double>& num, const std::vector<double>& den) {
  std::vector<double> r;
  for (std::size_t i = 0; i < std::min(num.size(), den.size()); ++i) r.push_back(num[i] / den[i]);
  Stats s = stats_of(r);
  s.median = stats_of(num).median / stats_of(den).median;
  return s;
}

std::string median_in_own_unit(const Benchmark& b) {
  return fmt(stats_of(b.cpu_s).median / unit_seconds(b.time_unit, b.file)) + " " + unit_symbol(b.time_unit);
}

// The row of target `t` for benchmark `b`, which matched its pattern.
SummaryRow figure_row(const Target& t, const Benchmark& b, const Input& input) {
  SummaryRow row;
  row.figure = t.figure;
  row.benchmark = b.binary + " " + b.name;
  row.target_text = target_text(t);
  row.unit = t.unit;
  std::vector<double> v = values_of(b, t.source, t.counter, t.scale);
  if (t.baseline != nullptr) {
    row.benchmark += " / " + std::string(t.baseline);
    const Benchmark* base = input.find(t.binary, t.baseline);
    const std::vector<double> w = base ? values_of(*base, t.source, t.counter, t.scale) : std::vector<double>{};
    if (!v.empty() && !w.empty()) {
      row.stats = ratio_stats(v, w);
      row.unit = "×";
      row.median_text = fmt(row.stats->median) + "× (" + median_in_own_unit(b) + " / " + median_in_own_unit(*base) + ")";
    }
  } else if (!v.empty()) {
    row.stats = stats_of(v);
    row.median_text = fmt(row.stats->median) + t.unit;
    if (t.judge == Judge::Max)
      row.median_text = fmt(row.stats->max) + t.unit + " slowest (median " + row.median_text + ")";
  }
  if (!row.stats) {
    row.median_text = b.error.empty() ? "not measured" : "failed: " + b.error;
    row.met = "not measured";
    return row;
  }
  const double judged = t.judge == Judge::Max ? row.stats->max : row.stats->median;
  if (t.cmp == Cmp::None)
    row.met = "—";
  else if (t.cmp == Cmp::AtLeast ? judged >= t.threshold : judged <= t.threshold)
    row.met = "yes";
  else
    row.met = "**no**";
  return row;
}

std::vector<SummaryRow> summary_rows(const Input& input) {
  std::vector<SummaryRow> rows;
  for (const Target& t : kTargets) {
    const std::regex re(std::string(t.pattern) + kOptionSuffix);
    bool any = false;
    for (const Benchmark& b : input.benchmarks) {
      if (b.binary != t.binary || !std::regex_match(b.name, re)) continue;
      rows.push_back(figure_row(t, b, input));
      any = true;
    }
    if (!any) {
      SummaryRow row;
      row.figure = t.figure;
      row.benchmark = std::string(t.binary) + " " + t.pattern + (t.baseline ? " / " + std::string(t.baseline) : "");
      row.median_text = "not measured";
      row.target_text = target_text(t);
      row.met = "not measured";
      rows.push_back(row);
    }
  }
  return rows;
}

// ---------------------------------------------------------------- machine

struct Machine {
  std::string cpu = "unknown CPU";
  int logical_cpus = 0;
};

Machine read_cpuinfo(const fs::path& path) {
  Machine m;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    if (key == "processor") ++m.logical_cpus;
    if (key == "model name" && m.cpu == "unknown CPU") m.cpu = value;
  }
  return m;
}

std::string machine_line(const Input& input, const Machine& m) {
  std::string dates;
  double load_lo = 1e300, load_hi = -1.0;
  std::vector<std::string> seen;
  for (const RunContext& c : input.contexts) {
    if (!c.date.empty() && std::find(seen.begin(), seen.end(), c.date) == seen.end()) seen.push_back(c.date);
    if (c.load_1min >= 0.0) {
      load_lo = std::min(load_lo, c.load_1min);
      load_hi = std::max(load_hi, c.load_1min);
    }
  }
  std::sort(seen.begin(), seen.end());
  for (const std::string& d : seen) dates += (dates.empty() ? "" : ", ") + d;
  std::string out = "Machine: " + m.cpu;
  if (m.logical_cpus > 0) out += ", " + std::to_string(m.logical_cpus) + " logical CPUs";
  if (!input.contexts.empty() && input.contexts.front().mhz > 0.0)
    out += " at " + fmt_threshold(std::round(input.contexts.front().mhz)) + " MHz";
  out += "; compiler " + std::string(VH_COMPILER) + ", " + VH_BUILD_TYPE + " build";
  out += ". Measured " + (dates.empty() ? std::string("on an unknown date") : dates);
  if (load_hi >= 0.0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "; 1-minute load average %.2f–%.2f as each binary started", load_lo, load_hi);
    out += buf;
  }
  return out + ".";
}

// ---------------------------------------------------------------- plot

struct CrowdPoint {
  int agents = 0;
  Stats cost;      // µs CPU per agent-step
  Stats realtime;  // simulated s per CPU s
};

std::vector<CrowdPoint> crowd_points(const Input& input) {
  std::vector<CrowdPoint> pts;
  const std::regex re(std::string("BM_Crowd/([0-9]+)") + kOptionSuffix);
  for (const Benchmark& b : input.benchmarks) {
    std::smatch m;
    if (b.binary != "bench_runtime" || !std::regex_match(b.name, m, re)) continue;
    std::vector<double> cost = values_of(b, Source::InverseCounter, "agent_steps/s", 1e6);
    std::vector<double> rt = values_of(b, Source::Counter, "x_real_time", 1.0);
    if (cost.empty() || rt.empty()) continue;
    pts.push_back({std::stoi(m[1].str()), stats_of(cost), stats_of(rt)});
  }
  std::sort(pts.begin(), pts.end(), [](const CrowdPoint& a, const CrowdPoint& b) { return a.agents < b.agents; });
  return pts;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

// Whole decades covering [lo, hi] (both > 0), at least one decade.
std::pair<int, int> decades(double lo, double hi) {
  int a = static_cast<int>(std::floor(std::log10(lo)));
  int b = static_cast<int>(std::ceil(std::log10(hi)));
  if (b <= a) b = a + 1;
  return {a, b};
}

// 10^e as written on an axis: 0.01, 0.1, 1, 10, 100, 1,000; 1e7 beyond.
std::string decade_label(int e) {
  if (e >= 0 && e <= 6) return fmt_threshold(std::pow(10.0, e));
  if (e < 0 && e >= -3) return "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + "1";
  return "1e" + std::to_string(e);
}

constexpr double kRealTimeTarget = 2.0;  // × real time at 500 and 1000 agents (kTargets)

std::string crowd_svg(const std::vector<CrowdPoint>& pts) {
  const double w = 760, h = 460, left = 90, right = 670, top = 70, bottom = 390;
  double cost_lo = 1.0, cost_hi = 1000.0, rt_lo = 1.0, rt_hi = 100.0;
  if (!pts.empty()) {
    cost_lo = rt_lo = 1e300;
    cost_hi = rt_hi = 0.0;
    for (const CrowdPoint& p : pts) {
      cost_lo = std::min(cost_lo, p.cost.min);
      cost_hi = std::max(cost_hi, p.cost.max);
      rt_lo = std::min(rt_lo, p.realtime.min);
      rt_hi = std::max(rt_hi, p.realtime.max);
    }
  }
  rt_lo = std::min(rt_lo, kRealTimeTarget);
  rt_hi = std::max(rt_hi, kRealTimeTarget);
  const auto [c0, c1] = decades(cost_lo, cost_hi);
  const auto [r0, r1] = decades(rt_lo, rt_hi);
  // 1 to 10,000 agents: four decades.
  auto x_of = [&](double agents) { return left + (right - left) * std::log10(agents) / 4.0; };
  auto yc = [&](double v) { return bottom - (bottom - top) * (std::log10(v) - c0) / (c1 - c0); };
  auto yr = [&](double v) { return bottom - (bottom - top) * (std::log10(v) - r0) / (r1 - r0); };

  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w) << "\" height=\"" << num(h)
    << "\" viewBox=\"0 0 " << num(w) << " " << num(h) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(w) << "\" height=\"" << num(h) << "\" fill=\"white\"/>\n"
    << "<text x=\"" << num(w / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
    << "Whole simulation, bench_runtime BM_Crowd/N: median of the repetitions, bars min–max</text>\n";
  // Legend.
  s << "<circle cx=\"" << num(left + 10) << "\" cy=\"46\" r=\"4\" fill=\"#1f77b4\"/>"
    << "<text x=\"" << num(left + 20) << "\" y=\"50\" fill=\"#1f77b4\">µs CPU per agent-step (left)</text>\n"
    << "<rect x=\"" << num(left + 236) << "\" y=\"42\" width=\"8\" height=\"8\" fill=\"#d62728\"/>"
    << "<text x=\"" << num(left + 250) << "\" y=\"50\" fill=\"#d62728\">× real time (right)</text>\n"
    << "<line x1=\"" << num(left + 396) << "\" y1=\"46\" x2=\"" << num(left + 420)
    << "\" y2=\"46\" stroke=\"#d62728\" stroke-dasharray=\"5,3\"/>"
    << "<text x=\"" << num(left + 426) << "\" y=\"50\" fill=\"#d62728\">target: ≥ 2× at 500 and 1000</text>\n";
  // Frame and grid.
  s << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(right - left) << "\" height=\""
    << num(bottom - top) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int e = 0; e <= 4; ++e) {
    const double x = x_of(std::pow(10.0, e));
    s << "<line x1=\"" << num(x) << "\" y1=\"" << num(top) << "\" x2=\"" << num(x) << "\" y2=\"" << num(bottom)
      << "\" stroke=\"#dddddd\"/>"
      << "<text x=\"" << num(x) << "\" y=\"" << num(bottom + 18) << "\" text-anchor=\"middle\">" << decade_label(e)
      << "</text>\n";
  }
  for (int e = c0; e <= c1; ++e) {
    const double y = yc(std::pow(10.0, e));
    s << "<line x1=\"" << num(left) << "\" y1=\"" << num(y) << "\" x2=\"" << num(right) << "\" y2=\"" << num(y)
      << "\" stroke=\"#dddddd\"/>"
      << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\" fill=\"#1f77b4\">"
      << decade_label(e) << "</text>\n";
  }
  for (int e = r0; e <= r1; ++e) {
    const double y = yr(std::pow(10.0, e));
    s << "<text x=\"" << num(right + 6) << "\" y=\"" << num(y + 4) << "\" fill=\"#d62728\">" << decade_label(e)
      << "×</text>\n";
  }
  s << "<text x=\"" << num((left + right) / 2) << "\" y=\"" << num(bottom + 40)
    << "\" text-anchor=\"middle\">agents (log scale)</text>\n"
    << "<text transform=\"translate(" << num(left - 58) << " " << num((top + bottom) / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" fill=\"#1f77b4\">µs CPU per agent-step (log scale)</text>\n"
    << "<text transform=\"translate(" << num(right + 62) << " " << num((top + bottom) / 2)
    << ") rotate(90)\" text-anchor=\"middle\" fill=\"#d62728\">× real time, simulated s per CPU s (log scale)</text>\n";
  // Target line.
  s << "<line class=\"target\" x1=\"" << num(left) << "\" y1=\"" << num(yr(kRealTimeTarget)) << "\" x2=\""
    << num(right) << "\" y2=\"" << num(yr(kRealTimeTarget)) << "\" stroke=\"#d62728\" stroke-dasharray=\"5,3\"/>\n";
  s << "<text x=\"" << num((left + right) / 2) << "\" y=\"" << num(yr(kRealTimeTarget) + 14)
    << "\" text-anchor=\"middle\" fill=\"#d62728\">2× real time</text>\n";
  if (pts.empty()) {
    s << "<text x=\"" << num((left + right) / 2) << "\" y=\"" << num((top + bottom) / 2)
      << "\" text-anchor=\"middle\" font-size=\"16\">not measured</text>\n";
  }
  // Series: lines, error bars, points and their labels.
  for (int series = 0; series < 2; ++series) {
    const char* colour = series == 0 ? "#1f77b4" : "#d62728";
    auto y_of = [&](double v) { return series == 0 ? yc(v) : yr(v); };
    if (pts.size() > 1) {
      s << "<polyline fill=\"none\" stroke=\"" << colour << "\" points=\"";
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Stats& st = series == 0 ? pts[i].cost : pts[i].realtime;
        s << (i ? " " : "") << num(x_of(pts[i].agents)) << "," << num(y_of(st.median));
      }
      s << "\"/>\n";
    }
    for (const CrowdPoint& p : pts) {
      const Stats& st = series == 0 ? p.cost : p.realtime;
      const double x = x_of(p.agents), y = y_of(st.median);
      s << "<line x1=\"" << num(x) << "\" y1=\"" << num(y_of(st.min)) << "\" x2=\"" << num(x) << "\" y2=\""
        << num(y_of(st.max)) << "\" stroke=\"" << colour << "\"/>\n";
      const std::string value = series == 0 ? fmt(st.median) + " µs" : fmt(st.median) + "×";
      if (series == 0)
        s << "<circle class=\"point cost\" data-agents=\"" << p.agents << "\" cx=\"" << num(x) << "\" cy=\""
          << num(y) << "\" r=\"4\" fill=\"" << colour << "\"><title>" << p.agents
          << (p.agents == 1 ? " agent: " : " agents: ") << value
          << " per agent-step</title></circle>\n";
      else
        s << "<rect class=\"point realtime\" data-agents=\"" << p.agents << "\" x=\"" << num(x - 4) << "\" y=\""
          << num(y - 4) << "\" width=\"8\" height=\"8\" fill=\"" << colour << "\"><title>" << p.agents
          << (p.agents == 1 ? " agent: " : " agents: ") << value << " real time</title></rect>\n";
      // Labels go right of a point (left near the right edge); of the two
      // points at one crowd size, the upper one's label above it, the lower one's below.
      const bool near_edge = x > right - 60;
      const bool upper = series == 0 ? y <= yr(p.realtime.median) : y < yc(p.cost.median);
      s << "<text x=\"" << num(near_edge ? x - 7 : x + 7) << "\" y=\"" << num(upper ? y - 7 : y + 15)
        << "\"" << (near_edge ? " text-anchor=\"end\"" : "") << " fill=\"" << colour << "\">" << xml_escape(value)
        << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

// ---------------------------------------------------------------- document

std::string generated_section(const Input& input, const Machine& m, const std::string& image_ref,
                              const std::vector<std::string>& files, const std::string& revision) {
  std::ostringstream s;
  s << kBegin << "\n"
    << "<!-- Generated by vh_bench_report from ./scripts/bench; edits here are overwritten. -->\n\n"
    << machine_line(input, m) << (revision.empty() ? "" : " Source: " + revision + ".") << "\n\n"
    << "Each figure is the median over the repetitions of its benchmark (CPU time, not wall-clock, except "
    << "the start-up figures of `bench_startup`, which time whole processes by the wall clock); "
    << "the spread is the min–max over the repetitions and the coefficient of variation (CV, sample "
    << "standard deviation / mean). Ratios are the ratio of the two medians from the same run, with "
    << "the spread of the per-repetition ratios. \"met\" compares the median with the target (the "
    << "slowest repetition where the figure says so) and is computed, not typed.\n\n"
    << "Inputs:";
  for (const std::string& f : files) s << " `" << f << "`";
  s << "\n\n## Summary against the targets\n\n"
    << "| figure | benchmark | median | spread (min–max, CV) | target | met |\n"
    << "|---|---|---|---|---|---|\n";
  for (const SummaryRow& r : summary_rows(input)) {
    std::string unit_spread = "—";
    if (r.stats) {
      unit_spread = spread(*r.stats, r.unit) + (r.stats->n < 2 ? " (1 repetition)" : "");
    }
    s << "| " << md_cell(r.figure) << " | `" << md_cell(r.benchmark) << "` | " << md_cell(r.median_text) << " | "
      << unit_spread << " | " << r.target_text << " | " << r.met << " |\n";
  }
  s << "\n![Whole-simulation cost per agent-step and real-time factor against the number of agents]("
    << image_ref << ")\n\n"
    << "## Every benchmark\n\n"
    << "| binary | benchmark | reps | CPU time median | CPU min–max | CPU CV | counters: median (min–max, CV) |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const Benchmark& b : input.benchmarks) {
    s << "| " << b.binary << " | `" << md_cell(b.name) << "`";
    if (!b.label.empty()) s << " (" << md_cell(b.label) << ")";
    if (b.cpu_s.empty()) {
      s << " | 0 | " << (b.error.empty() ? "not measured" : "failed: " + md_cell(b.error)) << " | — | — | — |\n";
      continue;
    }
    const double unit = unit_seconds(b.time_unit, b.file);
    std::vector<double> cpu;
    for (double t : b.cpu_s) cpu.push_back(t / unit);
    const Stats st = stats_of(cpu);
    const std::string u = std::string(" ") + unit_symbol(b.time_unit);
    s << " | " << st.n << " | " << fmt(st.median) << u << " | " << fmt(st.min) << "–" << fmt(st.max) << u << " | "
      << fmt_cv(st.cv) << " | ";
    bool first = true;
    for (const auto& [key, v] : b.counters) {
      const Stats c = stats_of(v);
      s << (first ? "" : "; ") << md_cell(counter_title(key)) << " " << fmt(c.median) << " (" << fmt(c.min) << "–"
        << fmt(c.max) << ", CV " << fmt_cv(c.cv) << ")";
      first = false;
    }
    if (first) s << "—";
    s << " |\n";
  }
  s << "\n" << kEnd;
  return s.str();
}

// Replaces the text between the markers (markers included) with `section`, or
// appends the section when the document has no markers.
std::string splice(const std::string& doc, const std::string& file, const std::string& section) {
  const std::size_t b = doc.find(kBegin);
  const std::size_t e = doc.find(kEnd);
  if (b == std::string::npos && e == std::string::npos) {
    std::string out = doc;
    if (!out.empty() && out.back() != '\n') out += '\n';
    if (!out.empty()) out += '\n';
    return out + section + "\n";
  }
  if (b == std::string::npos)
    throw vh::InputError(vh::locate(file, doc, e), std::string("found ") + kEnd + " but no " + kBegin + " before it");
  if (e == std::string::npos || e < b)
    throw vh::InputError(vh::locate(file, doc, b), std::string("expected ") + kEnd + " after " + kBegin);
  if (doc.find(kBegin, b + 1) != std::string::npos)
    throw vh::InputError(vh::locate(file, doc, doc.find(kBegin, b + 1)), "expected one generated section, found a second begin marker");
  return doc.substr(0, b) + section + doc.substr(e + std::string(kEnd).size());
}

// Writes through a temporary file so a failed run leaves the old file whole.
void write_file(const fs::path& p, const std::string& text) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw vh::InputError({p.string(), 0, 0}, "cannot write the file");
  }
  fs::rename(tmp, p);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Summarises Google Benchmark JSON files into the generated section of docs/performance.md "
               "(between " + std::string(kBegin) + " and " + kEnd + ") and the crowd-scaling SVG."};
  std::vector<std::string> inputs;
  std::string doc_path, svg_path, cpuinfo = "/proc/cpuinfo";
  app.add_option("json", inputs, "Google Benchmark JSON files (--benchmark_out_format=json)")->required();
  app.add_option("--doc", doc_path, "Markdown file whose generated section is rewritten")->required();
  app.add_option("--svg", svg_path, "crowd-scaling plot to write (SVG)")->required();
  app.add_option("--cpuinfo", cpuinfo, "where the CPU model is read from");
  std::string revision;
  app.add_option("--revision", revision, "the source revision measured, e.g. a git commit");
  CLI11_PARSE(app, argc, argv);
  try {
    Input input;
    std::vector<std::string> names;
    for (const std::string& f : inputs) {
      load_file(f, input);
      names.push_back(fs::path(f).filename().string());
    }
    const std::string doc = read_text(doc_path);
    const fs::path doc_dir = fs::absolute(doc_path).parent_path();
    const std::string image_ref = fs::absolute(svg_path).lexically_relative(doc_dir).generic_string();
    const std::string section = generated_section(input, read_cpuinfo(cpuinfo), image_ref, names, revision);
    const std::string out = splice(doc, doc_path, section);
    write_file(svg_path, crowd_svg(crowd_points(input)));
    write_file(doc_path, out);
    std::cout << "vh_bench_report: " << input.benchmarks.size() << " benchmarks from " << inputs.size()
              << " files; wrote " << doc_path << " and " << svg_path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "vh_bench_report: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
