#include "construe/app/application.hpp"

#include "construe/solver/solver.hpp"

namespace construe::app {

using nlohmann::json;

std::string_view to_string(Status s) {
  switch (s) {
    case Status::done:
      return "done";
    case Status::answered:
      return "answered";
    case Status::clarify:
      return "clarify";
    case Status::refused:
      return "refused";
    case Status::error:
      return "error";
  }
  return "error";
}

json to_json(const Pending& p) {
  return {{"ntuple", request::to_json(p.request)},
          {"pointer", p.pointer},
          {"candidates", p.candidates}};
}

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
