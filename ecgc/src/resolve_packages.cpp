// Package selection (ecg-language.md section 4.10): the wanted set is `global` plus every
// PACKAGE_NAME, closed under imports; a definition is kept when its package is wanted and
// its import-path group is the first one that defines a package of that name.
#include <algorithm>
#include <map>
#include <set>

#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

constexpr std::string_view kGlobal = "global";

struct PackageIndex {
  // package -> the groups that define it, in order
  std::map<std::string, std::vector<std::size_t>, std::less<>> defined_in;
  // (package, group) -> imports written while that package was current
  std::map<std::pair<std::string, std::size_t>, std::vector<const ast::ImportDecl*>> imports;
  // (package, group) -> first `package` statement, for locations
  std::map<std::pair<std::string, std::size_t>, Span> first_decl;
  std::map<std::pair<std::string, std::size_t>, std::size_t> definition_count;
};

PackageIndex index_packages(const Project& project) {
  PackageIndex ix;
  for (std::size_t g = 0; g < project.groups.size(); ++g) {
    auto note_defined = [&](const std::string& p) {
      auto& groups = ix.defined_in[p];
      if (groups.empty() || groups.back() != g) groups.push_back(g);
    };
    for (const ast::GrammarFile& f : project.groups[g].files) {
      for (const ast::PackageDecl& p : f.packages) {
        note_defined(p.name.text);
        ix.first_decl.try_emplace({p.name.text, g}, p.span);
      }
      for (const ast::ImportDecl& i : f.imports)
        ix.imports[{i.package, g}].push_back(&i);
      for (const ast::Definition& d : f.definitions) {
        note_defined(d.package);
        ++ix.definition_count[{d.package, g}];
      }
    }
  }
  return ix;
}

// The group that owns `package`: the first that defines it (`global`: the first group).
std::optional<std::size_t> owner_group(const PackageIndex& ix, std::string_view package,
                                       std::size_t group_count) {
  if (package == kGlobal) return group_count > 0 ? std::optional<std::size_t>(0) : std::nullopt;
  auto it = ix.defined_in.find(package);
  if (it == ix.defined_in.end()) return std::nullopt;
  return it->second.front();
}

std::string group_list(const Project& project) {
  std::string s;
  for (const ImportGroup& g : project.groups) {
    if (!s.empty()) s += ", ";
    s += g.path;
  }
  return s.empty() ? "(none)" : s;
}

std::set<std::string, std::less<>> wanted_packages(ResolveContext& ctx, const PackageIndex& ix) {
  const Project& project = ctx.project;
  std::set<std::string, std::less<>> wanted{std::string(kGlobal)};
  // A file checked on its own (no prefs) is checked whole, whatever its packages are called.
  if (!project.prefs) {
    for (const auto& [package, groups] : ix.defined_in)
      wanted.insert(package);
  }
  std::vector<std::string> work;
  for (std::size_t i = 0; i < project.package_names.size(); ++i) {
    const std::string& p = project.package_names[i];
    if (p != kGlobal && !ix.defined_in.contains(p)) {
      Span at = i < project.package_name_spans.size() ? project.package_name_spans[i] : Span{};
      ctx.report("unknown-package", at,
                 "package '" + p + "' named in PACKAGE_NAME is not defined by any grammar file " +
                     "under IMPORT_PATHS (" + group_list(project) + ")");
      ctx.unknown_packages.push_back(ctx.diags.items().size() - 1);
      continue;
    }
    if (wanted.insert(p).second) work.push_back(p);
  }
  while (!work.empty()) {
    std::string p = std::move(work.back());
    work.pop_back();
    std::optional<std::size_t> g = owner_group(ix, p, project.groups.size());
    if (!g) continue;
    auto it = ix.imports.find({p, *g});
    if (it == ix.imports.end()) continue;
    for (const ast::ImportDecl* imp : it->second) {
      const std::string& q = imp->name.text;
      if (!ix.defined_in.contains(q) && q != kGlobal) {
        ctx.report("unknown-import", imp->name.span,
                   "package '" + p + "' imports '" + q + "', which no grammar file defines");
        continue;
      }
      if (wanted.insert(q).second) work.push_back(q);
    }
  }
  return wanted;
}

