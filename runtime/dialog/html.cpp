#include "html.hpp"

#include <chrono>
#include <sstream>

#include "construe/dialog/explain.hpp"
#include "construe/process/process.hpp"
#include "construe/text/markup.hpp"

namespace construe::dialog {

using text::escape_markup;

namespace {

constexpr std::string_view kStyle = R"(
body { font-family: system-ui, "DejaVu Sans", Helvetica, Arial, sans-serif; max-width: 1000px;
       margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.4; }
h1 { font-size: 1.5em; }
.comment { color: #666; font-style: italic; margin: 1.5em 0 0.5em; }
.turn, .command, .scene { border-top: 1px solid #ddd; padding: 0.6em 0; }
.you b { color: #1d4f91; }
.answerer b { color: #2a6b2a; }
.status { font-size: 0.8em; color: #888; margin-left: 0.5em; }
pre { background: #f6f6f3; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
details { margin: 0.3em 0; }
summary { cursor: pointer; color: #555; }
.graph svg, .picture svg { max-width: 100%; height: auto; }
.note { color: #8a5a00; font-size: 0.9em; }
)";

std::string h(std::string_view s) {
  return escape_markup(s);
}

// Cuts what comes before the <svg element (the XML prolog and doctype of dot's output).
std::string svg_element(const std::string& text) {
  const std::size_t at = text.find("<svg");
  return at == std::string::npos ? std::string() : text.substr(at);
}

std::string speaker_line(std::string_view speaker, std::string_view text, std::string_view cls,
                         std::string_view status = {}) {
  std::string out = "<div class=\"" + std::string(cls) + "\"><b>" + h(speaker) + ":</b> " + h(text);
  if (!status.empty()) out += "<span class=\"status\">" + h(status) + "</span>";
  return out + "</div>\n";
}

}  // namespace

bool have_dot() {
  return construe::process::find_program("dot").has_value();
}

// Graphviz reads the graph on its standard input: no temporary file, and no shell sees a
// path (TMPDIR once went into a shell command line) or the user's words in the graph.
std::optional<std::string> dot_to_svg(std::string_view dot) {
  construe::process::Options options;
  options.input = std::string(dot);
  options.timeout = std::chrono::seconds(20);  // a pathological graph must not stop the dialog
  auto ran = construe::process::run({"dot", "-Tsvg"}, options);
  if (!ran || !ran.value().ok()) return std::nullopt;
  std::string svg = svg_element(ran.value().out);
  if (svg.empty()) return std::nullopt;
  return svg;
}

HtmlTranscript::HtmlTranscript(std::string title) : title_(std::move(title)), dot_(have_dot()) {}

// Consecutive comment lines of a script are one paragraph; an empty comment line ("#")
// ends it.
void HtmlTranscript::add_comment(std::string_view text) {
  const std::size_t start = text.find_first_not_of(" \t");
  if (start == std::string_view::npos) {
    comment_open_ = false;
    return;
  }
  text.remove_prefix(start);
  const std::string close = "</p>\n";
  if (comment_open_ && !sections_.empty()) {
    std::string& p = sections_.back();
    p.insert(p.size() - close.size(), " " + h(text));
    return;
  }
  sections_.push_back("<p class=\"comment\">" + h(text) + close);
  comment_open_ = true;
}

void HtmlTranscript::add_command(const reply::Replies& words, std::string_view line,
                                 std::string_view output) {
  std::string s = "<div class=\"command\">" + speaker_line(chat_text(words, "you"), line, "you");
  if (!output.empty()) s += "<pre>" + h(output) + "</pre>";
  sections_.push_back(s + "</div>\n");
  comment_open_ = false;
}

void HtmlTranscript::add_scene(std::string_view heading, std::string_view scene) {
  sections_.push_back("<div class=\"scene\"><p>" + h(heading) + "</p><div class=\"picture\">" +
                      std::string(scene) + "</div></div>\n");
  comment_open_ = false;
}

void HtmlTranscript::add_turn(const Table& table, const Turn& turn, const reply::Replies& words,
                              std::string_view speaker, std::string_view scene) {
  std::ostringstream s;
  s << "<div class=\"turn\">" << speaker_line(chat_text(words, "you"), turn.input, "you")
    << speaker_line(speaker, turn.outcome.reply, "answerer", app::to_string(turn.outcome.status));
  s << "<details><summary>" << h(chat_text(words, "analysis")) << "</summary>";
  if (turn.analysis.analyses.empty()) {
    s << "<pre>" << h(why_text(table, turn)) << "</pre>";
  } else {
    const SemSpec& semspec = turn.analysis.analyses.front().semspec;
    s << "<p>" << h(chat_text(words, "why_tree")) << "</p><pre>"
      << h(tree_text(table, turn.analysis, words)) << "</pre><p>SemSpec:</p>";
    std::optional<std::string> graph = dot_ ? dot_to_svg(semspec.to_dot(turn.input)) : std::nullopt;
    if (graph) {
      s << "<div class=\"graph\">" << *graph << "</div>";
    } else {
      s << "<p class=\"note\">" << h(chat_text(words, "no_dot")) << "</p><pre>"
        << h(semspec_text(semspec)) << "</pre>";
    }
  }
  const nlohmann::json& nt = turn.outcome.ntuple.is_object() ? turn.outcome.ntuple : turn.ntuple;
  s << "<p>" << h(chat_text(words, "why_ntuple")) << "</p><pre>" << h(json_text(nt, 2))
    << "</pre></details>";
  if (!scene.empty()) s << "<div class=\"picture\">" << scene << "</div>";
  s << "</div>\n";
  sections_.push_back(s.str());
  comment_open_ = false;
}

std::string HtmlTranscript::page() const {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + h(title_) +
      "</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n<h1>" + h(title_) +
      "</h1>\n";
  if (!dot_) {
    out +=
        "<p class=\"note\">Graphviz (dot) is not installed: SemSpec graphs are shown as "
        "text.</p>\n";
  }
  for (const std::string& s : sections_)
    out += s;
  return out + "</body>\n</html>\n";
}

}  // namespace construe::dialog
