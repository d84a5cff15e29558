// The corpus tools as a user runs them (docs/eval.md): `ecg eval` on the project's
// corpora end to end and what it stores in SQLite; a grammar with one construction removed
// and `ecg compare` naming exactly the items that broke; a run killed with SIGKILL, then
// finished with --resume; --update snapshot mode (`ecg coverage`: test_coverage.cpp). Every
// test runs build/bin/ecg (and ecgc) as processes in a temporary folder of its own.
#include "test_eval_support.hpp"

using namespace eval_test;

TEST_CASE("ecg eval: the English and Spanish corpora pass end to end and are stored",
          "[eval][store]") {
  TempDir dir("corpora");
  const std::string db = dir / "eval.sqlite";
  struct Corpus {
    const char* folder;
    std::vector<std::string> options;
    const char* table;
  };
  long en_run = -1;
  for (const Corpus& c : {Corpus{"corpora/en-robot", {}, "en-robot.ecgt"},
                          Corpus{"corpora/es-robot", {"--lang", "es"}, "es-robot.ecgt"}}) {
    INFO(c.folder);
    const CorpusCounts want = count_corpus(source(c.folder));
    REQUIRE(want.items > 100);
    std::vector<std::string> args = {"eval", source(c.folder).string(), "--db", db, "--world-for",
                                     "all"};
    args.insert(args.end(), c.options.begin(), c.options.end());
    const Ran r = ecg(args, dir);
    INFO(r.both());
    CHECK(r.status == 0);
    const auto totals = summary(r.out);
    REQUIRE(totals.has_value());
    CHECK(totals->passed == want.items - want.skipped - want.xfail);
    CHECK(totals->failed == 0);
    CHECK(fail_lines(r.out).empty());
    const auto line = run_line(r.out);
    REQUIRE(line.has_value());
    CHECK(line->items == want.items);
    CHECK(line->per_second > 0);
    WARN(c.folder << ": " << line->items << " items in " << line->seconds << " s ("
                  << line->per_second << " items/s); us/turn: analysis "
                  << stage_table(r.out)["analysis"].us_per_turn << ", n-tuple "
                  << stage_table(r.out)["ntuple"].us_per_turn << ", solver "
                  << stage_table(r.out)["solver"].us_per_turn);
    check_stored_run(db, line->run, want, c.table, source(c.folder), r.out);
    if (en_run < 0) en_run = line->run;
  }
  // Both runs are in the one file, listed as complete.
  const Ran list = ecg({"compare", "--list", "--db", db}, dir);
  INFO(list.both());
  CHECK(list.status == 0);
  CHECK(lines_of(list.out).size() == 3);  // the header and the two runs
  CHECK(list.out.find("incomplete") == std::string::npos);

  // --world-for needed (the default) stops the items with no solver or world expectation at
  // the n-tuple: the same verdicts and n-tuples as the full run (a discourse reused across
  // items once read past the end of its mention stack here: failures, or a crash).
  const CorpusCounts want = count_corpus(source("corpora/en-robot"));
  const Ran needed = ecg({"eval", source("corpora/en-robot").string(), "--db", db}, dir);
  INFO(needed.both());
  CHECK(needed.status == 0);
  const auto totals = summary(needed.out);
  REQUIRE(totals.has_value());
  CHECK(totals->passed == want.items - want.skipped - want.xfail);
  CHECK(totals->failed == 0);
  const auto line = run_line(needed.out);
  REQUIRE(line.has_value());
  const Ran cmp = ecg({"compare", S(en_run), S(line->run), "--db", db}, dir);
  INFO(cmp.both());
  CHECK(cmp.status == 0);
  CHECK(compare_section(cmp.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK(compare_section(cmp.out, "failed in A, pass in B") == std::set<std::string>{});
  CHECK(compare_section(cmp.out, "number of analyses changed") == std::set<std::string>{});
  Sql q(db);
  REQUIRE(q.ok());
  CHECK(q.integer("SELECT COUNT(*) FROM results a JOIN results b ON a.item_id = b.item_id AND "
                  "a.turn = b.turn AND a.stage = b.stage WHERE a.run_id = " +
                  S(en_run) + " AND b.run_id = " + S(line->run) + " AND a.stage = 'ntuple'") ==
        want.turns);
  CHECK(q.integer("SELECT COUNT(*) FROM results a JOIN results b ON a.item_id = b.item_id AND "
                  "a.turn = b.turn AND a.stage = b.stage WHERE a.run_id = " +
                  S(en_run) + " AND b.run_id = " + S(line->run) +
                  " AND a.stage = 'ntuple' AND a.ntuple IS NOT b.ntuple") == 0);
  // Fewer solver rows: only the items that need the world ran it.
  CHECK(q.integer("SELECT COUNT(*) FROM results WHERE run_id = " + S(line->run) +
                  " AND stage = 'solver'") < want.turns);
}

TEST_CASE("ecg compare: a grammar without one construction breaks exactly its items",
          "[eval][compare]") {
  TempDir dir("broken");
  // The layout en-robot.prefs expects: grammars/ (en-robot/, the general package it imports,
  // robot/) and tokens/ (../../tokens/...).
  const fs::path grammars = dir.path() / "grammars";
  fs::copy(source("grammars"), grammars, fs::copy_options::recursive);
  fs::copy(source("tokens"), dir.path() / "tokens", fs::copy_options::recursive);
  // Remove BetweenPhrase ("between the red box and the blue box"): its header line and its
  // indented body.
  const fs::path grm = grammars / "en-general/prepositions.grm";
  std::string kept;
  bool removing = false, removed = false;
  for (const std::string& l : lines_of(slurp(grm))) {
    if (l.rfind("construction BetweenPhrase", 0) == 0) {
      removing = removed = true;
      continue;
    }
    if (removing && !l.empty() && l[0] != ' ' && l[0] != '\t') removing = false;
    if (!removing) kept += l + "\n";
  }
  REQUIRE(removed);
  write_file(grm, kept);
  const std::string broken = dir / "broken.ecgt";
  const Ran built =
      run(binary("ecgc"), {"build", (grammars / "en-robot/en-robot.prefs").string(), "-o", broken},
          dir);
  INFO(built.both());
  REQUIRE(built.status == 0);
  REQUIRE(fs::exists(broken));

  const std::string db = dir / "eval.sqlite", corpus = source("corpora/en-robot").string();
  const Ran a = ecg({"eval", corpus, "--db", db}, dir);
  INFO(a.both());
  REQUIRE(a.status == 0);
  const Ran b = ecg({"eval", corpus, "-t", broken, "--db", db}, dir);
  INFO(b.both());
  CHECK(b.status == 1);  // some item fails
  const auto run_a = run_line(a.out), run_b = run_line(b.out);
  REQUIRE(run_a.has_value());
  REQUIRE(run_b.has_value());
  const auto totals = summary(b.out);
  REQUIRE(totals.has_value());
  const std::set<std::string> failed = fail_lines(b.out);
  CHECK(static_cast<long>(failed.size()) == totals->failed);
  CHECK_FALSE(failed.empty());
  CHECK(failed.size() < 10);  // a handful of items, not the whole corpus
  // Every item that broke says "between"; every item that says "between" broke.
  Sql q(db);
  REQUIRE(q.ok());
  const auto broke_in_db = q.rows(
      "SELECT a.input FROM run_items a JOIN run_items b ON a.item_id = b.item_id WHERE "
      "a.run_id = " +
      S(run_a->run) + " AND b.run_id = " + S(run_b->run) +
      " AND a.verdict = 'pass' AND b.verdict = 'fail'");
  CHECK(broke_in_db.size() == failed.size());
  for (const auto& row : broke_in_db) {
    INFO(row[0]);
    CHECK(row[0].find("between") != std::string::npos);
  }
  CHECK(q.integer("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(run_a->run) +
                  " AND input LIKE '%between%'") == static_cast<long>(failed.size()));

  const Ran cmp = ecg({"compare", S(run_a->run), S(run_b->run), "--db", db}, dir);
  INFO(cmp.both());
  CHECK(cmp.status == 1);  // something broke
  CHECK(compare_section(cmp.out, "passed in A, fail in B") == failed);
  CHECK(compare_section(cmp.out, "failed in A, pass in B") == std::set<std::string>{});
  // The other way round, they are the fixed ones.
  const Ran back = ecg({"compare", "last", "last~1", "--db", db}, dir);
  INFO(back.both());
  CHECK(back.status == 0);
  CHECK(compare_section(back.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK(compare_section(back.out, "failed in A, pass in B") == failed);
  CHECK(ecg({"compare", "1", "99", "--db", db}, dir).status == 2);
}

TEST_CASE("ecg eval: a run killed with SIGKILL keeps whole items and --resume finishes it",
          "[eval][store]") {
  TempDir dir("kill");
  const std::string db = dir / "eval.sqlite", corpus = source("corpora/en-robot").string();
  const CorpusCounts want = count_corpus(corpus);
  // The uninterrupted run, to compare with.
  const Ran whole = ecg({"eval", corpus, "--db", db}, dir);
  INFO(whole.both());
  REQUIRE(whole.status == 0);
  const auto whole_totals = summary(whole.out);
  const auto whole_run = run_line(whole.out);
  REQUIRE(whole_totals.has_value());
  REQUIRE(whole_run.has_value());

  // One worker, so that the run lasts long enough to be caught midway.
  test_support::Background killed(binary("ecg"), {"eval", corpus, "--db", db, "-j", "1"},
                                  dir / "killed.out");
  const long killed_run = whole_run->run + 1;
  const long threshold = want.items / 4;
  long seen = 0;
  bool exited = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!killed.running()) {
      exited = true;
      break;
    }
    Sql poll(db);
    auto n = !poll.ok()
                 ? std::nullopt
                 : poll.try_rows("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(killed_run));
    if (n && !n->empty()) seen = std::stol((*n)[0][0]);
    if (seen >= threshold) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!exited) kill(killed.pid(), SIGKILL);
  const int status = killed.wait();
  INFO("items stored when killed: " << seen);
  REQUIRE_FALSE(exited);  // the run finished before it could be killed
  REQUIRE(seen >= threshold);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);

  {
    Sql q(db);
    REQUIRE(q.ok());
    CHECK(q.text("PRAGMA integrity_check") == "ok");
    CHECK(q.rows("PRAGMA foreign_key_check").empty());
    const auto info = q.rows("SELECT complete, finished FROM runs WHERE id = " + S(killed_run));
    REQUIRE(info.size() == 1);
    CHECK(info[0][0] == "0");
    CHECK(info[0][1] == "NULL");
    const long stored = q.integer("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(killed_run));
    CHECK(stored >= threshold);
    CHECK(stored < want.items);
    // Items are stored in corpus order, each whole: the same verdict and the same result
    // rows as in the uninterrupted run; no result without its item.
    CHECK(q.integer("SELECT MAX(ordinal) FROM run_items WHERE run_id = " + S(killed_run)) ==
          stored - 1);
    CHECK(q.integer("SELECT COUNT(*) FROM results r WHERE NOT EXISTS (SELECT 1 FROM run_items i "
                    "WHERE i.run_id = r.run_id AND i.item_id = r.item_id)") == 0);
    const std::string same =
        "SELECT COUNT(*) FROM run_items k JOIN run_items w ON w.item_id = k.item_id AND "
        "w.run_id = " +
        S(whole_run->run) + " WHERE k.run_id = " + S(killed_run);
    CHECK(q.integer(same) == stored);
    CHECK(q.integer(same + " AND k.verdict = w.verdict AND (SELECT COUNT(*) FROM results x WHERE "
                           "x.run_id = k.run_id AND x.item_id = k.item_id) = (SELECT COUNT(*) FROM "
                           "results y WHERE y.run_id = w.run_id AND y.item_id = w.item_id) AND "
                           "(SELECT TOTAL(checks) FROM results x WHERE x.run_id = k.run_id AND "
                           "x.item_id = k.item_id) = (SELECT TOTAL(checks) FROM results y WHERE "
                           "y.run_id = w.run_id AND y.item_id = w.item_id)") == stored);
    const Ran list = ecg({"compare", "--list", "--db", db}, dir);
    CHECK(list.out.find("incomplete") != std::string::npos);
    seen = stored;
  }

  const Ran resumed = ecg({"eval", "--resume", S(killed_run), "--db", db}, dir);
  INFO(resumed.both());
  CHECK(resumed.status == 0);
  const auto totals = summary(resumed.out);
  const auto line = run_line(resumed.out);
  REQUIRE(totals.has_value());
  REQUIRE(line.has_value());
  CHECK(line->run == killed_run);
  CHECK(line->items == want.items - seen);  // only what was missing
  CHECK(totals->passed == whole_totals->passed);
  CHECK(totals->failed == whole_totals->failed);
  Sql q(db);
  REQUIRE(q.ok());
  CHECK(q.text("SELECT complete FROM runs WHERE id = " + S(killed_run)) == "1");
  CHECK(q.integer("SELECT COUNT(*) FROM run_items WHERE run_id = " + S(killed_run)) == want.items);
  CHECK(q.integer("SELECT COUNT(DISTINCT ordinal) FROM run_items WHERE run_id = " +
                  S(killed_run)) == want.items);
  CHECK(q.integer("SELECT COUNT(*) FROM results WHERE run_id = " + S(killed_run)) ==
        q.integer("SELECT COUNT(*) FROM results WHERE run_id = " + S(whole_run->run)));
  const Ran cmp = ecg({"compare", S(whole_run->run), S(killed_run), "--db", db}, dir);
  INFO(cmp.both());
  CHECK(cmp.status == 0);
  CHECK(compare_section(cmp.out, "passed in A, fail in B") == std::set<std::string>{});
  CHECK(compare_section(cmp.out, "failed in A, pass in B") == std::set<std::string>{});
  CHECK(cmp.out.find("only in") == std::string::npos);
  // A run that is not there cannot be resumed.
  const Ran missing = ecg({"eval", "--resume", "99", "--db", db}, dir);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("no run 99") != std::string::npos);
}

TEST_CASE("ecg eval --update rewrites a wrong expectation from what the system does",
          "[eval][update]") {
  TempDir dir("update");
  const std::string original = slurp(source("corpora/en-robot/seed.corpus"));
  const std::string corpus = dir / "seed.corpus", db = dir / "eval.sqlite";
  const std::string right = "ntuple: /process/goal/x = 1.0",
                    wrong = "ntuple: /process/goal/x = 5.0";
  const auto at = original.find(right + "\n");
  REQUIRE(at != std::string::npos);
  const long line =
      std::count(original.begin(), original.begin() + static_cast<long>(at), '\n') + 1;
  std::string edited = original;
  edited.replace(at, right.size(), wrong);
  const CorpusCounts want = count_corpus(source("corpora/en-robot/seed.corpus"));
  REQUIRE(want.items >= 5);

  auto expect_one_failure = [&](const std::string& why) {
    INFO(why);
    const Ran r = ecg({"eval", corpus, "--db", db}, dir);
    INFO(r.both());
    CHECK(r.status == 1);
    const auto totals = summary(r.out);
    REQUIRE(totals.has_value());
    CHECK(totals->failed == 1);
    CHECK(totals->passed == want.items - 1);
    const std::set<std::string> failed = fail_lines(r.out);
    REQUIRE(failed.size() == 1);
    CHECK(failed.begin()->find(": move-location") != std::string::npos);
    CHECK(r.out.find("seed.corpus:" + S(line) + ": 'Robot1, move to location 1 2!': expected " +
                     wrong + "; it is 1.0\n") != std::string::npos);
  };
  write_file(corpus, edited);
  expect_one_failure("the edited corpus");

  // --stages solver leaves the n-tuple lines alone: the wrong one stays.
  const Ran solver_only = ecg({"eval", corpus, "--db", db, "--update", "--stages", "solver"}, dir);
  INFO(solver_only.both());
  CHECK(solver_only.status == 0);
  CHECK(slurp(corpus) == edited);
  expect_one_failure("after --update --stages solver");

  // --update: the file is rewritten, here back to what it was (the seed corpus is itself a
  // snapshot), and the item passes.
  const Ran updated = ecg({"eval", corpus, "--db", db, "--update"}, dir);
  INFO(updated.both());
  CHECK(updated.status == 0);
  CHECK(updated.out.find("updated " + S(want.items) + " items in 1 files") != std::string::npos);
  const std::string now = slurp(corpus);
  CHECK(now.find(wrong) == std::string::npos);
  CHECK(now.find(right + "\n") != std::string::npos);
  CHECK(now == original);
  CHECK_FALSE(fs::exists(corpus + ".update"));
  const Ran again = ecg({"eval", corpus, "--db", db}, dir);
  INFO(again.both());
  CHECK(again.status == 0);
  const auto totals = summary(again.out);
  REQUIRE(totals.has_value());
  CHECK(totals->passed == want.items);
  CHECK(totals->failed == 0);
  // Snapshots are of fresh runs only.
  CHECK(ecg({"eval", "--resume", "1", "--update", "--db", db}, dir).status == 2);
}

TEST_CASE("ecg eval: every item that needs a world starts from the world file's state",
          "[eval][world]") {
  // One worker runs the items one after the other, in the world it keeps between items:
  // the second push must start where the first one did, not where it left the box.
  TempDir dir("world-per-item");
  const std::string corpus = dir / "pushes.corpus", db = dir / "eval.sqlite";
  write_file(corpus,
             "=== first\n> push box3 north\nstatus: done\n\n"
             "=== moved\n> move to location 1 1\nstatus: done\n\n"
             "=== again\n> push box3 north\nstatus: done\n");
  const Ran r = ecg({"eval", corpus, "--db", db, "-j", "1"}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  Sql q(db);
  REQUIRE(q.ok());
  const auto worlds = q.rows(
      "SELECT i.name, r.world FROM results r JOIN items i ON i.id = r.item_id JOIN run_items ri "
      "ON ri.run_id = r.run_id AND ri.item_id = r.item_id WHERE r.stage = 'world' "
      "ORDER BY ri.ordinal");
  REQUIRE(worlds.size() == 3);
  CHECK(worlds[0][0] == "first");
  CHECK(worlds[2][0] == "again");
  CHECK(worlds[0][1] != worlds[1][1]);  // the items did move things
  CHECK(worlds[0][1] == worlds[2][1]);  // to the last digit
}
