// Replies in words for solver tests: the solver says what it did (Outcome::said), the
// grammar's reply file words it. These use the compiled English and Spanish grammars.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "construe/reply/reply.hpp"
#include "construe/solver/solver.hpp"
#include "construe/specializer/specializer.hpp"
#include "construe/table/table.hpp"

namespace construe::testing {

inline reply::Replies replies_of(const std::string& grammar) {
  auto table = Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/" + grammar + ".ecgt");
  REQUIRE(table.has_value());
  return reply::load_replies(table.value());
}

inline const reply::Replies& english() {
  static const reply::Replies r = replies_of("en-robot");
  return r;
}

inline const reply::Replies& spanish() {
  static const reply::Replies r = replies_of("es-robot");
  return r;
}

// The robot task's units of distance, from the English grammar's templates.
inline const request::Units& robot_units() {
  static const request::Units units = [] {
    static const auto table =
        Table::open(std::string(CONSTRUE_BINARY_DIR) + "/share/en-robot.ecgt");
    REQUIRE(table.has_value());
    auto specializer = Specializer::create(table.value());
    REQUIRE(specializer.has_value());
    return specializer.value().task().units;
  }();
  return units;
}

// The outcome with its reply worded (in English unless told otherwise).
inline solver::Outcome worded(solver::Outcome o, const reply::Replies& r = english()) {
  o.reply = reply::render(r, o.said);
  return o;
}

}  // namespace construe::testing
