// Serialises the sections of a construction table (runtime/include/construe/table_format.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "construe/table_format.hpp"

namespace ecgc {

class TableWriter {
 public:
  TableWriter();
  // The StringId of `s`, adding it on first use.
  std::uint32_t intern(std::string_view s);
  std::uint32_t string_count() const { return static_cast<std::uint32_t>(refs_.size()); }

  template <class T>
  std::uint32_t add(construe::format::SectionId id, const T& record) {
    Section& s = section(id, sizeof(T));
    const auto* p = reinterpret_cast<const std::byte*>(&record);
    s.bytes.insert(s.bytes.end(), p, p + sizeof(T));
    return static_cast<std::uint32_t>(s.count++);
  }
  std::uint32_t count(construe::format::SectionId id) const {
    return static_cast<std::uint32_t>(sections_[static_cast<std::size_t>(id)].count);
  }
  // Declares a section that may stay empty, with its record size.
  void declare(construe::format::SectionId id, std::uint32_t record_size) {
    section(id, record_size);
  }

  // The whole file: header, directory, sections; checksum filled in.
  std::vector<std::byte> finish(std::uint64_t source_hash);

 private:
  struct Section {
    std::vector<std::byte> bytes;
    std::uint64_t count = 0;
    std::uint32_t record_size = 0;
  };
  Section& section(construe::format::SectionId id, std::size_t record_size);

  std::array<Section, construe::format::kSectionCount + 1> sections_;
  std::unordered_map<std::string, std::uint32_t> strings_;
  std::vector<construe::format::StringRef> refs_;
  std::string bytes_;
};

}  // namespace ecgc
