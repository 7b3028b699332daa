// vh_bench_report on committed Google Benchmark JSON fixtures (data/): the
// statistics it prints, the targets it judges, the text outside the markers it
// must leave alone, and the SVG plot it writes.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

const fs::path kData = VH_FIXTURES;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// A fresh folder per test, since CTest runs the tests in parallel.
fs::path work_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::path(VH_WORK_DIR) / info->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct ToolRun {
  int status = -1;
  std::string err;
};

// Runs the tool on `jsons` (fixture names, or absolute paths) with doc and svg in `dir`.
ToolRun report(const fs::path& dir, const std::vector<std::string>& jsons, const std::string& doc = "doc.md") {
  std::string cmd = std::string("\"") + VH_BENCH_REPORT + "\" --cpuinfo \"" + (kData / "cpuinfo").string() +
                    "\" --doc \"" + (dir / doc).string() + "\" --svg \"" + (dir / "perf" / "crowd.svg").string() +
                    "\"";
  cmd += " --revision abc1234";
  for (const std::string& j : jsons) cmd += " \"" + (fs::path(j).is_absolute() ? fs::path(j) : kData / j).string() + "\"";
  cmd += " >/dev/null 2>\"" + (dir / "stderr.txt").string() + "\"";
  ToolRun r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = read(dir / "stderr.txt");
  return r;
}

const std::vector<std::string> kAll = {"bench_parser.json", "bench_world.json", "bench_runtime.json"};

// The summary row whose figure cell starts with `figure` (first match).
std::string row(const std::string& doc, const std::string& figure) {
  std::istringstream in(doc);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("| " + figure + " |", 0) == 0) return line;
  return "";
}

// --- a minimal XML well-formedness check: every tag closes in order, every
// attribute is quoted, every entity is one of XML's five.
bool well_formed(const std::string& x, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = 0;
  if (x.rfind("<?xml", 0) == 0) i = x.find("?>") + 2;
  while (i < x.size()) {
    if (x[i] == '&') {
      static const std::regex entity("^&(amp|lt|gt|quot|apos);");
      if (!std::regex_search(x.substr(i, 8), entity)) {
        why = "bad entity at " + std::to_string(i);
        return false;
      }
    }
    if (x[i] != '<') {
      ++i;
      continue;
    }
    const std::size_t end = x.find('>', i);
    if (end == std::string::npos) {
      why = "unclosed tag at " + std::to_string(i);
      return false;
    }
    std::string tag = x.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) {
        why = "</" + tag.substr(1) + "> does not close <" + (open.empty() ? "" : open.back()) + ">";
        return false;
      }
      open.pop_back();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    if (self_closing) tag.pop_back();
    static const std::regex element(R"(^[A-Za-z][\w:-]*(\s+[\w:-]+="[^"<]*")*\s*$)");
    if (!std::regex_match(tag, element)) {
      why = "malformed tag <" + tag + ">";
      return false;
    }
    if (!self_closing) open.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
  }
  if (!open.empty()) why = "<" + open.back() + "> never closed";
  return open.empty();
}

// cy (circles) or y + 4 (squares) of the plotted point of `cls` for `agents`.
double point_y(const std::string& svg, const std::string& cls, int agents) {
  const std::regex re("class=\"point " + cls + "\" data-agents=\"" + std::to_string(agents) +
                      "\" (cx|x)=\"[0-9.]+\" (cy|y)=\"([0-9.]+)\"");
  std::smatch m;
  if (!std::regex_search(svg, m, re)) return -1.0;
  return std::stod(m[3].str()) + (cls == "realtime" ? 4.0 : 0.0);
}

// ---------------------------------------------------------------- bad input first

