// The game model stands alone: no file of apps/solitaire includes a header of the front end,
// the robot's world or solver, or another application; its CMake target links none of them.
#include <boost/filesystem.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "test_solitaire_support.hpp"

namespace fs = boost::filesystem;

namespace {

const fs::path kApp = fs::path(CONSTRUE_SOURCE_DIR) / "apps" / "solitaire";

std::string read_all(const fs::path& p) {
  std::ifstream in(p.string(), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("solitaire layering: only its own headers and the project's Result type", "[solitaire]") {
  const std::regex include_line(R"(#\s*include\s*"([^"]+)\")");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kApp)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp") continue;
    ++files;
    const std::string text = read_all(e.path());
    for (std::sregex_iterator it(text.begin(), text.end(), include_line), end; it != end; ++it) {
      const std::string header = (*it)[1].str();
      INFO(e.path().string() << " includes " << header);
      CHECK((header.rfind("construe/solitaire/", 0) == 0 || header == "construe/result.hpp"));
    }
  }
  CHECK(files >= 10);
}

TEST_CASE("solitaire layering: the library links no runtime stage", "[solitaire]") {
  const std::string cmake = read_all(kApp / "CMakeLists.txt");
  const std::regex link(R"(target_link_libraries\s*\(\s*construe_solitaire([^)]*)\))");
  std::smatch m;
  REQUIRE(std::regex_search(cmake, m, link));
  std::istringstream words(m[1].str());
  for (std::string word; words >> word;) {
    INFO("construe_solitaire links " << word);
    CHECK((word == "PUBLIC" || word == "PRIVATE" || word == "construe_format" ||
           word == "construe_warnings" || word.find("::") != std::string::npos));
  }
}
