// The loader's messages: each way a file can be wrong gets its own clear error, through
// Table::from_bytes and through Table::open (which names the file).
#include "test_table_support.hpp"

using namespace table_test;
using construe::Table;

namespace {

std::string error_of(std::vector<std::byte> bytes) {
  auto t = Table::from_bytes(std::move(bytes));
  return t ? std::string("(accepted)") : t.error().message;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("errors: an intact table loads", "[table][errors]") {
  const Built& b = built(tiny_prefs());
  CHECK(error_of(b.bytes) == "(accepted)");
  CHECK(header_of(b.bytes).file_size == b.bytes.size());
  CHECK(header_of(b.bytes).checksum == construe::table_checksum(b.bytes));
}

TEST_CASE("errors: wrong magic bytes", "[table][errors]") {
  std::vector<std::byte> bytes = built(tiny_prefs()).bytes;
  bytes[3] = std::byte{'X'};
  CHECK(error_of(bytes) == "not a construction table (wrong magic bytes)");
  CHECK(has(error_of(std::vector<std::byte>(100, std::byte{0})), "wrong magic"));
  CHECK(has(error_of({}), "shorter than the table header"));
}

TEST_CASE("errors: a table of another format version", "[table][errors]") {
  std::vector<std::byte> bytes = built(tiny_prefs()).bytes;
  const std::uint32_t other = fmt::kFormatVersion + 1;
  write_at(bytes, offsetof(fmt::Header, format_version), other);
  CHECK(error_of(bytes) ==
        "table was built by format " + std::to_string(other) + ", this runtime reads format " +
            std::to_string(fmt::kFormatVersion) + "; rebuild it with ecgc build");
  write_at(bytes, offsetof(fmt::Header, format_version), std::uint32_t{0});
  CHECK(has(error_of(bytes), "table was built by format 0, this runtime reads format"));
}

TEST_CASE("errors: a truncated table names the section that does not fit", "[table][errors]") {
  const std::vector<std::byte>& full = built(tiny_prefs()).bytes;
  for (fmt::SectionId id :
       {fmt::SectionId::Types, fmt::SectionId::Constructions, fmt::SectionId::Forms,
        fmt::SectionId::LexEntries, fmt::SectionId::Parameters}) {
    fmt::SectionEntry e = section_of(full, id);
    REQUIRE(e.count > 0);
    // Cut inside the section's last record.
    std::vector<std::byte> bytes(
        full.begin(),
        full.begin() + static_cast<std::ptrdiff_t>(e.offset + e.count * e.record_size - 1));
    std::string expected =
        "table is truncated at section '" + std::string(construe::section_name(id)) + "'";
    INFO(error_of(bytes));
    CHECK(has(error_of(bytes), expected));
    CHECK(has(error_of(bytes), "(" + std::to_string(bytes.size()) + " of " +
                                   std::to_string(full.size()) + " bytes)"));
  }
  CHECK(construe::section_name(fmt::SectionId::LexEntries) == "lexical entries");
  std::vector<std::byte> in_directory(full.begin(), full.begin() + 100);
  CHECK(has(error_of(in_directory), "table is truncated in its section directory"));
}

TEST_CASE("errors: a checksum mismatch", "[table][errors]") {
  std::vector<std::byte> bytes = built(tiny_prefs()).bytes;
  bytes[bytes.size() / 2] ^= std::byte{0x10};
  std::string e = error_of(bytes);
  CHECK(has(e, "checksum mismatch (stored "));
  CHECK(has(e, "the file is corrupted; rebuild it with ecgc build"));
}

TEST_CASE("errors: trailing garbage", "[table][errors]") {
  std::vector<std::byte> bytes = built(tiny_prefs()).bytes;
  const std::size_t size = bytes.size();
  bytes.resize(size + 5, std::byte{0});
  CHECK(error_of(bytes) ==
        "table has 5 bytes of trailing garbage after its end at byte " + std::to_string(size));
}

TEST_CASE("errors: structural damage behind a valid checksum", "[table][errors]") {
  const std::vector<std::byte>& good = built(tiny_prefs()).bytes;
  auto damaged = [&](auto change) {
    std::vector<std::byte> bytes = good;
    change(bytes);
    rechecksum(bytes);
    return error_of(bytes);
  };
  CHECK(has(damaged([](std::vector<std::byte>& b) {
              auto at = record_offset(b, fmt::SectionId::StringRefs, 0);
              write_at(b, at + offsetof(fmt::StringRef, length), std::uint32_t{1} << 30);
            }),
            "table section 'string index' is invalid: a string lies outside the string bytes"));
  CHECK(has(damaged([](std::vector<std::byte>& b) {
              auto at = record_offset(b, fmt::SectionId::Constructions, 3);
              write_at(b, at + offsetof(fmt::ConstructionRecord, constituents_begin),
                       std::uint32_t{1000});
            }),
            "table section 'constructions' is invalid"));
  CHECK(has(damaged([](std::vector<std::byte>& b) {
              auto at = record_offset(b, fmt::SectionId::Arcs, 0);
              write_at(b, at + offsetof(fmt::ArcRecord, target), std::uint32_t{100000});
            }),
            "feature structures overlap or leave their nodes"));
  CHECK(has(damaged([](std::vector<std::byte>& b) {
              auto at = record_offset(b, fmt::SectionId::Forms, 0);
              write_at(b, at + offsetof(fmt::FormRecord, analyses_count), std::uint32_t{1000});
            }),
            "table section 'word forms' is invalid"));
  CHECK(has(damaged([](std::vector<std::byte>& b) {
              std::size_t at =
                  sizeof(fmt::Header) +
                  (static_cast<std::size_t>(fmt::SectionId::Nodes) - 1) * sizeof(fmt::SectionEntry);
              write_at(b, at + offsetof(fmt::SectionEntry, record_size), std::uint32_t{12});
            }),
            "table section 'feature-structure nodes' has records of 12 bytes, expected 16"));
  CHECK(has(damaged([](std::vector<std::byte>& b) {
              auto at = record_offset(b, fmt::SectionId::Parameters, 0);
              write_at(b, at + offsetof(fmt::ParametersRecord, beam_size), std::int32_t{0});
            }),
            "table section 'parameters' is invalid"));
}

TEST_CASE("errors: Table::open names the file", "[table][errors]") {
  std::string dir = scratch_dir("errors-open");
  auto missing = Table::open(dir + "/missing.ecgt");
  REQUIRE_FALSE(missing);
  CHECK(has(missing.error().message, "cannot open table " + dir + "/missing.ecgt"));
  auto folder = Table::open(dir);
  REQUIRE_FALSE(folder);
  CHECK(has(folder.error().message, "is not a regular file"));

  std::vector<std::byte> bytes = built(tiny_prefs()).bytes;
  bytes[bytes.size() - 1] ^= std::byte{1};
  write_file(dir + "/bad.ecgt", bytes);
  auto bad = Table::open(dir + "/bad.ecgt");
  REQUIRE_FALSE(bad);
  CHECK(has(bad.error().message, dir + "/bad.ecgt: checksum mismatch"));
  write_file(dir + "/empty.ecgt", {});
  auto empty = Table::open(dir + "/empty.ecgt");
  REQUIRE_FALSE(empty);
  CHECK(has(empty.error().message, "0 bytes is shorter than the table header"));
}
