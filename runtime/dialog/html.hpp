// The HTML transcript of a dialog: one self-contained page (styles and pictures inline)
// with each turn's words, its analysis (construction tree, the SemSpec as a Graphviz
// graph when `dot` is installed, else as text with a note), the n-tuple, and the scene
// after each command.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "construe/dialog/session.hpp"

namespace construe::dialog {

class HtmlTranscript {
 public:
  explicit HtmlTranscript(std::string title);
  void add_comment(std::string_view text);
  // The page's own words (the user's name, the headings of an analysis) come from `words`,
  // the reply file in force at that turn: the chat can change language midway.
  void add_command(const reply::Replies& words, std::string_view line, std::string_view output);
  // `scene` is the SVG after the turn, or "" when the turn changed nothing.
  void add_turn(const Table& table, const Turn& turn, const reply::Replies& words,
                std::string_view speaker, std::string_view scene);
  void add_scene(std::string_view heading, std::string_view scene);
  std::string page() const;

 private:
  std::string title_;
  std::vector<std::string> sections_;
  bool dot_;
  // The last section is a paragraph of comment lines that the next comment line continues.
  bool comment_open_ = false;
};

// Whether Graphviz's `dot` is on the PATH.
bool have_dot();
// DOT text rendered as an <svg> element (the XML prolog cut off), or nothing when dot is
// missing or fails.
std::optional<std::string> dot_to_svg(std::string_view dot);

}  // namespace construe::dialog
