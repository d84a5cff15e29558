// Reading corpus files (docs/corpus.md) and checking SemSpec facts against an analysis.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/result.hpp"
#include "construe/semspec/semspec.hpp"

namespace construe::corpus {

struct Expectation {
  enum class Kind {
    Analysis,
    Fact,
    Construction,
    Unknown,
    NTuple,
    NTupleFile,
    Status,
    Reply,
    ReplyRegex,
    World,
    // The task's state after the turn, at a JSON pointer of its state JSON (the card game:
    // "state: /waste/0 = \"6C\"").
    State
  };
  Kind kind = Kind::Fact;
  std::string text;  // after the "key:" prefix, trimmed
  int line = 0;
};

struct Turn {
  std::string utterance;
  int line = 0;
  std::vector<Expectation> expect;
};

struct Item {
  std::string name;
  std::string file;
  int line = 0;
  std::vector<std::string> tags;
  std::optional<std::string> skip;
  std::optional<std::string> expected_failure;
  std::vector<Turn> turns;
  bool has_tag(std::string_view t) const;
};

struct Corpus {
  std::vector<std::string> files;
  std::vector<Item> items;
};

// Bounds on a corpus file (docs/limits.md): its size, checked before anything is read, and
// the length of a line, which may hold an inline n-tuple of up to 4 MiB of JSON.
inline constexpr std::uintmax_t kMaxCorpusBytes = std::uintmax_t{16} << 20;
inline constexpr std::size_t kMaxCorpusLineBytes = (std::size_t{4} << 20) + 4096;

// One file; errors name the file and line.
Result<std::vector<Item>, Error> read_corpus_file(const std::string& path);
// A file or a folder of .corpus files (sorted by name). An empty corpus is an error.
Result<Corpus, Error> read_corpus(const std::string& path);

// Checks a fact ("m.mood = \"Imperative\"") against a SemSpec; returns why it fails, or
// nothing when it holds. A malformed fact is reported as failing with its reason.
std::optional<std::string> check_fact(const SemSpec& s, std::string_view fact);

// The set of nodes a fact path reaches (exposed for tools).
std::vector<std::uint32_t> eval_path(const SemSpec& s, std::string_view path);

}  // namespace construe::corpus
