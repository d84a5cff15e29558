// libFuzzer target for the table loader: the input is a table file. Its checksum and file
// size are rewritten to fit the input first, so that mutations reach the section checks
// behind them (the checksum and size checks have their own tests). Whatever the loader
// accepts is then read through every accessor (table_exercise.cpp): accepting must mean
// safe to read. Seeds: tools/fuzz/corpus/table. docs/fuzzing.md says how to run it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "construe/table/table.hpp"
#include "table_exercise.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fmt = construe::format;
  std::vector<std::byte> bytes(size);
  if (size != 0) std::memcpy(bytes.data(), data, size);
  if (size >= sizeof(fmt::Header)) {
    const std::uint64_t file_size = size;
    std::memcpy(bytes.data() + offsetof(fmt::Header, file_size), &file_size, sizeof file_size);
    const std::uint64_t sum = construe::table_checksum(bytes);
    std::memcpy(bytes.data() + offsetof(fmt::Header, checksum), &sum, sizeof sum);
  }
  auto table = construe::Table::from_bytes(std::move(bytes));
  if (table) construe::fuzz::exercise_table(table.value());
  return 0;
}
