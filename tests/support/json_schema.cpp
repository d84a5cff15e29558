#include "support/json_schema.hpp"

#include <fstream>
#include <regex>
#include <stdexcept>

namespace construe::testing {
namespace {

using nlohmann::json;

bool has_type(const json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "number") return v.is_number();
  if (t == "integer") return v.is_number_integer();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  return false;
}

void check(const json& root, const json& schema, const json& v, const std::string& at,
           std::vector<std::string>& out) {
  if (schema.contains("$ref")) {
    std::string ref = schema["$ref"];
    if (ref.rfind("#/", 0) != 0) throw std::runtime_error("unsupported $ref " + ref);
    check(root, root.at(json::json_pointer(ref.substr(1))), v, at, out);
    return;
  }
  if (schema.contains("oneOf")) {
    std::size_t fits = 0;
    for (const json& alt : schema["oneOf"]) {
      std::vector<std::string> inner;
      check(root, alt, v, at, inner);
      fits += inner.empty() ? 1 : 0;
    }
    if (fits != 1)
      out.push_back(at + ": fits " + std::to_string(fits) + " of the oneOf alternatives, not one");
    return;
  }
  if (schema.contains("type") && !has_type(v, schema["type"])) {
    out.push_back(at + ": not of type " + schema["type"].get<std::string>());
    return;
  }
  if (schema.contains("enum")) {
    bool ok = false;
    for (const json& e : schema["enum"])
      ok = ok || e == v;
    if (!ok) out.push_back(at + ": " + v.dump() + " is not one of " + schema["enum"].dump());
  }
  if (v.is_string() && schema.contains("pattern") &&
      !std::regex_search(v.get<std::string>(), std::regex(schema["pattern"].get<std::string>())))
    out.push_back(at + ": " + v.dump() + " does not match " + schema["pattern"].dump());
  if (v.is_number()) {
    if (schema.contains("minimum") && v.get<double>() < schema["minimum"].get<double>())
      out.push_back(at + ": below minimum");
    if (schema.contains("maximum") && v.get<double>() > schema["maximum"].get<double>())
      out.push_back(at + ": above maximum");
  }
  if (v.is_object()) {
    for (const json& r : schema.value("required", json::array())) {
      if (!v.contains(r.get<std::string>()))
        out.push_back(at + ": lacks required '" + r.get<std::string>() + "'");
    }
    const json props = schema.value("properties", json::object());
    for (const auto& [k, child] : v.items()) {
      if (schema.contains("propertyNames"))
        check(root, schema["propertyNames"], k, at + "/" + k, out);
      if (props.contains(k)) {
        check(root, props[k], child, at + "/" + k, out);
      } else if (schema.contains("additionalProperties") &&
                 schema["additionalProperties"] == false) {
        out.push_back(at + ": unexpected property '" + k + "'");
      } else if (schema.contains("additionalProperties") &&
                 schema["additionalProperties"].is_object()) {
        check(root, schema["additionalProperties"], child, at + "/" + k, out);
      }
    }
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>())
      out.push_back(at + ": too few items");
    if (schema.contains("items")) {
      for (std::size_t i = 0; i < v.size(); ++i)
        check(root, schema["items"], v[i], at + "/" + std::to_string(i), out);
    }
  }
}

}  // namespace

std::vector<std::string> validate(const json& schema, const json& value) {
  std::vector<std::string> out;
  check(schema, schema, value, "", out);
  return out;
}

const json& ntuple_schema() {
  static const json schema = [] {
    std::ifstream in(std::string(CONSTRUE_SOURCE_DIR) + "/docs/ntuple.schema.json");
    return json::parse(in);
  }();
  return schema;
}

}  // namespace construe::testing
