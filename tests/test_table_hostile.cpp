// Hostile table files: no single changed byte of a real table (compRobots) is accepted by the
// loader, `ecgc dump` or `ecg analyze` (the checksum covers the whole header but its own
// field); files that are not tables are refused before they are mapped: a FIFO at once
// (not after waiting for a writer), a file over the size limit, one without the magic.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <fstream>

#include "construe/table/table.hpp"
#include "construe/table_format.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"
#include "ecgc/lower.hpp"
#include "test_hostile_support.hpp"

namespace fmt = construe::format;
using construe::Table;
using hostile::fs::path;

namespace {

const std::string kCompRobots = std::string(CONSTRUE_BINARY_DIR) + "/tests/compRobots.ecgt";
constexpr std::size_t kDirectoryEnd =
    sizeof(fmt::Header) + std::size_t{fmt::kSectionCount} * sizeof(fmt::SectionEntry);

std::vector<std::byte> bytes_of(const std::string& file) {
  const std::string text = hostile::slurp(file);
  std::vector<std::byte> out(text.size());
  std::memcpy(out.data(), text.data(), text.size());
  return out;
}

void write_bytes(const path& file, const std::vector<std::byte>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// Positions whose change is accepted when each byte of [begin, end) in steps of `step` is
// changed in turn.
std::vector<std::size_t> accepted_flips(const std::vector<std::byte>& good, std::size_t begin,
                                        std::size_t end, std::size_t step) {
  std::vector<std::size_t> accepted;
  for (std::size_t i = begin; i < end; i += step) {
    std::vector<std::byte> bytes = good;
    bytes[i] ^= std::byte{0xff};
    if (Table::from_bytes(std::move(bytes))) accepted.push_back(i);
  }
  return accepted;
}

}  // namespace

TEST_CASE("no single changed byte of the compRobots table is accepted", "[table][hostile]") {
  if (!hostile::fs::exists(kCompRobots)) {
    WARN("skipped: " << kCompRobots << " is not built (../shared/ecg-grammars is absent)");
    return;
  }
  const std::vector<std::byte> good = bytes_of(kCompRobots);
  REQUIRE(Table::from_bytes(good));
  // Every byte of the header and the section directory, each field's every byte included
  // (source_hash and reserved were unchecked in format 1) ...
  CHECK(accepted_flips(good, 0, kDirectoryEnd, 1).empty());
  // ... and bytes throughout the sections, the last one included.
  CHECK(accepted_flips(good, kDirectoryEnd, good.size(), 4093).empty());
  CHECK(accepted_flips(good, good.size() - 1, good.size(), 1).empty());
}

TEST_CASE("ecgc dump and ecg analyze refuse a table with any header field changed",
          "[table][hostile]") {
  if (!hostile::fs::exists(kCompRobots)) {
    WARN("skipped: " << kCompRobots << " is not built (../shared/ecg-grammars is absent)");
    return;
  }
  const std::vector<std::byte> good = bytes_of(kCompRobots);
  const path dir = hostile::scratch("header_fields");
  const path bad = dir / "bad.ecgt";
  // One byte of every header field, one of the directory and one of a section.
  for (const std::size_t at :
       {offsetof(fmt::Header, magic) + 3, offsetof(fmt::Header, format_version),
        offsetof(fmt::Header, header_size), offsetof(fmt::Header, file_size) + 5,
        offsetof(fmt::Header, checksum) + 7, offsetof(fmt::Header, source_hash),
        offsetof(fmt::Header, source_hash) + 7, offsetof(fmt::Header, section_count) + 2,
        offsetof(fmt::Header, reserved), offsetof(fmt::Header, reserved) + 3,
        sizeof(fmt::Header) + 9, good.size() / 2}) {
    INFO("byte " << at);
    std::vector<std::byte> bytes = good;
    bytes[at] ^= std::byte{0x01};
    write_bytes(bad, bytes);
    const hostile::Ran dump =
        hostile::run({hostile::binary("ecgc").string(), "dump", bad.string()});
    CHECK(dump.status != -1);
    CHECK(dump.status != 0);
    CHECK(dump.err.find(bad.string()) != std::string::npos);
    const hostile::Ran analyze = hostile::run(
        {hostile::binary("ecg").string(), "analyze", "-t", bad.string(), "Robot1, move north!"});
    CHECK(analyze.status != -1);
    CHECK(analyze.status == 2);
    CHECK(analyze.out.empty());
  }
  hostile::fs::remove_all(dir);
}

TEST_CASE("a FIFO given as the table is refused at once", "[table][hostile]") {
  const path dir = hostile::scratch("fifo");
  const path fifo = dir / "table.ecgt";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // Before, open() waited for a writer that never comes: the test would hang.
  auto t = Table::open(fifo.string());
  REQUIRE_FALSE(t);
  CHECK(t.error().message == "table " + fifo.string() + " is not a regular file");
  const hostile::Ran r =
      hostile::run({hostile::binary("ecg").string(), "analyze", "-t", fifo.string(), "hello"});
  CHECK(r.status == 2);
  CHECK(r.err.find("is not a regular file") != std::string::npos);
  hostile::fs::remove_all(dir);
}

TEST_CASE("a table file over the size limit is refused before it is mapped", "[table][hostile]") {
  const path dir = hostile::scratch("huge");
  const path huge = dir / "huge.ecgt";
  std::ofstream(huge.string()).close();
  // Sparse: 2 GiB on paper, no blocks on disk. Mapping and hashing it took seconds and
  // gigabytes before the magic was even looked at.
  hostile::fs::resize_file(huge, std::uint64_t{1} << 31);
  auto t = Table::open(huge.string());
  REQUIRE_FALSE(t);
  CHECK(t.error().message == huge.string() + ": is 2147483648 bytes; a table is at most " +
                                 std::to_string(fmt::kMaxFileSize) + " bytes");
  // Under the limit but not a table: the magic is read first, alone.
  const path zeros = dir / "zeros.ecgt";
  std::ofstream(zeros.string()).close();
  hostile::fs::resize_file(zeros, std::uint64_t{200} << 20);
  auto z = Table::open(zeros.string());
  REQUIRE_FALSE(z);
  CHECK(z.error().message == zeros.string() + ": not a construction table (wrong magic bytes)");
  hostile::fs::remove_all(dir);
}

TEST_CASE("a table with empty sections, as the writer makes it, loads", "[table][hostile]") {
  // Found by fuzz_grammar: an empty project resolves without an error, and the writer gave
  // the sections nothing was written to (schemas, constructions, nodes) a record size of 1,
  // which the loader refuses.
  ecgc::Project project;
  ecgc::Diagnostics diags;
  const ecgc::Grammar grammar = ecgc::resolve(project, diags);
  REQUIRE_FALSE(diags.has_errors());
  ecgc::TableSummary summary;
  std::vector<std::byte> bytes = ecgc::build_table(grammar, project, diags, summary);
  REQUIRE_FALSE(diags.has_errors());
  auto table = Table::from_bytes(std::move(bytes));
  INFO((table ? std::string() : table.error().message));
  REQUIRE(table);
  CHECK(table.value().constructions().empty());
}
