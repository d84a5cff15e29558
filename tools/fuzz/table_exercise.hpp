// Reads everything a validated table can reach through its accessors, following every
// index the way a client would (types and their parents and subtype tests, schemas and
// roles, constructions with their constituents, filler and prediction sets, projections and
// feature structures, the lexicon's lookups, the parameters). Shared by the corruption test
// (tests/test_table_corruption.cpp) and the loader's fuzz target: whatever Table accepts
// must survive this under ASan/UBSan.
#pragma once

#include <cstdint>

#include "construe/table/table.hpp"

namespace construe::fuzz {

// Returns a digest of what it read, so that the compiler cannot drop the reads.
std::uint64_t exercise_table(const Table& t);

}  // namespace construe::fuzz
