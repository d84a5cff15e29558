#include "construe/world/located_json.hpp"

#include <cctype>
#include <iterator>
#include <vector>

namespace construe::world {

namespace {

// A character iterator that tells how far nlohmann's lexer has read: the parser's
// callback then knows where the token it reports ends (nlohmann keeps no positions).
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, const char* begin, std::size_t* consumed)
      : p_(p), begin_(begin), consumed_(consumed) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    *consumed_ = static_cast<std::size_t>(p_ - begin_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char* begin_;
  std::size_t* consumed_;
};

// The pointer to member `key` of the object at `parent` (nlohmann escapes ~ and /).
std::string child_pointer(const std::string& parent, const std::string& key) {
  return (nlohmann::json::json_pointer(parent) / key).to_string();
}

// Follows the parser's events to know the JSON pointer of the value being read.
class PointerTracker {
 public:
  PointerTracker(std::string_view text, const std::size_t* consumed,
                 std::map<std::string, int>* lines)
      : text_(text), consumed_(consumed), lines_(lines) {}

  void on_event(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start: {
        const std::string at = next_child();
        record(at);
        frames_.push_back({at, event == Event::array_start, -1, {}});
        break;
      }
      case Event::object_end:
      case Event::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case Event::key:
        if (!frames_.empty()) {
          frames_.back().key = parsed.get<std::string>();
          record(child_pointer(frames_.back().path, frames_.back().key));
        }
        break;
      case Event::value:
        // Object members were recorded at their key; array elements are recorded here.
        if (frames_.empty() || frames_.back().is_array) record(next_child());
        break;
    }
  }

 private:
  struct Frame {
    std::string path;
    bool is_array = false;
    long index = -1;
    std::string key;
  };

  // The pointer of the value that starts now (advancing the array index).
  std::string next_child() {
    if (frames_.empty()) return "";
    Frame& f = frames_.back();
    if (f.is_array) return f.path + "/" + std::to_string(++f.index);
    return child_pointer(f.path, f.key);
  }

  void record(const std::string& pointer) {
    // The lexer may have read one character past the token (a number's terminator):
    // step back over that and any white space so the line is the token's own.
    std::size_t pos = *consumed_ == 0 ? 0 : *consumed_ - 1;
    while (pos > 0 && (std::isspace(static_cast<unsigned char>(text_[pos])) != 0 ||
                       text_[pos] == ',' || text_[pos] == ']' || text_[pos] == '}')) {
      --pos;
    }
    if (!lines_->contains(pointer)) (*lines_)[pointer] = line_and_column(text_, pos).first;
  }

  std::string_view text_;
  const std::size_t* consumed_;
  std::map<std::string, int>* lines_;
  std::vector<Frame> frames_;
};

// nlohmann's messages read "[json.exception.parse_error.101] parse error at line 2,
// column 3: syntax error ..." or "[json.exception.out_of_range.406] number overflow ...":
// keep the explanation, without the tag and the position (given separately).
std::string explanation(const std::string& what) {
  std::string out = what;
  if (const auto tag = out.find("] "); !out.empty() && out[0] == '[' && tag != std::string::npos)
    out = out.substr(tag + 2);
  if (out.rfind("parse error", 0) == 0) {
    const auto column = out.find("column ");
    const auto colon = out.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) out = out.substr(colon + 2);
  }
  return out;
}

}  // namespace

std::pair<int, int> line_and_column(std::string_view text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

int LocatedJson::line_of(std::string pointer) const {
  while (true) {
    if (auto it = lines.find(pointer); it != lines.end()) return it->second;
    const auto slash = pointer.rfind('/');
    if (slash == std::string::npos) return 1;
    pointer.resize(slash);
  }
}

Result<LocatedJson, JsonSyntaxError> parse_located_json(std::string_view text) {
  LocatedJson out;
  std::size_t consumed = 0;
  PointerTracker tracker(text, &consumed, &out.lines);
  const char* begin = text.data();
  const char* end = begin + text.size();
  try {
    out.value = nlohmann::json::parse(
        CountingIterator(begin, begin, &consumed), CountingIterator(end, begin, &consumed),
        [&tracker](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
          tracker.on_event(event, parsed);
          return true;
        });
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based: the position of the character that broke the syntax.
    const std::size_t at = e.byte == 0 ? 0 : e.byte - 1;
    const auto [line, column] = line_and_column(text, at);
    return failure(JsonSyntaxError{line, column, explanation(e.what())});
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999") is reported as out_of_range, without a
    // position: the characters read so far tell where.
    const auto [line, column] = line_and_column(text, consumed == 0 ? 0 : consumed - 1);
    return failure(JsonSyntaxError{line, column, explanation(e.what())});
  }
  return out;
}

}  // namespace construe::world
