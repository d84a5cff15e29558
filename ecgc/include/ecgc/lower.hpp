// Lowering: the resolved grammar into the bytes of a construction table (the format is
// runtime/include/construe/table_format.hpp, described in docs/table-format.md).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

struct TableSummary {
  std::size_t types = 0, schemas = 0, constructions = 0, nodes = 0, forms = 0, lex_entries = 0,
              strings = 0, bytes = 0;
};

// Builds the table. Problems found only now (a construction whose own constraints do not
// unify, too many constituents) are reported to `diags`; the table leaves such a
// construction without an instance, so the analyzer never builds it.
std::vector<std::byte> build_table(const Grammar& grammar, const Project& project,
                                   Diagnostics& diags, TableSummary& summary);

// Writes `bytes` to `path` through a temporary file in the same folder renamed into place, so
// that a failed write never leaves a partial table. Returns an error message or nothing.
std::optional<std::string> write_file_atomically(const std::string& path,
                                                 std::span<const std::byte> bytes);

}  // namespace ecgc
