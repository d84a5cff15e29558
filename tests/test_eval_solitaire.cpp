// The card game's corpora as a user runs them (docs/eval.md): `ecg eval --task solitaire`
// on corpora/en-solitaire and corpora/es-solitaire end to end, every item from the task's
// default deal: analyses, n-tuples, the game's outcome statuses and replies. Runs
// build/bin/ecg as a process.
#include "test_eval_support.hpp"

using namespace eval_test;

TEST_CASE("ecg eval --task solitaire: the solitaire corpora pass end to end", "[eval][solitaire]") {
  TempDir dir("solitaire-corpora");
  for (const std::string lang : {"en", "es"}) {
    const std::string folder = "corpora/" + lang + "-solitaire";
    INFO(folder);
    const CorpusCounts want = count_corpus(source(folder));
    REQUIRE(want.items >= 100);
    // Every stage, the solver's included, has expectations to check.
    CHECK(want.checks.count("solver") == 1);
    const Ran r = ecg({"eval", source(folder).string(), "--task", "solitaire", "--lang", lang,
                       "--db", ":memory:", "--world-for", "all"},
                      dir);
    INFO(r.both());
    CHECK(r.status == 0);
    const auto totals = summary(r.out);
    REQUIRE(totals.has_value());
    CHECK(totals->passed == want.items - want.skipped - want.xfail);
    CHECK(totals->failed == 0);
    CHECK(fail_lines(r.out).empty());
    const auto stages = stage_table(r.out);
    REQUIRE(stages.count("solver") == 1);
    CHECK(stages.at("solver").checks == want.checks.at("solver"));
    CHECK(stages.at("solver").failed == 0);
  }
}
