// `ecgc dump`: what a table holds, for a grammar engineer: how a construction was flattened
// (inherited constituents and constraints, its canonical feature structure), a schema's
// roles, a type's place in its lattice, what a word maps to.
#include <boost/program_options.hpp>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "construe/table/table.hpp"

namespace ecgc::cli {
namespace po = boost::program_options;
namespace fmt = construe::format;

namespace {

std::string type_text(const construe::Table& t, std::uint32_t id) {
  if (id == fmt::kNone) return "untyped";
  std::string name(t.type_name(id));
  return t.lattice_of(id) == fmt::Lattice::Ontology ? "@" + name : name;
}

// Prints a feature structure as an indented tree; a node seen before is shown as #n.
void print_fs(std::ostream& out, const construe::Table& t, std::uint32_t begin,
              std::uint32_t count) {
  auto nodes = t.nodes(begin, count);
  if (nodes.empty()) {
    out << "  (no instance: its constraints do not unify)\n";
    return;
  }
  std::vector<int> ids(nodes.size(), -1);
  int next_id = 0;
  struct Item {
    std::uint32_t node;
    std::string label;
    int depth;
  };
  std::vector<Item> stack{{0, "root", 1}};
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    const fmt::NodeRecord& n = nodes[it.node];
    out << std::string(static_cast<std::size_t>(it.depth) * 2, ' ') << it.label << ": ";
    if (ids[it.node] >= 0) {
      out << "-> #" << ids[it.node] << '\n';
      continue;
    }
    ids[it.node] = next_id++;
    out << '#' << ids[it.node] << ' ' << type_text(t, n.type);
    if (n.flags & fmt::kNegated) out << " (negated)";
    if (n.flags & fmt::kUnidirectional) out << " (at most)";
    if (n.atom != fmt::kNone) out << " = \"" << t.str(n.atom) << '"';
    out << '\n';
    auto arcs = t.arcs(n);
    for (auto a = arcs.rbegin(); a != arcs.rend(); ++a) {
      stack.push_back({a->target, std::string(t.str(a->role)), it.depth + 1});
    }
  }
}

std::string cost_text(double c) {
  return c <= -1e299 ? "never" : std::to_string(c);
}

void dump_construction(const construe::Table& t, construe::ConstructionIndex c) {
  const fmt::ConstructionRecord& r = t.construction(c);
  std::cout << "construction " << t.construction_name(c) << "\n  kind: "
            << ((r.flags & fmt::kGeneral)   ? "general"
                : (r.flags & fmt::kLexical) ? "lexical"
                : (r.flags & fmt::kPhrasal) ? "phrasal"
                                            : "morphological")
            << (r.flags & fmt::kUnknownWord ? " (the unknown-word fallback)" : "")
            << "\n  parents:";
  for (std::uint32_t p : t.parents(r.type))
    std::cout << ' ' << t.type_name(p);
  std::cout << "\n  poles: constructional " << type_text(t, r.constructional_type) << ", form "
            << type_text(t, r.form_type) << ", meaning " << type_text(t, r.meaning_type) << '\n';
  if (r.orth != fmt::kNone) std::cout << "  orth: \"" << t.str(r.orth) << "\"\n";
  std::cout << "  concrete subtypes: " << r.concrete_subtypes << '\n';
  auto ks = t.constituents(r);
  if (!ks.empty()) std::cout << "  constituents:\n";
  for (const fmt::ConstituentRecord& k : ks) {
    std::cout << "    " << (k.flags & fmt::kOptional ? "optional " : "") << t.str(k.name) << ": "
              << type_text(t, k.type) << "   local " << cost_text(k.local_cost) << ", omitted "
              << cost_text(k.omit_cost) << ", expansion " << cost_text(k.expansion_cost);
    if (k.predecessors) {
      std::cout << ", after";
      for (std::size_t i = 0; i < ks.size(); ++i) {
        if ((k.predecessors >> i) & 1u) std::cout << ' ' << t.str(ks[i].name);
      }
    }
    std::size_t fillers = 0;
    for (std::uint64_t w : t.fillers(k))
      fillers += static_cast<std::size_t>(__builtin_popcountll(w));
    std::cout << ", " << fillers << " fillers\n";
  }
  std::cout << "  constraints (own first, then inherited):\n";
  for (std::uint32_t s : t.constraint_texts(r.constraints_begin, r.constraints_count)) {
    std::cout << "    " << t.str(s) << '\n';
  }
  std::cout << "  canonical feature structure:\n";
  print_fs(std::cout, t, r.nodes_begin, r.nodes_count);
}

void dump_schema(const construe::Table& t, const fmt::SchemaRecord& s) {
  std::cout << "schema " << t.type_name(s.type) << "\n  parents:";
  for (std::uint32_t p : t.parents(s.type))
    std::cout << ' ' << t.type_name(p);
  std::cout << "\n  roles (inherited included):\n";
  for (const fmt::RoleRecord& r : t.roles(s)) {
    std::cout << "    " << t.str(r.name) << ": " << type_text(t, r.type)
              << (r.kind == static_cast<std::uint32_t>(fmt::RoleKind::Evoked) ? " (evoked)" : "");
    if (r.declared_in != fmt::kNone && r.declared_in != s.type) {
      std::cout << "   from " << t.type_name(r.declared_in);
    }
    std::cout << '\n';
  }
  std::cout << "  constraints:\n";
  for (std::uint32_t c : t.constraint_texts(s.constraints_begin, s.constraints_count)) {
    std::cout << "    " << t.str(c) << '\n';
  }
}

void dump_type(const construe::Table& t, std::uint32_t id) {
  static constexpr const char* kLattice[] = {"schema", "construction", "map", "situation",
                                             "ontology"};
  std::cout << kLattice[t.types()[id].lattice] << " type " << t.type_name(id) << "\n  parents:";
  for (std::uint32_t p : t.parents(id))
    std::cout << ' ' << t.type_name(p);
  const fmt::LatticeRecord& l = t.lattice(t.lattice_of(id));
  std::cout << "\n  ancestors:";
  for (std::uint32_t o = l.first_type; o < l.first_type + l.count; ++o) {
    if (o != id && t.subtype(id, o)) std::cout << ' ' << t.type_name(o);
  }
  std::cout << "\n  subtypes:";
  for (std::uint32_t o = l.first_type; o < l.first_type + l.count; ++o) {
    if (o != id && t.subtype(o, id)) std::cout << ' ' << t.type_name(o);
  }
  std::cout << '\n';
}

void dump_word(const construe::Table& t, const std::string& w) {
  bool any = false;
  for (const fmt::OrthRecord& o : t.orths(w)) {
    any = true;
    std::cout << "'" << w << "' is the orth of lexical construction "
              << t.construction_name(o.construction) << '\n';
  }
  if (const fmt::FormRecord* f = t.form(w)) {
    for (const fmt::AnalysisRecord& a : t.analyses(*f)) {
      any = true;
      std::string_view key = t.str(t.inflections()[a.inflection].key);
      std::cout << "'" << w << "' is a form of lemma '" << t.str(a.lemma) << "' (" << key << ")";
      auto entries = t.entries(t.str(a.lemma), a.inflection);
      if (entries.empty()) std::cout << ": no token of the grammar takes it";
      std::cout << '\n';
      for (const fmt::LexEntryRecord& e : entries) {
        std::cout << "  token -> " << t.construction_name(e.construction) << ":\n";
        print_fs(std::cout, t, e.nodes_begin, e.nodes_count);
      }
    }
  }
  if (!any) std::cout << "'" << w << "' is not in the table (an unknown word)\n";
}

void dump_summary(const construe::Table& t) {
  const fmt::ParametersRecord& p = t.parameters();
  std::size_t general = 0, lexical = 0, phrasal = 0;
  for (const auto& c : t.constructions()) {
    general += (c.flags & fmt::kGeneral) ? 1 : 0;
    lexical += (c.flags & fmt::kLexical) ? 1 : 0;
    phrasal += (c.flags & fmt::kPhrasal) ? 1 : 0;
  }
  std::cout << "grammar " << t.str(p.grammar_name) << ": " << t.size_bytes() << " bytes, checksum "
            << std::hex << t.checksum() << std::dec << "\n  " << t.types().size() << " types, "
            << t.schemas().size() << " schemas, " << t.constructions().size() << " constructions ("
            << phrasal << " phrasal, " << lexical << " lexical, " << general << " general)\n  "
            << t.all_orths().size() << " orths, " << t.tokens().size() << " tokens, "
            << t.forms().size() << " word forms, " << t.inflections().size() << " inflections, "
            << t.all_entries().size() << " lexical entries\n  beam " << p.beam_size << ", analyses "
            << p.num_analyses << ", multi-root penalty " << p.multi_root_penalty << ", robust "
            << ((p.flags & fmt::kRobust) ? "yes" : "no") << '\n';
}

}  // namespace

