// Corruption: every single-byte change and every truncation of a small table is either
// accepted or rejected with an error, never a crash; and whatever is accepted can be read
// through every accessor (construe::fuzz::exercise_table) without leaving the table. Run
// once under -DCONSTRUE_SANITIZE=ON to make "never a crash" mean "no ASan/UBSan report";
// the test is built with checked spans (_GLIBCXX_ASSERTIONS) in any build.
//
// As is, the checksum rejects nearly every change, so each pass is repeated with the
// checksum recomputed after the change: then the structural validation behind it decides.
#include "table_exercise.hpp"
#include "test_table_support.hpp"

using namespace table_test;
using construe::Table;

namespace {

struct Tally {
  std::size_t accepted = 0, rejected = 0;
  std::vector<std::size_t> accepted_at;  // byte positions whose change was accepted
  std::set<std::string> messages;  // the distinct errors without their details, for the report
};

void try_bytes(std::vector<std::byte> bytes, Tally& tally) {
  auto t = Table::from_bytes(std::move(bytes));
  if (!t) {
    ++tally.rejected;
    CHECK_FALSE(t.error().message.empty());
    const std::string& m = t.error().message;
    tally.messages.insert(
        m.substr(0, std::min({m.find(':'), m.find(" ("), m.find_first_of("0123456789")})));
    return;
  }
  ++tally.accepted;
  construe::fuzz::exercise_table(t.value());
}

// Changes every byte in turn with `change` (a few byte values per position for the passes
// behind the checksum: 0xff reaches far, 0x01 and 0x80 change an index by a little or a lot).
Tally flip_every_byte(const std::vector<std::byte>& good, bool fix_checksum, std::byte mask) {
  Tally tally;
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::vector<std::byte> bytes = good;
    bytes[i] ^= mask;
    if (fix_checksum) rechecksum(bytes);
    std::size_t before = tally.accepted;
    try_bytes(std::move(bytes), tally);
    if (tally.accepted != before) tally.accepted_at.push_back(i);
  }
  return tally;
}

Tally truncate_at_every_length(const std::vector<std::byte>& good, bool fix_checksum) {
  Tally tally;
  for (std::size_t n = 0; n < good.size(); ++n) {
    std::vector<std::byte> bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    if (fix_checksum) {
      // Make the header agree with the shorter file, so that the sections decide.
      if (bytes.size() >= sizeof(fmt::Header))
        write_at(bytes, offsetof(fmt::Header, file_size), std::uint64_t{n});
      rechecksum(bytes);
    }
    try_bytes(std::move(bytes), tally);
  }
  return tally;
}

void report(const char* what, const Tally& t) {
  std::string kinds;
  for (const std::string& m : t.messages)
    kinds += "\n    " + m;
  WARN(what << ": " << t.accepted << " accepted, " << t.rejected << " rejected; errors:" << kinds);
}

}  // namespace

TEST_CASE("corruption: the intact table passes the exercise", "[table][corruption]") {
  const Built& b = built(tiny_prefs());
  Table t = load(b.bytes);
  CHECK(construe::fuzz::exercise_table(t) == construe::fuzz::exercise_table(load(b.bytes)));
  CHECK(b.bytes.size() < 16 * 1024);  // small enough to corrupt byte by byte in seconds
}

TEST_CASE("corruption: every byte changed, checksum as stored", "[table][corruption]") {
  const std::vector<std::byte>& good = built(tiny_prefs()).bytes;
  Tally t = flip_every_byte(good, false, std::byte{0xff});
  report("flips", t);
  CHECK(t.accepted + t.rejected == good.size());
  // The checksum covers every byte but its own, and its own bytes are compared with the
  // rest: no byte may change, the source hash and `reserved` included.
  CHECK(t.accepted_at.empty());
  CHECK(std::any_of(t.messages.begin(), t.messages.end(),
                    [](const std::string& m) { return m.rfind("checksum mismatch", 0) == 0; }));
}

TEST_CASE("corruption: every byte changed, checksum recomputed", "[table][corruption]") {
  const std::vector<std::byte>& good = built(tiny_prefs()).bytes;
  for (std::byte mask : {std::byte{0xff}, std::byte{0x01}, std::byte{0x80}}) {
    Tally t = flip_every_byte(good, true, mask);
    report(mask == std::byte{0xff}   ? "flips 0xff behind the checksum"
           : mask == std::byte{0x01} ? "flips 0x01 behind the checksum"
                                     : "flips 0x80 behind the checksum",
           t);
    CHECK(t.accepted + t.rejected == good.size());
    // Both outcomes happen: the structure checks reject index damage, and string bytes,
    // costs and flags are legitimately free to change.
    CHECK(t.accepted > 0);
    CHECK(t.rejected > 0);
    CHECK(std::none_of(t.messages.begin(), t.messages.end(),
                       [](const std::string& m) { return m.rfind("checksum mismatch", 0) == 0; }));
  }
}

TEST_CASE("corruption: truncated at every length", "[table][corruption]") {
  const std::vector<std::byte>& good = built(tiny_prefs()).bytes;
  Tally as_is = truncate_at_every_length(good, false);
  report("truncations", as_is);
  CHECK(as_is.accepted == 0);
  CHECK(as_is.rejected == good.size());
  Tally fixed = truncate_at_every_length(good, true);
  report("truncations with header and checksum made to agree", fixed);
  CHECK(fixed.accepted == 0);  // every section must fit, and the last one ends at the end
  CHECK(fixed.rejected == good.size());
}
