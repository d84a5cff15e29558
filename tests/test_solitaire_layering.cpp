// The game model stands alone: no file of its library (construe_solitaire) includes a header
// of the front end, the robot's world or solver, or an application; its CMake target links
// none of them. The solitaire application beside it includes nothing of the robot.
#include <algorithm>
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

// The model's files: the sources its CMake target lists and the headers they declare.
std::vector<fs::path> model_files() {
  const std::string cmake = read_all(kApp / "CMakeLists.txt");
  const std::regex target(R"(add_library\s*\(\s*construe_solitaire\s+STATIC([^)]*)\))");
  std::smatch m;
  REQUIRE(std::regex_search(cmake, m, target));
  std::vector<fs::path> out;
  std::istringstream sources(m[1].str());
  for (std::string source; sources >> source;)
    out.push_back(kApp / source);
  for (const char* header : {"klondike.hpp", "picture.hpp", "state_json.hpp"})
    out.push_back(kApp / "include" / "construe" / "solitaire" / header);
  return out;
}

std::vector<std::string> includes(const fs::path& file) {
  const std::regex include_line(R"(#\s*include\s*"([^"]+)\")");
  const std::string text = read_all(file);
  std::vector<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), include_line), end; it != end; ++it)
    out.push_back((*it)[1].str());
  return out;
}

}  // namespace

TEST_CASE("solitaire layering: only its own headers and the project's Result type", "[solitaire]") {
  const std::vector<fs::path> files = model_files();
  CHECK(files.size() >= 10);
  for (const fs::path& file : files) {
    REQUIRE(fs::exists(file));
    for (const std::string& header : includes(file)) {
      INFO(file.string() << " includes " << header);
      CHECK((header.rfind("construe/solitaire/", 0) == 0 || header == "construe/result.hpp"));
    }
  }
}

TEST_CASE("solitaire layering: the application includes no robot, world or solver header",
          "[solitaire]") {
  const std::vector<fs::path> model = model_files();
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kApp)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp") continue;
    if (std::find(model.begin(), model.end(), e.path()) != model.end()) continue;
    ++files;
    for (const std::string& header : includes(e.path())) {
      INFO(e.path().string() << " includes " << header);
      CHECK(header.rfind("construe/robot/", 0) != 0);
      CHECK(header.rfind("construe/world/", 0) != 0);
      CHECK(header.rfind("construe/solver/", 0) != 0);
    }
  }
  CHECK(files >= 5);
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
