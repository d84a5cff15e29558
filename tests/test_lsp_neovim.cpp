// A real client: headless Neovim runs tests/lsp_neovim.lua, which opens a grammar file of
// the robot grammar with `ecgc lsp` attached, and this test checks what it saw: the
// diagnostic of a defect it typed (and its clearing) and a go-to-definition jump. Skipped,
// with a message, only where Neovim is not installed (tools/setup test installs it).
#include <catch2/catch.hpp>
#include <map>

#include "test_lsp_support.hpp"

using namespace lsp_test;

namespace {

std::map<std::string, std::string> read_findings(const fs::path& file) {
  std::map<std::string, std::string> out;
  std::istringstream in(slurp(file));
  std::string line;
  while (std::getline(in, line)) {
    std::size_t eq = line.find('=');
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return out;
}

}  // namespace

TEST_CASE("lsp neovim: diagnostics and a go-to-definition jump in a real client", "[lsp][nvim]") {
  std::optional<fs::path> nvim = construe::process::find_program("nvim");
  if (!nvim) {
    WARN("skipped: nvim is not installed (tools/setup test installs Debian's neovim)");
    return;
  }
  fs::path result = fs::temp_directory_path() / ("construe-nvim-" + std::to_string(getpid()));
  fs::path grm = kSource / "grammars/en-general/nominal.grm";
  std::string script = (kSource / "tests/lsp_neovim.lua").string();
  Run run =
      run_process({nvim->string(), "--headless", "--clean", "-c", "luafile " + script}, "", 120,
                  {{"ECGC", ecgc_binary()}, {"GRM", grm.string()}, {"RESULT", result.string()}});
  std::map<std::string, std::string> found = read_findings(result);
  fs::remove(result);
  INFO("nvim stderr: " << run.err);
  REQUIRE_FALSE(run.timed_out);
  CHECK(found["ok"] == "true");
  CHECK(found["error"].empty());
  CHECK(found["initialized"] == "true");
  CHECK(found["defect_reported"] == "true");
  CHECK(found["defect_line"] ==
        std::to_string(1 + static_cast<int>(position_of(slurp(grm), "construction CountNounType",
                                                        "subcase of Kernel")["line"])));
  CHECK(found["defect_cleared"] == "true");
  CHECK(found["jumped"] == "true");
  CHECK(found["definition_file"] == "general-meaning.grm");
  CHECK(found["definition_line"] == "schema Referent");
}
