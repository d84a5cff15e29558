// `ecgc build` and the writer: the same grammar gives the same bytes (in process and from
// two runs of the tool), and a failed build never leaves a partial or temporary file nor
// touches a table already there.
#include "test_table_support.hpp"

using namespace table_test;

namespace {

// Files in `dir` other than the ones named.
std::vector<std::string> other_files(const std::string& dir,
                                     const std::set<std::string>& expected) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    if (!expected.contains(name)) out.push_back(name);
  }
  return out;
}

// A copy of the tiny grammar in `dir` with one construction made to name a missing type.
std::string broken_grammar(const std::string& dir) {
  fs::path src = fs::path(tiny_prefs()).parent_path();
  fs::copy(src, dir + "/grammar", fs::copy_options::recursive);
  std::ofstream(dir + "/grammar/tiny.grm", std::ios::app)
      << "\nconstruction Broken\n  subcase of NoSuchParent\n";
  return dir + "/grammar/tiny.prefs";
}

}  // namespace

TEST_CASE("determinism: building a grammar twice in process gives identical bytes",
          "[table][determinism]") {
  std::vector<std::string> grammars{tiny_prefs()};
  if (fs::exists(shared_grammars() + "/compRobots.prefs")) {
    grammars.push_back(shared_grammars() + "/compRobots.prefs");
  } else {
    WARN(
        "compRobots.prefs is absent (set CONSTRUE_SHARED_DIR): only the tiny grammar was built "
        "twice");
  }
  for (const std::string& prefs : grammars) {
    INFO(prefs);
    const Built& first = built(prefs);
    std::unique_ptr<Built> second = build(prefs);
    REQUIRE(second->ok);
    CHECK(first.bytes.size() == second->bytes.size());
    CHECK(first.bytes == second->bytes);
  }
}

TEST_CASE("determinism: two runs of ecgc build write identical files", "[table][determinism]") {
  std::string dir = scratch_dir("determinism");
  std::string prefs = fs::exists(shared_grammars() + "/compRobots.prefs")
                          ? shared_grammars() + "/compRobots.prefs"
                          : tiny_prefs();
  INFO(prefs);
  Run a = run_ecgc("build " + shell_quote(prefs) + " -o " + shell_quote(dir + "/a.ecgt"));
  Run b = run_ecgc("build " + shell_quote(prefs) + " -o " + shell_quote(dir + "/b.ecgt"));
  INFO(a.output);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  std::vector<std::byte> ba = read_file(dir + "/a.ecgt"), bb = read_file(dir + "/b.ecgt");
  CHECK(ba.size() > sizeof(fmt::Header));
  CHECK(ba == bb);
  CHECK(ba == built(prefs).bytes);  // and the tool writes what the library builds
  // The one-line summary: counts, size, time.
  CHECK(a.output.find(std::to_string(ba.size()) + " bytes in ") != std::string::npos);
}

TEST_CASE("atomic write: a grammar with an error leaves no file", "[table][atomic]") {
  std::string dir = scratch_dir("atomic-none");
  std::string prefs = broken_grammar(dir);
  Run r = run_ecgc("build " + shell_quote(prefs) + " -o " + shell_quote(dir + "/out.ecgt"));
  CHECK(r.status == 1);
  CHECK(r.output.find("no table written") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/out.ecgt"));
  CHECK(other_files(dir, {"grammar"}).empty());
}

TEST_CASE("atomic write: a failed build leaves an existing table untouched", "[table][atomic]") {
  std::string dir = scratch_dir("atomic-keep");
  std::string out = dir + "/out.ecgt";
  REQUIRE(run_ecgc("build " + shell_quote(tiny_prefs()) + " -o " + shell_quote(out)).status == 0);
  const std::vector<std::byte> before = read_file(out);
  const auto mtime = fs::last_write_time(out);
  Run r = run_ecgc("build " + shell_quote(broken_grammar(dir)) + " -o " + shell_quote(out));
  CHECK(r.status == 1);
  CHECK(read_file(out) == before);
  CHECK(fs::last_write_time(out) == mtime);
  CHECK(other_files(dir, {"grammar", "out.ecgt"}).empty());
  CHECK(construe::Table::open(out));
}

TEST_CASE("atomic write: a write that fails cleans up its temporary file", "[table][atomic]") {
  std::string dir = scratch_dir("atomic-fail");
  const Built& b = built(tiny_prefs());
  SECTION("the target is a folder: the rename fails") {
    fs::create_directories(dir + "/out.ecgt/inside");
    std::optional<std::string> error = ecgc::write_file_atomically(dir + "/out.ecgt", b.bytes);
    REQUIRE(error);
    CHECK(error->find("cannot rename") != std::string::npos);
    CHECK(fs::is_directory(dir + "/out.ecgt/inside"));
    CHECK(other_files(dir, {"out.ecgt"}).empty());
  }
  SECTION("the folder does not exist: nothing is created") {
    std::optional<std::string> error =
        ecgc::write_file_atomically(dir + "/missing/out.ecgt", b.bytes);
    REQUIRE(error);
    CHECK(error->find("cannot create a temporary file") != std::string::npos);
    CHECK(other_files(dir, {}).empty());
  }
  SECTION("a successful write replaces the old file and leaves nothing else") {
    write_file(dir + "/out.ecgt", std::vector<std::byte>(10, std::byte{1}));
    REQUIRE_FALSE(ecgc::write_file_atomically(dir + "/out.ecgt", b.bytes));
    CHECK(read_file(dir + "/out.ecgt") == b.bytes);
    CHECK(other_files(dir, {"out.ecgt"}).empty());
    CHECK((fs::status(dir + "/out.ecgt").permissions() & fs::perms::others_read) !=
          fs::perms::none);
  }
  SECTION("ecgc build reports a failed write and keeps the folder clean") {
    fs::create_directories(dir + "/out.ecgt");
    Run r =
        run_ecgc("build " + shell_quote(tiny_prefs()) + " -o " + shell_quote(dir + "/out.ecgt"));
    CHECK(r.status == 2);
    CHECK(r.output.find("cannot rename") != std::string::npos);
    CHECK(other_files(dir, {"out.ecgt"}).empty());
  }
}