TEST(BenchReport, MalformedJsonIsAnErrorNamingLineAndColumnAndLeavesTheDocAlone) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  const ToolRun r = report(d, {"bench_parser.json", "bad.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("bad\\.json:3:[0-9]+: error: "))) << r.err;
  EXPECT_EQ(read(d / "doc.md"), read(kData / "doc.md"));
  EXPECT_FALSE(fs::exists(d / "perf" / "crowd.svg"));
}

TEST(BenchReport, FieldOfTheWrongTypeIsAnErrorNamingTheRun) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  write(d / "typed.json", R"({"benchmarks": [{"name": "BM_A", "run_type": "iteration", "cpu_time": 1,
                              "time_unit": "ns"}, {"name": "BM_A", "run_type": 7}]})");
  const ToolRun r = report(d, {(d / "typed.json").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("typed.json: benchmarks[1]: error: "), std::string::npos) << r.err;
  EXPECT_EQ(read(d / "doc.md"), read(kData / "doc.md"));
}

TEST(BenchReport, ErrorColumnAfterANaNIsTheOriginalFilesColumn) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  write(d / "nan.json", "{\"a\": NaN, \"b\": }");
  const ToolRun r = report(d, {(d / "nan.json").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nan.json:1:17: error: "), std::string::npos) << r.err;
}

// Google Benchmark writes the CV of a counter that is 0 in every repetition as
// a bare NaN: not JSON, but its output all the same.
TEST(BenchReport, NonFiniteCountersAreAbsentValuesNotErrors) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  write(d / "bench_nan.json", R"({"context": {"executable": "bench_nan"}, "benchmarks": [
    {"name": "BM_A", "run_name": "BM_A", "run_type": "iteration", "cpu_time": 2, "time_unit": "us", "c": 4, "d": NaN,
     "e": 2.25e-6},
    {"name": "BM_A", "run_name": "BM_A", "run_type": "iteration", "cpu_time": 4, "time_unit": "us", "c": -Infinity,
     "d": 0, "e": 2.25e-6},
    {"name": "BM_A_cv", "run_name": "BM_A", "run_type": "aggregate", "cpu_time": 0.5, "time_unit": "us",
     "c": NaN, "d": Infinity, "note": "NaN in a string stays"}]})");
  ASSERT_EQ(report(d, {(d / "bench_nan.json").string()}).status, 0);
  // Counters in the order first seen with a value: d's first value is a NaN.
  const std::string doc = read(d / "doc.md");
  EXPECT_NE(doc.find("| bench_nan | `BM_A` | 2 | 3.00 µs | 2.00–4.00 µs | 47.1 % | c 4.00 (4.00–4.00, CV 0.0 %); "
                     "e 2.25e-6 (2.25e-6–2.25e-6, CV 0.0 %); d 0 (0–0, CV 0.0 %) |"),
            std::string::npos)
      << doc;
}

TEST(BenchReport, EndMarkerBeforeBeginIsAnError) {
  const fs::path d = work_dir();
  const std::string doc = "intro\n<!-- bench:table:end -->\nmiddle\n<!-- bench:table:begin -->\n";
  write(d / "doc.md", doc);
  const ToolRun r = report(d, kAll);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("doc.md:4:1: error: expected <!-- bench:table:end --> after"), std::string::npos) << r.err;
  EXPECT_EQ(read(d / "doc.md"), doc);
}

