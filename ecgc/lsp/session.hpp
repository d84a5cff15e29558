// The state of one server session and the request handlers that read it (server.cpp runs
// the protocol and the documents; navigation.cpp and editing.cpp answer requests).
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "text.hpp"
#include "workspace.hpp"

namespace ecgc::lsp {

using nlohmann::json;

// The largest document analysed: ten times the biggest grammar file published, and room for
// the 4 MB word-form dictionary.
inline constexpr std::size_t kMaxDocumentBytes = 8u << 20;
// Diagnostics published for one file at most (a garbage file gives thousands).
inline constexpr std::size_t kMaxDiagnosticsPerFile = 500;

struct Document {
  std::string uri;
  std::string text;
  std::int64_t version = 0;
};

struct Session {
  Session(std::ostream& o, std::ostream& l) : out(o), log(l) {}
  std::ostream& out;
  std::ostream& log;
  Encoding encoding = Encoding::Utf16;
  bool initialized = false;
  bool shut_down = false;
  std::optional<std::string> configured_prefs;  // from initializationOptions or settings
  std::map<std::string, Document> documents;    // open documents by normal path
  std::vector<std::unique_ptr<LoadedProject>> projects;
  std::set<std::string> tried_prefs;                       // prefs files loaded (or unreadable)
  std::map<std::size_t, std::set<std::string>> published;  // project -> uris with diagnostics
};

// A document position resolved to its project and byte offset.
struct Place {
  LoadedProject* project = nullptr;
  FileId file;
  std::uint32_t offset = 0;
  std::string path;
};

void send(Session& s, const json& message);
void log_message(Session& s, int type, const std::string& text);  // 1 error .. 4 log

// The project holding an open or on-disk file, loading the nearest prefs that includes it
// (projects.cpp).
std::optional<std::size_t> project_for(Session& s, const std::string& normal);
// The project of a prefs file, loaded once; nullopt when it cannot be read.
std::optional<std::size_t> try_prefs(Session& s, const std::string& prefs);
// The editor's texts of the open documents, by normal path.
std::map<std::string, std::string> open_texts(const Session& s);
std::optional<Place> place_of(Session& s, const json& params);  // textDocument + position
LineMap line_map(const Session& s, const LoadedProject& p, FileId file);
json location_json(const Session& s, const LoadedProject& p, Span span);

// Request handlers: the `result` of the response (navigation.cpp, editing.cpp).
json definition(Session& s, const json& params);
json references(Session& s, const json& params);
json hover(Session& s, const json& params);
json document_symbols(Session& s, const json& params);
json workspace_symbols(Session& s, const json& params);
json completion(Session& s, const json& params);
json code_actions(Session& s, const json& params);

}  // namespace ecgc::lsp
