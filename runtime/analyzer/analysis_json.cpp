#include "construe/analyzer/analysis_json.hpp"

namespace construe {

nlohmann::json tree_json(const Table& t, const AnalysisResult& r, const Analysis& a,
                         std::uint32_t node) {
  const ConstructNode& n = a.tree[node];
  nlohmann::json j{{"cxn", std::string(t.construction_name(n.construction))},
                   {"span", {n.begin, n.end}}};
  std::string words;
  for (std::uint32_t i = n.begin; i < n.end; ++i)
    words += (i > n.begin ? " " : "") + r.tokens[i].text;
  j["words"] = words;
  if (!n.role.empty()) j["role"] = n.role;
  if (n.candidate >= 0) {
    const LexicalCandidate& c = r.candidates[static_cast<std::size_t>(n.candidate)];
    if (!c.lemma.empty()) j["lemma"] = c.lemma;
    if (!c.inflection.empty()) j["inflection"] = c.inflection;
    if (!c.value.empty()) j["value"] = c.value;
    if (c.unknown) j["unknown"] = true;
  }
  if (!n.omitted.empty()) j["omitted"] = n.omitted;
  if (!n.children.empty()) {
    nlohmann::json kids = nlohmann::json::array();
    for (std::uint32_t c : n.children)
      kids.push_back(tree_json(t, r, a, c));
    j["children"] = std::move(kids);
  }
  return j;
}

nlohmann::json analysis_json(const Table& t, std::string_view input, const AnalysisResult& r) {
  nlohmann::json j{{"input", std::string(input)}};
  nlohmann::json tokens = nlohmann::json::array();
  for (const Token& tok : r.tokens)
    tokens.push_back(tok.text);
  j["tokens"] = std::move(tokens);
  j["ok"] = r.ok;
  j["partial"] = r.partial;
  j["analyses"] = r.analyses.size();
  if (!r.error.empty()) j["error"] = r.error;
  if (!r.stopped_by.empty()) j["stopped_by"] = r.stopped_by;
  if (!r.unknown_words.empty()) {
    nlohmann::json u = nlohmann::json::array();
    for (std::uint32_t p : r.unknown_words)
      u.push_back({{"word", r.tokens[p].text}, {"position", p + 1}});
    j["unknown_words"] = std::move(u);
    j["messages"] = unknown_word_messages(r);
  }
  if (!r.left_out.empty()) {
    nlohmann::json l = nlohmann::json::array();
    for (std::uint32_t p : r.left_out)
      l.push_back({{"word", r.tokens[p].text}, {"position", p + 1}});
    j["left_out"] = std::move(l);
  }
  if (!r.analyses.empty()) {
    const Analysis& best = r.analyses.front();
    j["cost"] = best.cost;
    if (best.roots.size() == 1) {
      j["tree"] = tree_json(t, r, best, best.roots.front());
    } else {
      nlohmann::json roots = nlohmann::json::array();
      for (std::uint32_t root : best.roots)
        roots.push_back(tree_json(t, r, best, root));
      j["roots"] = std::move(roots);
    }
    j["semspec"] = best.semspec.to_json();
    nlohmann::json costs = nlohmann::json::array();
    for (const Analysis& a : r.analyses)
      costs.push_back(a.cost);
    j["costs"] = std::move(costs);
  }
  j["time_us"] = r.stats.microseconds;
  return j;
}

}  // namespace construe
