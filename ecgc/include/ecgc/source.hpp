// Source files and locations shared by every stage of the compiler.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace ecgc {

// Index of a file inside a SourceManager.
struct FileId {
  std::uint32_t value = kNone;
  static constexpr std::uint32_t kNone = 0xffffffffu;
  bool valid() const { return value != kNone; }
  friend bool operator==(FileId, FileId) = default;
};

// Half-open byte range [begin, end) inside one file.
struct Span {
  FileId file;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  friend bool operator==(const Span&, const Span&) = default;
};

// 1-based line and column; the column counts Unicode code points, tabs as one.
struct LineCol {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

// Owns the text of every file read in one compilation, so that spans can be turned back
// into paths, lines and columns for diagnostics. Files are never removed; an editor's change
// replaces a file's text in place (incremental.hpp), which invalidates the spans into it.
class SourceManager {
 public:
  FileId add(std::string path, std::string text);
  void replace_text(FileId id, std::string text);
  // The file added under exactly `path`, if any.
  FileId find_path(std::string_view path) const;
  std::string_view path(FileId id) const;
  std::string_view text(FileId id) const;
  LineCol line_col(FileId id, std::uint32_t offset) const;
  LineCol line_col(const Span& span) const { return line_col(span.file, span.begin); }
  // The text of a 1-based line without its terminator.
  std::string_view line_text(FileId id, std::uint32_t line) const;
  std::size_t size() const { return files_.size(); }

 private:
  struct File {
    std::string path;
    std::string text;
    std::vector<std::uint32_t> line_starts;  // byte offset of each line's first byte
  };
  const File* find(FileId id) const;
  std::deque<File> files_;
};

// Grammar files larger than this are refused (the largest ICSI file is about 4 MB): every
// later stage holds the whole text and its tokens in memory.
inline constexpr std::uint64_t kMaxSourceFileBytes = std::uint64_t{64} << 20;

// Lines longer than this are refused in every file kind ecgc reads (the longest line of the
// ICSI grammars has 369 bytes): the readers, the diagnostics and the editor work line by line.
inline constexpr std::size_t kMaxLineBytes = 16384;

// The byte offset where the first line longer than kMaxLineBytes starts (LF, CR and CR LF end
// lines), or std::string_view::npos.
std::size_t find_overlong_line(std::string_view text);

// Reads a whole file; returns false (and leaves `out` empty) when it cannot be read: it is
// missing, a folder, a FIFO or device, a symbolic link loop, unreadable, or over
// kMaxSourceFileBytes. The second form says which in `why`.
bool read_file(const std::string& path, std::string& out);
bool read_file(const std::string& path, std::string& out, std::string& why);

}  // namespace ecgc
