#include "table_writer.hpp"

#include <xxhash.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace ecgc {

namespace fmt = construe::format;

TableWriter::TableWriter() {
  for (std::uint32_t id = 1; id <= fmt::kSectionCount; ++id) {
    sections_[id].record_size = 0;
  }
}

TableWriter::Section& TableWriter::section(fmt::SectionId id, std::size_t record_size) {
  auto i = static_cast<std::size_t>(id);
  Section& s = sections_.at(i);
  if (s.record_size == 0) s.record_size = static_cast<std::uint32_t>(record_size);
  if (s.record_size != record_size) throw std::logic_error("mixed record sizes in a section");
  return s;
}

std::uint32_t TableWriter::intern(std::string_view s) {
  auto [it, fresh] = strings_.try_emplace(std::string(s), static_cast<std::uint32_t>(refs_.size()));
  if (fresh) {
    refs_.push_back(fmt::StringRef{static_cast<std::uint32_t>(bytes_.size()),
                                   static_cast<std::uint32_t>(s.size())});
    bytes_.append(s);
  }
  return it->second;
}

std::vector<std::byte> TableWriter::finish(std::uint64_t source_hash) {
  for (const fmt::StringRef& r : refs_)
    add(fmt::SectionId::StringRefs, r);
  declare(fmt::SectionId::StringBytes, 1);
  {
    Section& s = sections_[static_cast<std::size_t>(fmt::SectionId::StringBytes)];
    const auto* p = reinterpret_cast<const std::byte*>(bytes_.data());
    s.bytes.assign(p, p + bytes_.size());
    s.count = bytes_.size();
  }
  for (std::uint32_t id = 1; id <= fmt::kSectionCount; ++id) {
    if (sections_[id].record_size == 0) sections_[id].record_size = 1;
  }
  auto align = [](std::uint64_t x) {
    return (x + fmt::kAlignment - 1) / fmt::kAlignment * fmt::kAlignment;
  };
  std::uint64_t offset =
      align(sizeof(fmt::Header) + fmt::kSectionCount * sizeof(fmt::SectionEntry));
  std::vector<fmt::SectionEntry> directory;
  for (std::uint32_t id = 1; id <= fmt::kSectionCount; ++id) {
    const Section& s = sections_[id];
    directory.push_back(fmt::SectionEntry{id, s.record_size, offset, s.count});
    offset = align(offset + s.bytes.size());
  }
  std::vector<std::byte> out(offset, std::byte{0});
  std::memcpy(out.data() + sizeof(fmt::Header), directory.data(),
              directory.size() * sizeof(fmt::SectionEntry));
  for (std::uint32_t id = 1; id <= fmt::kSectionCount; ++id) {
    const Section& s = sections_[id];
    if (!s.bytes.empty()) {
      std::memcpy(out.data() + directory[id - 1].offset, s.bytes.data(), s.bytes.size());
    }
  }
  fmt::Header h{};
  h.magic = fmt::kMagic;
  h.format_version = fmt::kFormatVersion;
  h.header_size = sizeof(fmt::Header);
  h.file_size = out.size();
  h.source_hash = source_hash;
  h.section_count = fmt::kSectionCount;
  h.checksum = 0;
  std::memcpy(out.data(), &h, sizeof h);
  // table_format.hpp: every byte but the checksum's own, the header's first bytes as seed.
  const XXH64_hash_t seed = XXH3_64bits(out.data(), fmt::kChecksumSeedBytes);
  h.checksum = XXH3_64bits_withSeed(out.data() + fmt::kChecksumBodyStart,
                                    out.size() - fmt::kChecksumBodyStart, seed);
  std::memcpy(out.data() + offsetof(fmt::Header, checksum), &h.checksum, sizeof h.checksum);
  return out;
}

}  // namespace ecgc
