// World files: JSON describing the room, the physics and the objects (docs/world.md).
// The file is untrusted input: every field is checked, and a defect is reported with the
// line and the JSON pointer of the field.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "construe/world/result.hpp"
#include "construe/world/spec.hpp"

namespace construe::world {

struct WorldFileError {
  std::string source;   // the file name as given
  int line = 0;         // 1-based; 0 when the file could not be read at all
  int column = 0;       // 1-based for syntax errors, else 0
  std::string pointer;  // JSON pointer of the field at fault ("" for the whole file)
  std::string message;

  // "FILE:LINE: error: POINTER: MESSAGE" (or "FILE:LINE:COLUMN: ..." for syntax).
  std::string text() const;
};

using WorldFileResult = Result<WorldSpec, WorldFileError>;

// Parses and checks a world file's text; `source` names it in errors.
WorldFileResult parse_world(std::string_view text, std::string_view source);
// Reads and parses a world file.
WorldFileResult load_world(const std::filesystem::path& path);

// The default world: `<exe_dir>/../share/worlds/default.json` when it exists (the build
// and install layout), else corpora/worlds/default.json in the source tree.
std::filesystem::path default_world_path(const std::filesystem::path& exe_dir);

}  // namespace construe::world
