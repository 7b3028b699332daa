// Parser throughput on the default scene and on the development corpus
// (tests/parser/corpus, in its household scene), and the cost of opening
// WordNet. Targets: >= 50,000 instructions/s; WordNet first use <= 5 ms.
#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "corpus/scene.h"

#include <benchmark/benchmark.h>

#include "vh/parser/parser.h"
#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace {

const std::vector<std::string>& instructions() {
  static const std::vector<std::string> kTexts = {
      "walk to the table",
      "Ava, look at the red cup",
      "ben: go to the door slowly",
      "look at the ball and then walk to the chair",
      "pick up the blue cup and put it on the shelf",
      "walk very slowly and carefully to the table",
      "where is the red cup?",
      "what are you doing?",
      "turn left 90 degrees",
      "walk forward 3 meters",
      "wait until the light turns green and then cross the street",
      "both of you, wave",
      "keep an eye on the ball while you walk to the door",
      "give the keys to ben",
      "don't look at the lamp",
      "turn the lamp on",
  };
  return kTexts;
}

struct Scene {
  Scene() : world(vh::world::default_scene()) {
    ctx.world = &world;
    ctx.agents = {"ava", "ben"};
    ctx.addressee = "ava";
  }
  vh::world::World world;
  vh::parser::Context ctx;
};

// First use of WordNet in the process: opening the database and the first
// lookups a parse needs. Runs once; later calls hit the cache.
void BM_WordNetLoad(benchmark::State& state) {
  Scene s;
  double ms = 0.0;
  for (auto _ : state) {
    vh::parser::Parser p;
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(p.parse("stroll to the door", s.ctx));
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["first_use_ms"] = ms;
}
BENCHMARK(BM_WordNetLoad)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Parse(benchmark::State& state) {
  Scene s;
  vh::parser::Parser p;
  const auto& texts = instructions();
  for (const std::string& t : texts) p.parse(t, s.ctx);  // warm the caches
  std::size_t i = 0;
  for (auto _ : state) {
    vh::parser::ParseResult r = p.parse(texts[i % texts.size()], s.ctx);
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Parse);

void BM_ParseNoWorld(benchmark::State& state) {
  vh::parser::Context ctx;
  vh::parser::Parser p;
  const auto& texts = instructions();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.parse(texts[i % texts.size()], ctx));
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ParseNoWorld);

void BM_ParseCachedWordNet(benchmark::State& state) {
  Scene s;
  vh::parser::Parser p;
  const std::vector<std::string> texts = {"stroll to the door", "dash to the chair", "snatch the ball",
                                          "peer at the lamp"};
  for (const std::string& t : texts) p.parse(t, s.ctx);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.parse(texts[i % texts.size()], s.ctx));
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ParseCachedWordNet);

// Every instruction of the development corpus, in file order, as one
// conversation (so follow-ups and answers to questions are read as such).
const std::vector<std::string>& corpus_texts() {
  static const std::vector<std::string> kTexts = [] {
    std::vector<std::string> out;
    for (const char* f : {"household.txt", "navigation.txt", "motion.txt", "repl.txt", "adversarial.txt"}) {
      std::ifstream in(std::string(VH_SOURCE_DIR) + "/tests/parser/corpus/" + f);
      std::string line;
      while (std::getline(in, line)) {
        const auto arrow = line.rfind("=>");
        if (line.empty() || line[0] == '#' || arrow == std::string::npos) continue;
        std::string text = line.substr(0, arrow);
        if (text.rfind("+ ", 0) == 0) text = text.substr(2);
        out.push_back(text);
      }
    }
    return out;
  }();
  return kTexts;
}

void BM_ParseCorpus(benchmark::State& state) {
  vh::world::World world(vh::parser::corpus::scene());
  vh::parser::Context ctx;
  ctx.world = &world;
  ctx.agents = {"ava", "ben"};
  ctx.addressee = "ava";
  vh::parser::Parser p;
  const auto& texts = corpus_texts();
  if (texts.empty()) {
    state.SkipWithError("no corpus");
    return;
  }
  for (const std::string& t : texts) p.parse(t, ctx);  // warm the caches (WordNet included)
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.parse(texts[i % texts.size()], ctx));
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["lines"] = static_cast<double>(texts.size());
}
BENCHMARK(BM_ParseCorpus);

}  // namespace

BENCHMARK_MAIN();
