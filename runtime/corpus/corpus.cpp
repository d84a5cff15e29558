#include "construe/corpus/corpus.hpp"
#include "construe/text/strings.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace construe::corpus {

using text::trim;
namespace {

struct KeyKind {
  std::string_view key;
  Expectation::Kind kind;
};
constexpr KeyKind kKeys[] = {
    {"analysis:", Expectation::Kind::Analysis},
    {"fact:", Expectation::Kind::Fact},
    {"cxn:", Expectation::Kind::Construction},
    {"unknown:", Expectation::Kind::Unknown},
    {"ntuple-file:", Expectation::Kind::NTupleFile},
    {"ntuple:", Expectation::Kind::NTuple},
    {"status:", Expectation::Kind::Status},
    {"reply~", Expectation::Kind::ReplyRegex},
    {"reply:", Expectation::Kind::Reply},
    {"world:", Expectation::Kind::World},
    {"state:", Expectation::Kind::State},
};

}  // namespace

bool Item::has_tag(std::string_view t) const {
  return std::find(tags.begin(), tags.end(), t) != tags.end();
}

// Refuses what is not a regular file (a FIFO would block) or is over kMaxCorpusBytes, before
// anything is read.
std::optional<Error> check_corpus_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Error{"cannot read corpus file " + path};
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return Error{"cannot read corpus file " + path};
  if (size > kMaxCorpusBytes) {
    return Error{path + ": the file is " + std::to_string(size) +
                 " bytes; a corpus file is at most " + std::to_string(kMaxCorpusBytes) + " bytes"};
  }
  return std::nullopt;
}

Result<std::vector<Item>, Error> read_corpus_file(const std::string& path) {
  if (auto refused = check_corpus_file(path)) return *refused;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot read corpus file " + path};
  std::vector<Item> items;
  std::set<std::string> names;
  std::string raw;
  int line = 0;
  auto fail = [&](const std::string& why) {
    return Error{path + ":" + std::to_string(line) + ": " + why};
  };
  while (std::getline(in, raw)) {
    ++line;
    if (raw.size() > kMaxCorpusLineBytes) {
      return fail("the line is " + std::to_string(raw.size()) +
                  " bytes; a corpus line is at most " + std::to_string(kMaxCorpusLineBytes) +
                  " bytes");
    }
    std::string_view s = trim(raw);
    if (s.empty() || s.front() == '#') continue;
    if (s.substr(0, 4) == "=== ") {
      Item item;
      item.name = std::string(trim(s.substr(4)));
      item.file = path;
      item.line = line;
      if (item.name.empty()) return fail("an item needs a name after '==='");
      if (!names.insert(item.name).second) return fail("a second item named '" + item.name + "'");
      items.push_back(std::move(item));
      continue;
    }
    if (items.empty()) return fail("expected an item ('=== NAME') first");
    Item& item = items.back();
    if (s.front() == ':') {
      std::string_view attr = s.substr(1);
      std::size_t sp = attr.find(' ');
      std::string_view key = attr.substr(0, sp);
      std::string_view value = sp == std::string_view::npos ? "" : trim(attr.substr(sp));
      if (key == "tags") {
        std::size_t p = 0;
        std::string v(value);
        while (p < v.size()) {
          std::size_t q = v.find(' ', p);
          std::string tag = v.substr(p, q == std::string::npos ? q : q - p);
          if (!tag.empty()) item.tags.push_back(tag);
          if (q == std::string::npos) break;
          p = q + 1;
        }
      } else if (key == "skip") {
        item.skip = std::string(value);
      } else if (key == "expected-failure") {
        item.expected_failure = std::string(value);
      } else {
        return fail("unknown attribute ':" + std::string(key) + "'");
      }
      continue;
    }
    if (s.front() == '>') {
      Turn t;
      t.utterance = std::string(trim(s.substr(1)));
      t.line = line;
      item.turns.push_back(std::move(t));
      continue;
    }
    bool matched = false;
    for (const KeyKind& k : kKeys) {
      if (s.substr(0, k.key.size()) != k.key) continue;
      if (item.turns.empty()) return fail("an expectation before any '> utterance'");
      item.turns.back().expect.push_back(
          Expectation{k.kind, std::string(trim(s.substr(k.key.size()))), line});
      matched = true;
      break;
    }
    if (!matched) return fail("cannot read this line: '" + std::string(s) + "'");
  }
  for (const Item& item : items) {
    if (item.turns.empty()) {
      line = item.line;
      return fail("item '" + item.name + "' has no utterance");
    }
  }
  return items;
}

Result<Corpus, Error> read_corpus(const std::string& path) {
  namespace fs = std::filesystem;
  Corpus c;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const auto& e : fs::directory_iterator(path, ec)) {
      if (e.is_regular_file() && e.path().extension() == ".corpus")
        c.files.push_back(e.path().string());
    }
    std::sort(c.files.begin(), c.files.end());
  } else if (fs::is_regular_file(path, ec)) {
    c.files.push_back(path);
  } else {
    return Error{"no corpus at " + path};
  }
  for (const std::string& f : c.files) {
    auto items = read_corpus_file(f);
    if (!items) return items.error();
    for (Item& i : items.value())
      c.items.push_back(std::move(i));
  }
  if (c.items.empty()) return Error{"the corpus " + path + " holds no item"};
  return c;
}

std::vector<std::uint32_t> eval_path(const SemSpec& s, std::string_view path) {
  return s.select(SemSpec::root(), path);
}

std::optional<std::string> check_fact(const SemSpec& s, std::string_view fact) {
  if (s.empty()) return "there is no SemSpec";
  return s.check(SemSpec::root(), fact);
}

}  // namespace construe::corpus
