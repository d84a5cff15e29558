// The lint catalogue: every diagnostic ecgc can emit has a stable id listed here, with its
// severity and a one-line summary. docs/lint.md documents each with a bad example.
#pragma once

#include <span>
#include <string_view>

#include "ecgc/diagnostic.hpp"

namespace ecgc {

struct CheckInfo {
  std::string_view id;
  Severity severity;
  std::string_view summary;
  // A warning for input the ICSI reader accepts and ecgc reads as it does; `--strict` makes
  // these errors again.
  bool icsi_tolerates = false;
};

// All checks, sorted by id.
std::span<const CheckInfo> check_catalogue();
// The entry for `id`, or nullptr for an id that is not in the catalogue.
const CheckInfo* find_check(std::string_view id);

}  // namespace ecgc
