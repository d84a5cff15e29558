// The n-tuple template compiler (docs/templates.md): reads the file the prefs file's
// TEMPLATE_PATH names, checks every type, role path, template and map name against the
// grammar, and produces the JSON the table's template section holds for the specializer.
#pragma once

#include <string>

#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

// The compiled templates as JSON text, or "" when the project has none (or they have errors).
std::string compile_templates(const Project& project, const Grammar& grammar, Diagnostics& diags);

}  // namespace ecgc