void report_shadowed(ResolveContext& ctx, const PackageIndex& ix,
                     const std::set<std::string, std::less<>>& wanted) {
  for (const auto& [package, groups] : ix.defined_in) {
    if (!wanted.contains(package) || package == kGlobal) continue;
    for (std::size_t k = 1; k < groups.size(); ++k) {
      std::size_t g = groups[k];
      auto count = ix.definition_count.find({package, g});
      if (count == ix.definition_count.end() || count->second == 0) continue;
      auto decl = ix.first_decl.find({package, g});
      Span at = decl != ix.first_decl.end() ? decl->second : Span{};
      auto& d = ctx.report(
          "shadowed-package", at,
          "package '" + package + "' under " + ctx.project.groups[g].path + " is hidden by the " +
              "package of the same name under " + ctx.project.groups[groups.front()].path +
              " (the first import path wins): its " + std::to_string(count->second) +
              " definitions are not part of the grammar");
      auto first = ix.first_decl.find({package, groups.front()});
      if (first != ix.first_decl.end()) d.notes.push_back({first->second, "the package used"});
    }
  }
}

void report_file_without_package(ResolveContext& ctx) {
  for (const ImportGroup& group : ctx.project.groups) {
    for (const ast::GrammarFile& f : group.files) {
      if (f.definitions.empty() || f.definitions.front().package_declared_in_file) continue;
      const ast::Definition& d = f.definitions.front();
      ctx.report("file-without-package", d.span,
                 "this file has no 'package' statement before its first definition, so its "
                 "definitions get the package in force from the previous file ('" +
                     d.package + "'); declare a package");
    }
  }
}

// Packages that a closure of the imports selects and the ICSI loader's passes do not reach:
// reported once each, at an import of it by a selected package.
void report_unreached(ResolveContext& ctx, const PackageIndex& ix,
                      const std::set<std::string, std::less<>>& wanted,
                      const std::map<std::string, std::size_t, std::less<>>& counts) {
  for (const auto& [package, count] : counts) {
    const ast::ImportDecl* at = nullptr;
    for (const auto& [key, imports] : ix.imports) {
      if (!wanted.contains(key.first) || ctx.unreached_packages.contains(key.first)) continue;
      for (const ast::ImportDecl* imp : imports) {
        if (imp->name.text == package && !at) at = imp;
      }
    }
    if (!at) {  // imported only by packages that are themselves out of reach
      for (const auto& [key, imports] : ix.imports) {
        for (const ast::ImportDecl* imp : imports) {
          if (imp->name.text == package && !at) at = imp;
        }
      }
    }
    ctx.report("import-not-followed", at ? at->name.span : Span{},
               "package '" + package + "' is imported by " + (at ? "'" + at->package + "'" : "") +
                   ", but the ICSI loader, which follows imports only one step per import path, "
                   "does not reach it: its " +
                   std::to_string(count) + (count == 1 ? " definition is" : " definitions are") +
                   " not part of the grammar (select it in PACKAGE_NAME to keep them)");
  }
}

void add_definition(ResolveContext& ctx, const ast::Definition& d) {
  Grammar& g = ctx.grammar;
  Lattice l = lattice_of(d.kind);
  if (!g.find(l, d.name.text) && !room_for_definition(ctx, l, d.name.span)) return;
  auto [it, inserted] =
      g.index[static_cast<int>(l)].try_emplace(d.name.text, static_cast<std::uint32_t>(0));
  if (!inserted) {
    const ast::Definition* first = l == Lattice::Construction ? g.constructions[it->second].def
                                   : l == Lattice::Schema     ? g.schemas[it->second].def
                                   : l == Lattice::Map        ? g.maps[it->second].def
                                                              : g.situations[it->second].def;
    auto& diag =
        ctx.report("duplicate-definition", d.name.span,
                   std::string(lattice_name(l)) + " '" + d.name.text + "' is defined twice");
    diag.notes.push_back({first->name.span, "first definition"});
    return;
  }
  if (l == Lattice::Construction) {
    it->second = static_cast<std::uint32_t>(g.constructions.size());
    ConstructionInfo c;
    c.name = d.name.text;
    c.def = &d;
    c.general = d.general;
    g.constructions.push_back(std::move(c));
    return;
  }
  auto& list = l == Lattice::Schema ? g.schemas : l == Lattice::Map ? g.maps : g.situations;
  it->second = static_cast<std::uint32_t>(list.size());
  SchemaInfo s;
  s.name = d.name.text;
  s.lattice = l;
  s.def = &d;
  list.push_back(std::move(s));
}

}  // namespace

