// A small JSON Schema validator for the tests: the draft-07 subset docs/ntuple.schema.json
// uses (type, enum, pattern, propertyNames, oneOf, required, properties, additionalProperties
// (false or a schema), items, minItems, minimum, maximum, $ref to #/definitions).
// No Debian package provides one for C++.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace construe::testing {

// Every violation of `schema` by `value`, as "pointer: what"; empty when it conforms.
std::vector<std::string> validate(const nlohmann::json& schema, const nlohmann::json& value);

// docs/ntuple.schema.json from the source tree.
const nlohmann::json& ntuple_schema();

}  // namespace construe::testing
