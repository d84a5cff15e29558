#include "ecgc/source.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace ecgc {
namespace {

std::vector<std::uint32_t> compute_line_starts(std::string_view text) {
  std::vector<std::uint32_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      starts.push_back(static_cast<std::uint32_t>(i + 1));
    } else if (c == '\n') {
      starts.push_back(static_cast<std::uint32_t>(i + 1));
    }
  }
  return starts;
}

bool is_utf8_continuation(unsigned char c) {
  return (c & 0xC0u) == 0x80u;
}

}  // namespace

FileId SourceManager::add(std::string path, std::string text) {
  File f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.line_starts = compute_line_starts(f.text);
  files_.push_back(std::move(f));
  return FileId{static_cast<std::uint32_t>(files_.size() - 1)};
}

void SourceManager::replace_text(FileId id, std::string text) {
  if (!id.valid() || id.value >= files_.size()) return;
  File& f = files_[id.value];
  f.text = std::move(text);
  f.line_starts = compute_line_starts(f.text);
}

FileId SourceManager::find_path(std::string_view path) const {
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (files_[i].path == path) return FileId{static_cast<std::uint32_t>(i)};
  }
  return FileId{};
}

const SourceManager::File* SourceManager::find(FileId id) const {
  if (!id.valid() || id.value >= files_.size()) return nullptr;
  return &files_[id.value];
}

std::string_view SourceManager::path(FileId id) const {
  const File* f = find(id);
  return f ? std::string_view(f->path) : std::string_view("<unknown>");
}

std::string_view SourceManager::text(FileId id) const {
  const File* f = find(id);
  return f ? std::string_view(f->text) : std::string_view();
}

LineCol SourceManager::line_col(FileId id, std::uint32_t offset) const {
  const File* f = find(id);
  if (!f) return {0, 0};
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(f->text.size()));
  auto it = std::upper_bound(f->line_starts.begin(), f->line_starts.end(), offset);
  auto line_index = static_cast<std::uint32_t>(it - f->line_starts.begin() - 1);
  std::uint32_t column = 1;
  for (std::uint32_t i = f->line_starts[line_index]; i < offset; ++i) {
    if (!is_utf8_continuation(static_cast<unsigned char>(f->text[i]))) ++column;
  }
  return {line_index + 1, column};
}

std::string_view SourceManager::line_text(FileId id, std::uint32_t line) const {
  const File* f = find(id);
  if (!f || line == 0 || line > f->line_starts.size()) return {};
  std::uint32_t begin = f->line_starts[line - 1];
  std::uint32_t end = line < f->line_starts.size() ? f->line_starts[line]
                                                   : static_cast<std::uint32_t>(f->text.size());
  std::string_view s(f->text.data() + begin, end - begin);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool read_file(const std::string& path, std::string& out) {
  std::string why;
  return read_file(path, out, why);
}

bool read_file(const std::string& path, std::string& out, std::string& why) {
  out.clear();
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec) {
    why = ec.message();  // "No such file or directory", "Too many levels of symbolic links"
    return false;
  }
  if (!std::filesystem::is_regular_file(st)) {
    why = std::filesystem::is_directory(st) ? "it is a folder" : "it is not a regular file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return false;
  }
  // Size the string once and read straight into it: the 4 MB word-form dictionary of the
  // ICSI grammars is read on every lint, and a string stream copies it twice.
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) {
    why = "its size cannot be read";
    return false;
  }
  if (static_cast<std::uint64_t>(size) > kMaxSourceFileBytes) {
    why = "it is " + std::to_string(size) + " bytes; a grammar file is at most " +
          std::to_string(kMaxSourceFileBytes) + " bytes";
    return false;
  }
  in.seekg(0, std::ios::beg);
  out.resize(static_cast<std::size_t>(size));
  in.read(out.data(), size);
  if (in.gcount() != size) {
    out.clear();
    why = "it changed while it was read";
    return false;
  }
  return true;
}

std::size_t find_overlong_line(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) end = text.size();
    if (end - start > kMaxLineBytes) return start;
    start = end + 1;
  }
  return std::string_view::npos;
}

}  // namespace ecgc
