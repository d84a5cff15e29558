#include "construe/table/table.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <bit>
#include <cerrno>
#include <cstring>

namespace construe {

// Fields are read in place, and the format is little-endian (docs/table-format.md).
static_assert(std::endian::native == std::endian::little, "the table format is little-endian");

struct Table::Storage {
  std::vector<std::byte> owned;
  void* map = nullptr;
  std::size_t map_size = 0;
  std::span<const std::byte> bytes() const {
    if (map) return {static_cast<const std::byte*>(map), map_size};
    return owned;
  }
  Storage() = default;
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;
  ~Storage() {
    if (map) ::munmap(map, map_size);
  }
};

namespace {

// The header's identity and size, read with pread before anything is mapped: a file that is
// not a table, or is larger than any table, is refused without mapping (and so without
// reading) a byte more. The full checks are validate()'s.
std::string check_header_first(int fd, std::uint64_t size) {
  if (size > format::kMaxFileSize) {
    return "is " + std::to_string(size) + " bytes; a table is at most " +
           std::to_string(format::kMaxFileSize) + " bytes";
  }
  format::Header h{};
  if (size < sizeof h) return "";  // validate() names the short file
  if (::pread(fd, &h, sizeof h, 0) != static_cast<ssize_t>(sizeof h))
    return std::string("cannot read the header: ") + std::strerror(errno);
  if (h.magic != format::kMagic) return "not a construction table (wrong magic bytes)";
  return "";
}

}  // namespace

Result<Table, Error> Table::open(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return Error{"cannot open table " + path + ": " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    int e = errno;
    ::close(fd);
    return Error{"cannot read table " + path + ": " + std::strerror(e)};
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{"table " + path + " is not a regular file"};
  }
  auto size = static_cast<std::size_t>(st.st_size);
  if (std::string e = check_header_first(fd, size); !e.empty()) {
    ::close(fd);
    return Error{path + ": " + e};
  }
  auto storage = std::make_shared<Storage>();
  if (size > 0) {
    // MAP_POPULATE: the checksum reads every page anyway; mapping them all in one call is
    // cheaper than a page fault per 64 KiB.
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {
      int e = errno;
      ::close(fd);
      return Error{"cannot map table " + path + ": " + std::strerror(e)};
    }
    storage->map = p;
    storage->map_size = size;
  }
  ::close(fd);
  std::span<const std::byte> bytes = storage->bytes();
  auto result = validate(std::move(storage), bytes);
  if (!result) return Error{path + ": " + result.error().message};
  return result;
}

Result<Table, Error> Table::from_bytes(std::vector<std::byte> bytes) {
  auto storage = std::make_shared<Storage>();
  storage->owned = std::move(bytes);
  std::span<const std::byte> view = storage->bytes();
  return validate(std::move(storage), view);
}

const format::Header& Table::header() const {
  return *reinterpret_cast<const format::Header*>(bytes_.data());
}

std::string_view Table::str(StringId id) const {
  if (id >= string_refs_.size()) return {};
  const format::StringRef& r = string_refs_[id];
  return {string_bytes_.data() + r.offset, r.length};
}

bool Table::subtype(TypeId sub, TypeId super) const {
  if (sub >= types_.size() || super >= types_.size()) return false;
  std::uint32_t l = types_[sub].lattice;
  if (l != types_[super].lattice) return false;
  const format::LatticeRecord& lr = lattices_[l];
  std::uint32_t i = super - lr.first_type;
  std::size_t word =
      lr.ancestors_begin + std::size_t{sub - lr.first_type} * lr.words_per_set + i / 64;
  return (ancestors_[word] >> (i % 64)) & 1u;
}

std::optional<TypeId> Table::find_type(format::Lattice l, std::string_view name) const {
  const format::LatticeRecord& lr = lattice(l);
  for (TypeId t = lr.first_type; t < lr.first_type + lr.count; ++t) {
    if (type_name(t) == name) return t;
  }
  return std::nullopt;
}

namespace {

// The first index in [0, n) whose key is not less than the searched one, by bisection on
// `less(i)`. Written out rather than std::lower_bound so that it stays in bounds even if a
// damaged table is not sorted (the loader checks indices, not order): a miss, never a crash.
template <class Less>
std::size_t first_not_less(std::size_t n, Less less) {
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    std::size_t mid = lo + (hi - lo) / 2;
    if (less(mid))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace

std::span<const format::OrthRecord> Table::orths(std::string_view word) const {
  std::size_t lo =
      first_not_less(orths_.size(), [&](std::size_t i) { return str(orths_[i].orth) < word; });
  std::size_t hi = lo;
  while (hi < orths_.size() && str(orths_[hi].orth) == word)
    ++hi;
  return orths_.subspan(lo, hi - lo);
}

const format::FormRecord* Table::form(std::string_view word) const {
  std::size_t i =
      first_not_less(forms_.size(), [&](std::size_t k) { return str(forms_[k].form) < word; });
  return i < forms_.size() && str(forms_[i].form) == word ? &forms_[i] : nullptr;
}

std::span<const format::LexEntryRecord> Table::entries(std::string_view lemma,
                                                       std::uint32_t inflection) const {
  auto matches = [&](std::size_t i) {
    return str(lex_entries_[i].lemma) == lemma && lex_entries_[i].inflection == inflection;
  };
  std::size_t lo = first_not_less(lex_entries_.size(), [&](std::size_t i) {
    std::string_view l = str(lex_entries_[i].lemma);
    return l < lemma || (l == lemma && lex_entries_[i].inflection < inflection);
  });
  std::size_t hi = lo;
  while (hi < lex_entries_.size() && matches(hi))
    ++hi;
  return lex_entries_.subspan(lo, hi - lo);
}

std::string_view section_name(format::SectionId id) {
  using S = format::SectionId;
  switch (id) {
    case S::StringRefs:
      return "string index";
    case S::StringBytes:
      return "string bytes";
    case S::Lattices:
      return "lattices";
    case S::Types:
      return "types";
    case S::TypeParents:
      return "type parents";
    case S::Ancestors:
      return "ancestor sets";
    case S::Schemas:
      return "schemas";
    case S::Roles:
      return "roles";
    case S::Constructions:
      return "constructions";
    case S::Constituents:
      return "constituents";
    case S::Nodes:
      return "feature-structure nodes";
    case S::Arcs:
      return "feature-structure arcs";
    case S::Fillers:
      return "fillers";
    case S::Projections:
      return "projections";
    case S::Predictions:
      return "predictions";
    case S::Orths:
      return "orths";
    case S::Forms:
      return "word forms";
    case S::Analyses:
      return "word-form analyses";
    case S::Inflections:
      return "inflections";
    case S::LexEntries:
      return "lexical entries";
    case S::Tokens:
      return "tokens";
    case S::ConstraintText:
      return "constraint texts";
    case S::Parameters:
      return "parameters";
    case S::Mappings:
      return "mappings";
    case S::Examples:
      return "example sentences";
    case S::Templates:
      return "templates";
    case S::Replies:
      return "replies";
    case S::TemplateSets:
      return "template set";
    case S::TemplateGroups:
      return "template groups";
    case S::TemplateFacts:
      return "template guards";
    case S::TemplateFields:
      return "template fields";
    case S::TemplateSources:
      return "template sources";
    case S::TemplateSkips:
      return "template skipped types";
    case S::TemplateMaps:
      return "template maps";
    case S::TemplateMapEntries:
      return "template map entries";
    case S::TemplateValues:
      return "template values";
  }
  return "unknown section";
}

}  // namespace construe
