// The solitaire application's entry points: a request carried out all or nothing, a
// clarification's answer merged into the request it completes, snapshots for undo.
#include "construe/solitaire/application.hpp"

#include <algorithm>

#include "app_internal.hpp"

namespace construe::solitaire {

namespace {

using detail::Context;
using detail::Verdict;
using nlohmann::json;
using request::ObjectDescriptor;

app::Outcome plain(app::Status s, std::vector<app::Phrase> said) {
  app::Outcome out;
  out.status = s;
  out.said = std::move(said);
  return out;
}

Verdict not_understood(const request::Request& r) {
  using request::Unmatched;
  if (r.reason == Unmatched::no_meaning)
    return detail::failed(app::phrase(outcome::Kind::no_meaning));
  if (r.reason == Unmatched::no_template)
    return detail::failed(app::phrase(outcome::Kind::no_template));
  if (r.reason == Unmatched::required_field)
    return detail::failed(app::phrase(outcome::Kind::required_field));
  return detail::failed(app::phrase(outcome::Kind::not_understood));
}

Verdict conditional(const request::Request& r, Context& ctx) {
  auto truth = detail::evaluate(*r.condition, ctx);
  if (auto* v = std::get_if<Verdict>(&truth)) return *v;
  detail::Truth& t = std::get<detail::Truth>(truth);
  if (!t.value) {
    return detail::answered(detail::because_of(outcome::Kind::conditional_not, t.statement),
                            {{"value", false}});
  }
  Verdict v = detail::run_process(*r.process, ctx);
  if (v.status != app::Status::done) return v;
  app::Phrase so = detail::because_of(outcome::Kind::conditional_done, std::move(t.statement));
  so.parts.push_back(std::move(v.said));
  Verdict out = detail::done(std::move(so));
  out.answer = {{"value", true}};
  return out;
}

Verdict command(const request::Request& r, Context& ctx) {
  if (!r.process) return detail::failed(detail::with_detail(outcome::Kind::bad_ntuple, "/process"));
  Verdict v = detail::run_process(*r.process, ctx);
  if (v.status != app::Status::done) return v;
  app::Phrase ok = app::phrase(outcome::Kind::done);
  ok.parts.push_back(std::move(v.said));
  v.said = std::move(ok);
  return v;
}

Verdict dispatch(const request::Request& r, Context& ctx) {
  using request::PredicateType;
  switch (r.type) {
    case PredicateType::command:
      return command(r, ctx);
    case PredicateType::conditional:
      if (!r.condition || !r.process)
        return detail::failed(detail::with_detail(outcome::Kind::bad_ntuple, "/condition"));
      return conditional(r, ctx);
    case PredicateType::query:
      return detail::answer_query(*r.query, ctx);
    case PredicateType::assertion:
      return detail::answer_assertion(*r.assertion, ctx);
    case PredicateType::not_understood:
      return not_understood(r);
    case PredicateType::fragment:
      break;
  }
  return detail::failed(detail::with_detail(outcome::Kind::internal, "fragment outside a dialog"));
}

// The pending descriptor with the answer's words added ("the hearts one": suit hearts;
// "the one in the second column": its location). Empty when the answer names a type that
// cannot be the one asked about.
std::optional<ObjectDescriptor> merge(const ObjectDescriptor& pending,
                                      const ObjectDescriptor& answer, const app::TypeOracle& isa) {
  ObjectDescriptor merged = pending;
  if (answer.referent) merged.referent = answer.referent;
  if (answer.color) merged.color = answer.color;
  for (const auto& [name, value] : answer.features)
    merged.features[name] = value;
  if (answer.location) merged.location = answer.location;
  if (answer.type != pending.type) {
    if (isa(answer.type, pending.type)) {
      merged.type = answer.type;
    } else if (!isa(pending.type, answer.type)) {
      return std::nullopt;
    }
  }
  return merged;
}

// `completed` with the descriptor at `pointer` replaced, read back as a request.
request::Parsed<request::Request> with_descriptor(json completed, const std::string& pointer,
                                                  const ObjectDescriptor& d) {
  completed[json::json_pointer(pointer)] = request::to_json(d);
  return request::from_json(completed);
}

// `request` with `d` at `pointer`, in place of the descriptor there or added where there
// is none; an added goal's landmark comes with its goal ("/process/goal/object": "on" it).
request::Parsed<request::Request> with_added(json request, const std::string& pointer,
                                             const ObjectDescriptor& d) {
  const json::json_pointer at(pointer);
  if (!at.empty() && at.back() == "object" && !request.contains(at.parent_pointer())) {
    request[at.parent_pointer()] = {{"relation", "on"}, {"object", request::to_json(d)}};
    return request::from_json(request);
  }
  return with_descriptor(std::move(request), pointer, d);
}

}  // namespace

app::Outcome SolitaireApplication::carry_out(const request::Request& request,
                                             const app::TypeOracle& isa) {
  if (request.type == request::PredicateType::fragment) return answer_pending(request, isa);
  pending_.reset();
  return run(request, isa);
}

app::Outcome SolitaireApplication::run(const request::Request& request,
                                       const app::TypeOracle& isa) {
  const Game before = game_;
  const bool won_before = is_won(game_.state);
  Context ctx{game_, isa, {}};
  Verdict v = dispatch(request, ctx);
  if (v.status != app::Status::done && v.status != app::Status::answered) game_ = before;
  app::Outcome out;
  out.status = v.status;
  out.said.push_back(std::move(v.said));
  if (v.status == app::Status::done && !won_before && is_won(game_.state))
    out.said.push_back(app::phrase(outcome::Kind::game_won));
  out.answer = std::move(v.answer);
  out.grounded = std::move(ctx.grounded);
  if (v.status == app::Status::clarify && v.ambiguous) {
    // The question is about the descriptor asked of: the request's own, or one put in
    // its place ("turn over a card": which column?) or added ("move the five": where to?).
    request::Request completed = request;
    if (auto put =
            with_added(request::to_json(request), v.ambiguous->pointer, v.ambiguous->described))
      completed = std::move(put).value();
    pending_ = app::Pending{completed, v.ambiguous->pointer, v.ambiguous->candidates};
    out.pending = pending_;
  }
  out.details = {{"game", state_json()}};
  return out;
}

app::Outcome SolitaireApplication::ask_again(const app::Pending& p,
                                             std::optional<app::Phrase> why) {
  const json pending = request::to_json(p.request);
  const json::json_pointer at(p.pointer);
  ObjectDescriptor described;
  if (pending.contains(at)) {
    if (auto d = request::object_from_json(pending.at(at), p.pointer)) described = d.value();
  }
  std::vector<app::Phrase> said;
  if (why) said.push_back(std::move(*why));
  app::Phrase which = app::phrase(outcome::Kind::clarify);
  which.description = described;
  which.candidates = p.candidates;
  said.push_back(std::move(which));
  app::Outcome out = plain(app::Status::clarify, std::move(said));
  pending_ = p;
  out.pending = p;
  return out;
}

app::Outcome SolitaireApplication::answer_pending(const request::Request& r,
                                                  const app::TypeOracle& isa) {
  if (!pending_ || !r.fragment) {
    app::Phrase none = app::phrase(outcome::Kind::no_question);
    if (r.fragment) none.description = *r.fragment;
    return plain(app::Status::error, {std::move(none)});
  }
  const app::Pending p = *pending_;
  const json pending = request::to_json(p.request);
  const json::json_pointer at(p.pointer);
  if (!pending.contains(at)) {
    return plain(app::Status::error,
                 {detail::with_detail(outcome::Kind::internal, "the pending request is unusable")});
  }
  auto asked = request::object_from_json(pending.at(at), p.pointer);
  const auto merged = asked ? merge(asked.value(), *r.fragment, isa) : std::nullopt;
  if (!merged) return ask_again(p, app::phrase(outcome::Kind::not_one_of_them));
  const std::vector<detail::Thing> all = detail::things(game_.state);
  std::vector<std::string> hits;
  for (const detail::Thing* t : detail::fitting(*merged, all, isa)) {
    if (std::find(p.candidates.begin(), p.candidates.end(), t->name) != p.candidates.end())
      hits.push_back(t->name);
  }
  if (hits.empty()) {
    app::Phrase none = app::phrase(outcome::Kind::none_of_them);
    none.description = *merged;
    none.description->givenness = request::Givenness::definite;
    return ask_again(p, std::move(none));
  }
  auto completed = with_descriptor(pending, p.pointer, *merged);
  if (!completed) {
    return plain(app::Status::error,
                 {detail::with_detail(outcome::Kind::bad_answer, completed.error().message)});
  }
  if (hits.size() > 1) return ask_again({completed.value(), p.pointer, hits}, std::nullopt);
  ObjectDescriptor one = *merged;
  one.referent = hits.front();
  pending_.reset();
  auto request = with_descriptor(pending, p.pointer, one);
  if (!request) {
    return plain(app::Status::error, {detail::with_detail(outcome::Kind::internal,
                                                          "the completed request is unusable")});
  }
  app::Outcome out = run(request.value(), isa);
  out.ntuple = request::to_json(request.value());
  return out;
}

app::Outcome SolitaireApplication::refused_ntuple(const request::Error& e) const {
  return plain(
      app::Status::error,
      {detail::with_detail(outcome::Kind::bad_ntuple,
                           (e.pointer.empty() ? std::string("/") : e.pointer) + ": " + e.message)});
}

ReferenceQuery SolitaireApplication::reference_query(const app::TypeOracle& isa) const {
  return [this, isa](const request::ObjectDescriptor& d) {
    std::vector<std::string> names;
    const std::vector<detail::Thing> all = detail::things(game_.state);
    for (const detail::Thing* t : detail::fitting(d, all, isa))
      names.push_back(t->name);
    return names;
  };
}

app::Snapshot SolitaireApplication::snapshot() const {
  return {game_};
}

void SolitaireApplication::restore(const app::Snapshot& s) {
  if (const auto* g = std::any_cast<Game>(&s.state)) {
    game_ = *g;
    pending_.reset();
  }
}

}  // namespace construe::solitaire