TEST(BenchReport, DuplicateBenchmarkAcrossFilesIsAnError) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  const ToolRun r = report(d, {"bench_parser.json", "bench_parser.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("BM_Parse of bench_parser is also in"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------- statistics and targets

TEST(BenchReport, MedianSpreadAndCvComeFromTheRepetitionsNotTheAggregates) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  const std::string doc = read(d / "doc.md");
  // Rates 60,000 62,000 58,000 100,000 61,000: median 61,000; sample CV
  // 17,838 / 68,200 = 26.2 %. The fixture's aggregate rows say 1.0 and 50 %.
  EXPECT_EQ(row(doc, "parse throughput, default scene, one core"),
            "| parse throughput, default scene, one core | `bench_parser BM_Parse` | 61,000 instructions/s | "
            "58,000–100,000 instructions/s, CV 26.2 % | ≥ 50,000 instructions/s | yes |");
  // The full table counts the 5 repetitions, not the aggregates.
  EXPECT_NE(doc.find("| bench_parser | `BM_Parse` | 5 | "), std::string::npos);
  EXPECT_NE(doc.find("items/s 61,000 (58,000–100,000, CV 26.2 %)"), std::string::npos);
  // Render's pixel rates 13, 12 and 10 million a second: millions as "M".
  EXPECT_NE(doc.find("items/s 12.0 M (10.0 M–13.0 M, CV 13.1 %)"), std::string::npos);
}

TEST(BenchReport, MetIsComputedAgainstEachTarget) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  const std::string doc = read(d / "doc.md");
  // 500 agents: real-time factors 1.4, 1.5, 1.6, target >= 2.
  EXPECT_EQ(row(doc, "whole simulation, 500 agents, real-time factor"),
            "| whole simulation, 500 agents, real-time factor | `bench_runtime BM_Crowd/500` | 1.50× | "
            "1.40–1.60×, CV 6.7 % | ≥ 2× | **no** |");
  // 700, 800, 900 µs against < 5 ms.
  EXPECT_EQ(row(doc, "instruction to first motion (parse, plan, first tick)"),
            "| instruction to first motion (parse, plan, first tick) | `bench_runtime BM_InstructionToFirstMotion` | "
            "0.800 ms | 0.700–0.900 ms, CV 12.5 % | ≤ 5 ms | yes |");
  // A rate turned into a cost: 1e6 / agent_steps/s.
  EXPECT_NE(row(doc, "whole simulation, 100 agents, per agent-step").find("| 150 µs |"), std::string::npos);
  // WordNet is judged on its slowest repetition (320 ms), though the median (0.06 ms) is far below 300 ms.
  const std::string wordnet = row(doc, "WordNet load (first use, judged on the slowest repetition)");
  EXPECT_NE(wordnet.find("320 ms slowest (median 0.0600 ms)"), std::string::npos) << wordnet;
  EXPECT_EQ(wordnet.substr(wordnet.size() - 10), "| **no** |");
}

TEST(BenchReport, RatioIsTheRatioOfMediansWithPerRepetitionSpread) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  // Render 30, 33, 39 ms; bare loop 40, 44, 42 ms: 33 / 42 = 0.786; per
  // repetition 0.75, 0.75, 0.929 (sample CV 0.103 / 0.810 = 12.7 %).
  EXPECT_EQ(row(read(d / "doc.md"), "render 1000 × 400 vs bare Embree loop (ratio of CPU times)"),
            "| render 1000 × 400 vs bare Embree loop (ratio of CPU times) | `bench_world BM_Render / "
            "BM_BareEmbreeLoop` | 0.786× (33.0 ms / 42.0 ms) | 0.750–0.929×, CV 12.7 % | ≤ 1.5× | yes |");
}

TEST(BenchReport, MissingOrFailedBenchmarksAreNotMeasured) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  const std::string doc = read(d / "doc.md");
  EXPECT_EQ(row(doc, "whole simulation, 1000 agents, per agent-step"),
            "| whole simulation, 1000 agents, per agent-step | `bench_runtime BM_Crowd/1000` | not measured | — | — "
            "| not measured |");
  // No attention file at all.
  EXPECT_NE(row(doc, "GazeNet + visibility, 200 agents, real-time factor").find("| not measured |"),
            std::string::npos);
  EXPECT_NE(doc.find("| bench_world | `BM_Update` | 0 | failed: scene lost |"), std::string::npos);
}

TEST(BenchReport, MachineHeaderComesFromCpuinfoAndTheJsonContext) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  const std::string doc = read(d / "doc.md");
  EXPECT_NE(doc.find("Machine: Fixture CPU 9000 @ 2.10GHz, 2 logical CPUs at 2,100 MHz; compiler "), std::string::npos);
  EXPECT_NE(doc.find("Measured 2026-01-02; 1-minute load average 1.50–3.00 as each binary started. Source: abc1234."),
            std::string::npos);
}

// ---------------------------------------------------------------- the document