int run_dump(Args args) {
  std::string path, cxn, schema, type, word;
  po::options_description opts("ecgc dump TABLE.ecgt [options]");
  opts.add_options()("help,h", "show this help")("cxn", po::value<std::string>(&cxn),
                                                 "a construction")(
      "schema", po::value<std::string>(&schema), "a schema")("type", po::value<std::string>(&type),
                                                             "a type of any lattice")(
      "word", po::value<std::string>(&word), "what a word maps to");
  po::options_description all;
  all.add(opts).add_options()("table", po::value<std::string>(&path));
  po::positional_options_description pos;
  pos.add("table", 1);
  po::variables_map vm;
  try {
    std::vector<std::string> words(args.begin(), args.end());
    po::store(po::command_line_parser(words).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "ecgc dump: " << e.what() << '\n' << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts;
    return 0;
  }
  if (path.empty()) {
    std::cerr << "ecgc dump: missing TABLE argument\n" << opts;
    return 2;
  }
  auto table = construe::Table::open(path);
  if (!table) {
    std::cerr << "ecgc dump: " << table.error().message << '\n';
    return 2;
  }
  const construe::Table& t = table.value();
  if (!cxn.empty()) {
    auto id = t.find_type(fmt::Lattice::Construction, cxn);
    if (!id) {
      std::cerr << "ecgc dump: no construction named '" << cxn << "'\n";
      return 1;
    }
    dump_construction(t, t.construction_of(*id));
  } else if (!schema.empty()) {
    auto id = t.find_type(fmt::Lattice::Schema, schema);
    if (!id) {
      std::cerr << "ecgc dump: no schema named '" << schema << "'\n";
      return 1;
    }
    dump_schema(t, t.schemas()[*id - t.lattice(fmt::Lattice::Schema).first_type]);
  } else if (!type.empty()) {
    std::optional<std::uint32_t> id;
    std::string name = type[0] == '@' ? type.substr(1) : type;
    for (std::uint32_t l = 0; l < fmt::kLatticeCount && !id; ++l) {
      if (type[0] == '@' && l != static_cast<std::uint32_t>(fmt::Lattice::Ontology)) continue;
      id = t.find_type(static_cast<fmt::Lattice>(l), name);
    }
    if (!id) {
      std::cerr << "ecgc dump: no type named '" << type << "'\n";
      return 1;
    }
    dump_type(t, *id);
  } else if (!word.empty()) {
    dump_word(t, word);
  } else {
    dump_summary(t);
  }
  return 0;
}

}  // namespace ecgc::cli
