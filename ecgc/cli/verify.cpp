#include "verify.hpp"

#include <chrono>
#include <iostream>

#include "construe/table/table.hpp"
#include "verify/verify.hpp"

namespace ecgc::cli {

bool verify_table(const std::string& path, const Grammar& grammar, const Project& project) {
  auto t0 = std::chrono::steady_clock::now();
  auto table = construe::Table::open(path);
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!table) {
    std::cerr << "ecgc build --verify: " << table.error().message << '\n';
    return false;
  }
  std::vector<std::string> diffs = compare_with_table(grammar, project, table.value());
  for (const std::string& d : diffs)
    std::cerr << "ecgc build --verify: " << d << '\n';
  if (!diffs.empty()) return false;
  std::cout << "verified: the runtime opened " << path << " in " << ms
            << " ms and it matches the grammar\n";
  return true;
}

}  // namespace ecgc::cli