TEST(BenchReport, TextOutsideTheMarkersIsKeptByteForByteAndRerunsAreIdentical) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  const std::string before = read(kData / "doc.md");
  const std::string after = read(d / "doc.md");
  const std::string begin = "<!-- bench:table:begin -->", end = "<!-- bench:table:end -->";
  ASSERT_NE(after.find(begin), std::string::npos);
  ASSERT_NE(after.find(end), std::string::npos);
  EXPECT_EQ(after.substr(0, after.find(begin)), before.substr(0, before.find(begin)));
  EXPECT_EQ(after.substr(after.find(end)), before.substr(before.find(end)));
  EXPECT_EQ(after.find("stale generated text"), std::string::npos);
  EXPECT_NE(after.find("![Whole-simulation cost per agent-step and real-time factor against the number of "
                       "agents](perf/crowd.svg)"),
            std::string::npos);
  const std::string svg = read(d / "perf" / "crowd.svg");
  ASSERT_EQ(report(d, kAll).status, 0);
  EXPECT_EQ(read(d / "doc.md"), after);
  EXPECT_EQ(read(d / "perf" / "crowd.svg"), svg);
}

TEST(BenchReport, MissingMarkersAreAppended) {
  const fs::path d = work_dir();
  const std::string doc = "# Title\n\nNo markers here.";
  write(d / "plain.md", doc);
  ASSERT_EQ(report(d, kAll, "plain.md").status, 0);
  const std::string after = read(d / "plain.md");
  EXPECT_EQ(after.rfind(doc + "\n\n<!-- bench:table:begin -->\n", 0), 0u);
  EXPECT_EQ(after.substr(after.size() - 25), "<!-- bench:table:end -->\n");
  EXPECT_NE(after.find("| 61,000 instructions/s |"), std::string::npos);
}

// ---------------------------------------------------------------- the plot

TEST(BenchReport, SvgIsWellFormedWithOnePointPerCrowdSizeOnLogAxes) {
  const fs::path d = work_dir();
  fs::copy_file(kData / "doc.md", d / "doc.md");
  ASSERT_EQ(report(d, kAll).status, 0);
  const std::string svg = read(d / "perf" / "crowd.svg");
  std::string why;
  EXPECT_TRUE(well_formed(svg, why)) << why;
  for (const char* cls : {"point cost", "point realtime"}) {
    std::size_t n = 0;
    for (std::size_t p = svg.find(cls); p != std::string::npos; p = svg.find(cls, p + 1)) ++n;
    EXPECT_EQ(n, 4u) << cls;  // 1, 10, 100, 500 agents; 1000 is not in the fixture
  }
  EXPECT_NE(svg.find("agents (log scale)"), std::string::npos);
  EXPECT_NE(svg.find("class=\"target\""), std::string::npos);
  // Costs 100, 80, 150, 400 µs: higher cost plots higher (smaller y), and on
  // a log axis equal ratios are equal distances: 400/100 vs 150/37.5 aside,
  // y(100) - y(400) = 2 * (y(100) - y(200 would be)), so check log spacing:
  // (y1 - y500) / (y1 - y100) = log(4) / log(1.5).
  const double y1 = point_y(svg, "cost", 1), y10 = point_y(svg, "cost", 10), y100 = point_y(svg, "cost", 100),
               y500 = point_y(svg, "cost", 500);
  ASSERT_GT(y1, 0.0);
  EXPECT_GT(y10, y1);
  EXPECT_LT(y100, y1);
  EXPECT_LT(y500, y100);
  EXPECT_NEAR((y1 - y500) / (y1 - y100), std::log(4.0) / std::log(1.5), 0.05);
  // Real-time factors 166.7, 20.8, 1.11, 1.5: the 2x target line lies between 100 and 10 agents' points.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("class=\"target\" x1=\"[0-9.]+\" y1=\"([0-9.]+)\"")));
  const double target_y = std::stod(m[1].str());
  EXPECT_LT(target_y, point_y(svg, "realtime", 100));
  EXPECT_LT(target_y, point_y(svg, "realtime", 500));
  EXPECT_GT(target_y, point_y(svg, "realtime", 10));
}

}  // namespace