void select_definitions(ResolveContext& ctx) {
  const Project& project = ctx.project;
  PackageIndex ix = index_packages(project);
  std::set<std::string, std::less<>> wanted = wanted_packages(ctx, ix);
  // A file checked on its own has no import passes: everything in it is wanted.
  std::vector<std::set<std::string, std::less<>>> reached;
  if (project.prefs) reached = icsi_declared_packages(project);
  report_shadowed(ctx, ix, wanted);
  report_file_without_package(ctx);
  for (const auto& [key, imports] : ix.imports) {
    for (const ast::ImportDecl* imp : imports) {
      auto& list = ctx.importers[imp->name.text];
      if (std::find(list.begin(), list.end(), key.first) == list.end()) {
        list.push_back(key.first);
      }
    }
  }

  std::map<std::string, std::size_t, std::less<>> unreached_counts;
  for (std::size_t gi = 0; gi < project.groups.size(); ++gi) {
    for (const ast::GrammarFile& f : project.groups[gi].files) {
      for (const ast::Definition& d : f.definitions) {
        std::optional<std::size_t> owner = owner_group(ix, d.package, project.groups.size());
        bool mine = owner && *owner == gi;
        bool in_reach = !project.prefs || reached[gi].contains(d.package);
        bool selected = wanted.contains(d.package) && mine && in_reach;
        ctx.all_definitions.emplace(d.name.text, DefinitionRef{&d, gi, selected});
        if (!selected) {
          if (!wanted.contains(d.package)) ctx.unselected_packages.insert(d.package);
          if (wanted.contains(d.package) && mine && !in_reach) {
            ctx.unreached_packages.insert(d.package);
            ++unreached_counts[d.package];
          }
          continue;
        }
        if (d.kind == ast::DefinitionKind::Map || d.kind == ast::DefinitionKind::Situation) {
          ctx.report("map-or-situation-dropped", d.name.span,
                     std::string(d.kind == ast::DefinitionKind::Map ? "map" : "situation") + " '" +
                         d.name.text +
                         "' is read but dropped: the ICSI loader keeps only schemas and "
                         "constructions, and so does ecgc");
          continue;
        }
        add_definition(ctx, d);
      }
    }
  }
  report_unreached(ctx, ix, wanted, unreached_counts);
  for (const auto& p : ctx.unreached_packages)
    wanted.erase(p);
  ctx.grammar.packages.assign(wanted.begin(), wanted.end());
}

bool room_for_definition(ResolveContext& ctx, Lattice l, Span span) {
  if (ctx.grammar.lattice_size(l) < kMaxDefinitions) return true;
  bool& reported = ctx.over_limit[static_cast<int>(l)];
  if (!reported) {
    ctx.report("too-many-definitions", span,
               "more than " + std::to_string(kMaxDefinitions) + " " + std::string(lattice_name(l)) +
                   " definitions: ecgc keeps an ancestor set per type, which grows with the "
                   "square of their number; this one and every later one are ignored");
    reported = true;
  }
  return false;
}

