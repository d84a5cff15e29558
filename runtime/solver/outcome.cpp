// Outcome records as JSON (docs/ntuple.md, "Outcomes").
#include "construe/solver/solver.hpp"

namespace construe::solver {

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

json to_json(const Action& a) {
  json j{{"robot", a.robot}, {"action", a.action}};
  if (a.action == "move_to") {
    json path = json::array();
    for (const world::Vec2 p : a.path)
      path.push_back({p.x, p.y});
    j["path"] = path;
  }
  if (a.action == "push") {
    j["object"] = a.object;
    j["heading"] = a.heading;
    j["distance"] = a.distance;
    j["moved"] = a.moved;
  }
  if (a.action == "back_off") j["distance"] = a.distance;
  j["result"] = a.result;
  return j;
}

json to_json(const Pending& p) {
  return {{"ntuple", p.ntuple}, {"pointer", p.pointer}, {"candidates", p.candidates}};
}

json world_to_json(const std::vector<world::ObjectInfo>& objects) {
  json list = json::array();
  for (const world::ObjectInfo& o : objects) {
    list.push_back({{"name", o.name},
                    {"type", o.type},
                    {"color", o.color},
                    {"size", o.size},
                    {"x", o.pose.x},
                    {"y", o.pose.y},
                    {"yaw", world::degrees(o.pose.yaw)}});
  }
  return {{"objects", list}};
}

json to_json(const Outcome& o) {
  json actions = json::array();
  for (const Action& a : o.actions)
    actions.push_back(to_json(a));
  json j{{"reply", o.reply},
         {"status", std::string(to_string(o.status))},
         {"ntuple", o.ntuple},
         {"actions", actions},
         {"world", world_to_json(o.world)}};
  if (!o.answer.is_null()) j["answer"] = o.answer;
  if (o.pending) j["pending"] = to_json(*o.pending);
  return j;
}

}  // namespace construe::solver
