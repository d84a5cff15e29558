// Hostile use of the corpus tools: `ecg compare --list` on a store that does not exist says
// so and creates nothing; `ecg compare` reads a store it cannot write; a corpus path that is
// not UTF-8 is refused by name instead of aborting; a corpus file over its size or line bound
// is refused before it is read whole.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "construe/corpus/corpus.hpp"
#include "test_hostile_support.hpp"

using hostile::fs::path;

namespace {

const path kCorpora = path(CONSTRUE_SOURCE_DIR) / "corpora";

// `ecg ARGS`, as an unprivileged user when the test runs as root (whom file modes do not
// stop), so that a read-only store is read-only for the process.
hostile::Ran ecg_unprivileged(std::vector<std::string> args) {
  args.insert(args.begin(), hostile::binary("ecg").string());
  if (::geteuid() == 0) {
    args.insert(args.begin(), {"setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups"});
  }
  return hostile::run(args);
}

}  // namespace

TEST_CASE("ecg compare --list on a missing store creates nothing", "[eval][hostile]") {
  const path dir = hostile::scratch("missing_store");
  const path db = dir / "none.sqlite";
  const hostile::Ran r =
      hostile::run({hostile::binary("ecg").string(), "compare", "--list", "--db", db.string()});
  CHECK(r.status == 2);
  CHECK(r.err == "ecg compare: no result store at " + db.string() + " (ecg eval --db " +
                     db.string() + " makes one)\n");
  CHECK_FALSE(hostile::fs::exists(db));
  CHECK(hostile::fs::is_empty(dir));
  hostile::fs::remove_all(dir);
}

TEST_CASE("ecg compare reads a store in a read-only folder", "[eval][hostile]") {
  const path dir = hostile::scratch("read_only_store");
  const path db = dir / "eval.sqlite";
  const path corpus = kCorpora / "en-robot/questions.corpus";
  for (int i = 0; i < 2; ++i) {
    const hostile::Ran e = hostile::run(
        {hostile::binary("ecg").string(), "eval", corpus.string(), "--db", db.string()});
    INFO(e.err);
    REQUIRE(e.status == 0);
  }
  // Nothing beside the database may be written: not the file, not the folder (SQLite's
  // lock and journal files).
  hostile::fs::permissions(db, hostile::fs::perms::owner_read | hostile::fs::perms::group_read |
                                   hostile::fs::perms::others_read);
  hostile::fs::permissions(dir,
                           hostile::fs::perms::owner_read | hostile::fs::perms::owner_exec |
                               hostile::fs::perms::group_read | hostile::fs::perms::group_exec |
                               hostile::fs::perms::others_read | hostile::fs::perms::others_exec);
  const hostile::Ran list = ecg_unprivileged({"compare", "--list", "--db", db.string()});
  INFO(list.err);
  CHECK(list.status == 0);
  CHECK(list.out.find("questions.corpus") != std::string::npos);
  const hostile::Ran cmp = ecg_unprivileged({"compare", "last~1", "last", "--db", db.string()});
  INFO(cmp.err);
  CHECK(cmp.status == 0);
  hostile::fs::permissions(dir, hostile::fs::perms::owner_all);
  hostile::fs::remove_all(dir);
}

TEST_CASE("ecg eval refuses a corpus path that is not UTF-8 by name", "[eval][hostile]") {
  const path dir = hostile::scratch("latin1_path");
  const path corpus = dir / "caf\xe9.corpus";  // Latin-1 e-acute
  hostile::fs::copy_file(kCorpora / "en-robot/questions.corpus", corpus);
  const hostile::Ran r = hostile::run({hostile::binary("ecg").string(), "eval", corpus.string(),
                                       "--db", (dir / "eval.sqlite").string()});
  CHECK(r.status != -1);  // it aborted (SIGABRT) on the store's JSON before
  CHECK(r.status == 2);
  CHECK(r.err.find("ecg eval: the corpus path '") == 0);
  CHECK(r.err.find("caf\\xe9.corpus' is not valid UTF-8 (byte ") != std::string::npos);
  hostile::fs::remove_all(dir);
}

TEST_CASE("a corpus line or file over its bound is refused with the bound", "[eval][hostile]") {
  namespace corpus = construe::corpus;
  const path dir = hostile::scratch("corpus_bounds");
  const path wide = dir / "wide.corpus";
  std::ofstream(wide, std::ios::binary)
      << "=== one\n> move north\n# " << std::string(corpus::kMaxCorpusLineBytes, 'x') << "\n";
  auto r = corpus::read_corpus_file(wide.string());
  REQUIRE(r.has_error());
  CHECK(r.error().message == wide.string() + ":3: the line is " +
                                 std::to_string(corpus::kMaxCorpusLineBytes + 2) +
                                 " bytes; a corpus line is at most " +
                                 std::to_string(corpus::kMaxCorpusLineBytes) + " bytes");
  const path big = dir / "big.corpus";
  {
    std::ofstream out(big, std::ios::binary);
    out << "=== one\n> move north\n";
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (std::uintmax_t n = 0; n * comment.size() <= corpus::kMaxCorpusBytes; ++n)
      out << comment;
  }
  r = corpus::read_corpus_file(big.string());
  REQUIRE(r.has_error());
  CHECK(r.error().message.find(": the file is ") != std::string::npos);
  CHECK(r.error().message.find("; a corpus file is at most 16777216 bytes") != std::string::npos);
  // A FIFO is refused at once instead of blocking the reader.
  const path fifo = dir / "pipe.corpus";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  r = corpus::read_corpus_file(fifo.string());
  REQUIRE(r.has_error());
  CHECK(r.error().message == "cannot read corpus file " + fifo.string());
  hostile::fs::remove_all(dir);
}
