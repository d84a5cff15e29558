// The n-tuple template compiler (docs/templates.md): reads the file the prefs file's
// TEMPLATE_PATH names, checks every type, role path, template and map name against the
// grammar, and produces the TemplateSet the lowering writes as the table's template records.
#pragma once

#include <memory>

#include "ecgc/diagnostic.hpp"
#include "ecgc/grammar.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

// The compiled templates, or none when the project has none (or they have errors).
std::shared_ptr<const TemplateSet> compile_templates(const Project& project, const Grammar& grammar,
                                                     Diagnostics& diags);

}  // namespace ecgc
