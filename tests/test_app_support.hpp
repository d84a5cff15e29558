// The English robot table, opened once for the application tests.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>

#include "construe/table/table.hpp"

namespace construe::testing {

inline const Table& english_table() {
  static const Table t = [] {
    auto opened =
        Table::open((std::filesystem::path(CONSTRUE_BINARY_DIR) / "share/en-robot.ecgt").string());
    REQUIRE(opened);
    return std::move(opened).value();
  }();
  return t;
}

}  // namespace construe::testing
