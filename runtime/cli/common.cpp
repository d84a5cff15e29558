#include "cli/common.hpp"

#include <unistd.h>
#include <filesystem>
#include <iostream>

namespace construe::cli {
namespace po = boost::program_options;

std::string executable_dir() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

void add_table_options(po::options_description& opts, TableOptions& t) {
  opts.add_options()("table,t", po::value<std::string>(&t.table),
                     "the construction table (.ecgt) to use")(
      "lang", po::value<std::string>(&t.lang)->default_value("en"),
      "en or es: the default robot grammar of that language");
}

std::string default_table_path(const std::string& lang) {
  return (std::filesystem::path(executable_dir()) / ".." / "share" / (lang + "-robot.ecgt"))
      .lexically_normal()
      .string();
}

std::optional<Table> open_table(const TableOptions& t, std::string_view command) {
  std::string path = t.table;
  if (path.empty()) {
    if (t.lang != "en" && t.lang != "es") {
      std::cerr << "ecg " << command << ": --lang must be en or es (or give a table with -t)\n";
      return std::nullopt;
    }
    path = default_table_path(t.lang);
  }
  auto table = Table::open(path);
  if (!table) {
    std::cerr << "ecg " << command << ": " << table.error().message << '\n';
    return std::nullopt;
  }
  return std::move(table).value();
}

int parse_args(Args args, po::options_description& opts, std::vector<std::string>& positional,
               std::string_view usage) {
  po::options_description all;
  all.add(opts);
  all.add_options()("positional", po::value<std::vector<std::string>>(&positional));
  po::positional_options_description pos;
  pos.add("positional", -1);
  po::variables_map vm;
  try {
    std::vector<std::string> words(args.begin(), args.end());
    po::store(po::command_line_parser(words).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "ecg: " << e.what() << "\nusage: " << usage << '\n' << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << "usage: " << usage << '\n' << opts;
    return 0;
  }
  return -1;
}

std::vector<std::string> read_sentences(const std::vector<std::string>& positional,
                                        std::istream& in) {
  if (!positional.empty()) return positional;
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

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

nlohmann::json understand(const Table& table, Analyzer& analyzer, const Specializer& specializer,
                          Discourse& discourse, const std::string& sentence,
                          const ReferenceQuery* world, AnalysisResult* analysis_out) {
  AnalysisResult r = analyzer.analyze(sentence);
  nlohmann::json ntuple;
  if (r.analyses.empty() || !r.ok) {
    std::vector<std::string> missing = unknown_word_messages(r);
    if (!r.error.empty()) missing.push_back(r.error);
    if (missing.empty()) missing.emplace_back("a complete analysis of the sentence");
    ntuple = Specializer::not_understood(sentence, std::move(missing));
  } else {
    ntuple = discourse.resolve(specializer.specialize(r.analyses.front().semspec, sentence), world);
  }
  (void)table;
  if (analysis_out) *analysis_out = std::move(r);
  return ntuple;
}

}  // namespace construe::cli
