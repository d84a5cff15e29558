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

std::string_view to_string(ActionKind k) {
  switch (k) {
    case ActionKind::move_to:
      return "move_to";
    case ActionKind::back_off:
      return "back_off";
    case ActionKind::push:
      return "push";
    case ActionKind::turn:
      return "turn";
  }
  return "?";
}

std::string_view to_string(ActionResult r) {
  switch (r) {
    case ActionResult::reached:
      return "reached";
    case ActionResult::blocked:
      return "blocked";
    case ActionResult::stopped_at_wall:
      return "stopped_at_wall";
  }
  return "?";
}

json to_json(const Action& a) {
  json j{{"robot", a.robot}, {"action", to_string(a.action)}};
  switch (a.action) {
    case ActionKind::move_to: {
      json path = json::array();
      for (const world::Vec2 p : a.path)
        path.push_back({p.x, p.y});
      j["path"] = path;
      break;
    }
    case ActionKind::push:
      j["object"] = a.object;
      j["heading"] = a.heading ? request::name(*a.heading) : "";
      j["distance"] = a.distance;
      j["moved"] = a.moved;
      break;
    case ActionKind::back_off:
      j["distance"] = a.distance;
      break;
    case ActionKind::turn:
      j["yaw"] = world::degrees(a.yaw);
      break;
  }
  j["result"] = to_string(a.result);
  return j;
}

json to_json(const Pending& p) {
  return {{"ntuple", request::to_json(p.request)},
          {"pointer", p.pointer},
          {"candidates", p.candidates}};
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

json to_json(const Phrase& p) {
  json j{{"kind", std::string(outcome::info(p.kind).name)}};
  const auto referent = [&](const char* key, const std::optional<Mention>& m) {
    if (m) j[key] = m->name;
  };
  referent("subject", p.subject);
  referent("object", p.object);
  referent("other", p.other);
  if (p.description) j["description"] = p.description->referent.value_or(p.description->type);
  if (p.actual_kind) j["actual_kind"] = p.actual_kind->type;
  if (p.place) j["place"] = std::string(to_string(p.place->relation));
  if (p.heading) j["heading"] = std::string(to_string(*p.heading));
  if (p.side) j["side"] = std::string(to_string(*p.side));
  for (const auto& [key, v] : {std::pair{"distance", p.distance}, std::pair{"size", p.size},
                               std::pair{"other_size", p.other_size}}) {
    if (v) j[key] = *v;
  }
  if (p.position) j["position"] = {p.position->x, p.position->y};
  if (!p.names.empty()) j["names"] = p.names;
  if (!p.candidates.empty()) j["candidates"] = p.candidates;
  if (p.count) j["count"] = *p.count;
  for (const auto& [key, v] : {std::pair{"value", &p.value}, std::pair{"actual", &p.actual},
                               std::pair{"detail", &p.detail}}) {
    if (!v->empty()) j[key] = *v;
  }
  for (const auto& [key, list] : {std::pair{"parts", &p.parts}, std::pair{"because", &p.because}}) {
    if (list->empty()) continue;
    json items = json::array();
    for (const Phrase& q : *list)
      items.push_back(to_json(q));
    j[key] = items;
  }
  return j;
}

json to_json(const Outcome& o) {
  json actions = json::array();
  for (const Action& a : o.actions)
    actions.push_back(to_json(a));
  json said = json::array();
  for (const Phrase& p : o.said)
    said.push_back(to_json(p));
  json j{{"reply", o.reply},   {"status", std::string(to_string(o.status))},
         {"said", said},       {"ntuple", o.ntuple},
         {"actions", actions}, {"world", world_to_json(o.world)}};
  if (!o.answer.is_null()) j["answer"] = o.answer;
  if (o.pending) j["pending"] = to_json(*o.pending);
  return j;
}

}  // namespace construe::solver