namespace {

// Why `package` is not selected: no PACKAGE_NAME names it, and its importers (if any) are not
// selected either, which is what makes a name such as ROOT unreachable.
std::string why_unselected(const ResolveContext& ctx, const std::string& package) {
  auto it = ctx.importers.find(package);
  if (it == ctx.importers.end() || it->second.empty()) {
    return "no PACKAGE_NAME entry names it and no package imports it";
  }
  std::string list;
  for (std::size_t i = 0; i < it->second.size() && i < 4; ++i) {
    list += (i ? ", '" : "'") + it->second[i] + "'";
  }
  if (it->second.size() > 4) list += " and " + std::to_string(it->second.size() - 4) + " more";
  return "no PACKAGE_NAME entry names it, and the packages that import it (" + list +
         ") are not selected either";
}

}  // namespace

void add_where_defined_note(ResolveContext& ctx, Diagnostic& d, std::string_view name) {
  auto range = ctx.all_definitions.equal_range(std::string(name));
  for (auto it = range.first; it != range.second; ++it) {
    const DefinitionRef& ref = it->second;
    std::string kind = ref.def->kind == ast::DefinitionKind::Construction ? "a construction"
                       : ref.def->kind == ast::DefinitionKind::Schema     ? "a schema"
                       : ref.def->kind == ast::DefinitionKind::Map        ? "a map"
                                                                          : "a situation";
    if (ref.selected) {
      d.notes.push_back({ref.def->name.span, "'" + std::string(name) + "' is " + kind});
      continue;
    }
    std::string why =
        ctx.unreached_packages.contains(ref.def->package)
            ? "which the ICSI loader's import passes do not reach (see import-not-followed)"
        : ctx.unselected_packages.contains(ref.def->package)
            ? "which is not selected: " + why_unselected(ctx, ref.def->package)
            : "which is hidden by a package of the same name under an earlier import path";
    d.notes.push_back({ref.def->name.span, "'" + std::string(name) + "' is " + kind +
                                               " in package '" + ref.def->package + "', " + why});
  }
}

void report_missing(ResolveContext& ctx, CheckRef check, Span span, std::string message,
                    const std::string& name) {
  constexpr std::size_t kListedUses = 3;
  auto it = ctx.missing_names.find(name);
  if (it == ctx.missing_names.end()) {
    auto& d = ctx.report(check, span, std::move(message));
    add_where_defined_note(ctx, d, name);
    ctx.missing_names.emplace(name, ResolveContext::MissingName{ctx.diags.items().size() - 1, 0});
    return;
  }
  ResolveContext::MissingName& m = it->second;
  if (++m.more <= kListedUses) {
    ctx.diags.items()[m.diagnostic].notes.push_back({span, "'" + name + "' is also used here"});
  }
}

namespace {

// "ROOT, Bar, Foo and 12 more": the undefined names, sorted (a missing ROOT first), the
// first few spelled out.
std::string missing_name_list(const ResolveContext& ctx) {
  constexpr std::size_t kListedNames = 8;
  std::vector<std::string> names;
  for (const auto& [name, m] : ctx.missing_names)
    names.push_back(name);
  std::sort(names.begin(), names.end());
  if (ctx.grammar.root == kNoIndex) names.insert(names.begin(), "ROOT");
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < kListedNames; ++i) {
    text += (i == 0 ? "" : ", ") + names[i];
  }
  if (names.size() > kListedNames) {
    text += " and " + std::to_string(names.size() - kListedNames) + " more";
  }
  return text;
}

}  // namespace

void finish_missing_reports(ResolveContext& ctx) {
  constexpr std::size_t kListedUses = 3;
  for (auto& [name, m] : ctx.missing_names) {
    if (m.more <= kListedUses) continue;
    ctx.diags.items()[m.diagnostic].notes.push_back(
        {Span{},
         std::to_string(m.more - kListedUses) + " more uses of '" + name + "' are not listed"});
  }
  // A package that does not exist cannot say what it would have defined; what the grammar
  // lacks is the best account of the damage.
  std::string lacking = missing_name_list(ctx);
  for (std::size_t i : ctx.unknown_packages) {
    Diagnostic& d = ctx.diags.items()[i];
    d.notes.push_back({d.span, lacking.empty() ? "the rest of the grammar does not miss any name"
                                               : "without it the grammar lacks names it uses: " +
                                                     lacking + " (each has its own error)"});
  }
}

}  // namespace ecgc::detail
