// The development corpus (tests/parser/corpus/README.md): prints coverage, role
// accuracy, precision and refusals for the development and held-out splits,
// and fails when they fall below the floors reached so far.
#include <cstdlib>
#include <iostream>

#include <gtest/gtest.h>

#include "corpus/corpus_eval.h"

namespace vh::parser {
namespace {

// Floors: the figures this parser reaches, less a little, so a change that
// loses ground fails here. Raise them as the parser improves.
constexpr double kMinCoverage = 98.0;
constexpr double kMinPrecision = 98.5;

TEST(CorpusEval, Figures) {
  const corpus::Report rep = corpus::run_corpus(std::string(VH_SOURCE_DIR) + "/tests/parser/corpus");
  for (const std::string& e : rep.errors) ADD_FAILURE() << e;
  if (const char* v = std::getenv("VH_CORPUS_VERBOSE"); v && *v == '1')
    for (const std::string& f : rep.dev_failures) std::cout << f << "\n";
  std::cout << corpus::format("dev", rep.dev) << "\n" << corpus::format("held-out", rep.held_out) << "\n";
  ASSERT_GE(rep.dev.lines + rep.held_out.lines, 1000);
  EXPECT_GE(rep.dev.coverage(), kMinCoverage);
  EXPECT_GE(rep.dev.precision(), kMinPrecision);
  // The held-out fifth is not tuned on; the targets hold there too.
  EXPECT_GE(rep.held_out.coverage(), 90.0);
  EXPECT_GE(rep.held_out.precision(), 97.0);
}

}  // namespace
}  // namespace vh::parser
