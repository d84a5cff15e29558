#include "construe/app/application.hpp"

namespace construe::app {

using nlohmann::json;

json to_json(const Outcome& o) {
  json said = json::array();
  for (const Phrase& p : o.said)
    said.push_back(solver::to_json(p));
  json j{{"reply", o.reply},
         {"status", std::string(to_string(o.status))},
         {"said", said},
         {"ntuple", o.ntuple}};
  if (o.details.is_object()) {
    for (const auto& [key, value] : o.details.items())
      j[key] = value;
  }
  if (!o.answer.is_null()) j["answer"] = o.answer;
  if (o.pending) j["pending"] = to_json(*o.pending);
  return j;
}

}  // namespace construe::app
