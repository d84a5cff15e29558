// Files in tests: reading one whole, writing one, and a scratch folder of a test's own.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>

namespace test_support {

// The file's bytes, or "" when it cannot be read (the test's assertions then say what).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

// A fresh folder under the system temporary folder, removed with its contents. Its name
// holds the process id and a random part: ctest runs test cases as parallel processes.
class TempDir {
 public:
  explicit TempDir(std::string_view what = "test") {
    static std::atomic<int> serial{0};
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("construe-test-" + std::to_string(::getpid()) + "-" + std::to_string(++serial) + "-" +
             std::to_string(rd()) + "-" + std::string(what));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& relative) const { return (path_ / relative).string(); }

  // Writes `text` to `relative` (making its folders); returns the file's path.
  std::string write(const std::string& relative, const std::string& text) const {
    const std::filesystem::path p = path_ / relative;
    std::filesystem::create_directories(p.parent_path());
    write_file(p, text);
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

}  // namespace test_support
