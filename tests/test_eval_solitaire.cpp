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
    // The game's state after the turns that say what it must be.
    REQUIRE(want.checks.count("world") == 1);
    REQUIRE(stages.count("world") == 1);
    CHECK(stages.at("world").checks == want.checks.at("world"));
    CHECK(stages.at("world").failed == 0);
  }
}

TEST_CASE("ecg compare --task: only that task's runs count in a shared store", "[eval][compare]") {
  TempDir dir("compare-tasks");
  const std::string db = dir / "runs.sqlite";
  const std::string game = source("corpora/en-solitaire/cards.corpus").string();
  const std::string robot = source("corpora/en-robot/activity.corpus").string();
  // Runs 1 and 3 are the game's, run 2 the robot's.
  for (const auto& [corpus, task] :
       {std::pair{game, "solitaire"}, std::pair{robot, "robot"}, std::pair{game, "solitaire"}}) {
    const Ran r = ecg({"eval", corpus, "--task", task, "--lang", "en", "--db", db}, dir);
    INFO(r.both());
    REQUIRE(r.status == 0);
  }
  const Ran list = ecg({"compare", "--list", "--task", "solitaire", "--db", db}, dir);
  INFO(list.both());
  CHECK(list.status == 0);
  CHECK(lines_of(list.out).size() == 3);  // the header and the game's two runs
  CHECK(list.out.find("robot") == std::string::npos);
  // last~1 is the game's run before its last, not the robot's run between them.
  const Ran same = ecg({"compare", "last~1", "last", "--task", "solitaire", "--db", db}, dir);
  INFO(same.both());
  CHECK(same.status == 0);
  CHECK(compare_section(same.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK_FALSE(compare_section(same.out, "only in A"));  // the same corpus, item for item
  const Ran mixed = ecg({"compare", "1", "2", "--task", "solitaire", "--db", db}, dir);
  CHECK(mixed.status == 2);
  CHECK(mixed.err.find("run 2 is a run of the task robot, not solitaire") != std::string::npos);
  const Ran unknown = ecg({"compare", "last~1", "last", "--task", "chess", "--db", db}, dir);
  CHECK(unknown.status == 2);
  CHECK(unknown.err.find("unknown task 'chess'") != std::string::npos);
}

TEST_CASE("ecg eval: a state line checks the task's state after the turn", "[eval][solitaire]") {
  TempDir dir("state-lines");
  const std::string corpus = dir / "draw.corpus";
  std::ofstream(corpus) << "=== draw-holds\n> draw\nstate: /waste = [\"6C\"]\n"
                           "state: /foundations/S = []\n\n"
                           "=== draw-wrong\n> draw\nstate: /waste = [\"KS\"]\n"
                           "state: /tableau/9 absent\nstate: /stock absent\n";
  const Ran r =
      ecg({"eval", corpus, "--task", "solitaire", "--lang", "en", "--db", ":memory:"}, dir);
  INFO(r.both());
  CHECK(r.status == 1);
  const auto totals = summary(r.out);
  REQUIRE(totals.has_value());
  CHECK(totals->passed == 1);
  CHECK(totals->failed == 1);
  CHECK(r.out.find("expected state: /waste = [\"KS\"]; it is [\"6C\"]") != std::string::npos);
  CHECK(r.out.find("expected state: /stock absent; it is [") != std::string::npos);
}
