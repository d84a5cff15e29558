#include "table/table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace construe {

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

Result<Table, Error> Table::open(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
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
  auto storage = std::make_shared<Storage>();
  auto size = static_cast<std::size_t>(st.st_size);
  if (size > 0) {
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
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
  std::size_t word = lr.ancestors_begin + std::size_t{sub - lr.first_type} * lr.words_per_set + i / 64;
  return (ancestors_[word] >> (i % 64)) & 1u;
}

std::optional<TypeId> Table::find_type(format::Lattice l, std::string_view name) const {
  const format::LatticeRecord& lr = lattice(l);
  for (TypeId t = lr.first_type; t < lr.first_type + lr.count; ++t) {
    if (type_name(t) == name) return t;
  }
  return std::nullopt;
}

std::span<const format::OrthRecord> Table::orths(std::string_view word) const {
  auto less = [&](const format::OrthRecord& a, std::string_view w) { return str(a.orth) < w; };
  auto greater = [&](std::string_view w, const format::OrthRecord& a) { return w < str(a.orth); };
  auto lo = std::lower_bound(orths_.begin(), orths_.end(), word, less);
  auto hi = std::upper_bound(lo, orths_.end(), word, greater);
  return {lo, hi};
}

const format::FormRecord* Table::form(std::string_view word) const {
  auto it = std::lower_bound(forms_.begin(), forms_.end(), word,
                             [&](const format::FormRecord& f, std::string_view w) {
                               return str(f.form) < w;
                             });
  return it != forms_.end() && str(it->form) == word ? &*it : nullptr;
}

std::span<const format::LexEntryRecord> Table::entries(std::string_view lemma,
                                                       std::uint32_t inflection) const {
  auto key_less = [&](const format::LexEntryRecord& e, std::pair<std::string_view, std::uint32_t> k) {
    std::string_view l = str(e.lemma);
    return l < k.first || (l == k.first && e.inflection < k.second);
  };
  auto key_greater = [&](std::pair<std::string_view, std::uint32_t> k, const format::LexEntryRecord& e) {
    std::string_view l = str(e.lemma);
    return k.first < l || (k.first == l && k.second < e.inflection);
  };
  std::pair<std::string_view, std::uint32_t> key{lemma, inflection};
  auto lo = std::lower_bound(lex_entries_.begin(), lex_entries_.end(), key, key_less);
  auto hi = std::upper_bound(lo, lex_entries_.end(), key, key_greater);
  return {lo, hi};
}

std::string_view section_name(format::SectionId id) {
  using S = format::SectionId;
  switch (id) {
    case S::StringRefs: return "string index";
    case S::StringBytes: return "string bytes";
    case S::Lattices: return "lattices";
    case S::Types: return "types";
    case S::TypeParents: return "type parents";
    case S::Ancestors: return "ancestor sets";
    case S::Schemas: return "schemas";
    case S::Roles: return "roles";
    case S::Constructions: return "constructions";
    case S::Constituents: return "constituents";
    case S::Nodes: return "feature-structure nodes";
    case S::Arcs: return "feature-structure arcs";
    case S::Fillers: return "fillers";
    case S::Projections: return "projections";
    case S::Predictions: return "predictions";
    case S::Orths: return "orths";
    case S::Forms: return "word forms";
    case S::Analyses: return "word-form analyses";
    case S::Inflections: return "inflections";
    case S::LexEntries: return "lexical entries";
    case S::Tokens: return "tokens";
    case S::ConstraintText: return "constraint texts";
    case S::Parameters: return "parameters";
    case S::Mappings: return "mappings";
    case S::Examples: return "example sentences";
    case S::Templates: return "templates";
  }
  return "unknown section";
}

}  // namespace construe
