// The packages the ICSI loader selects, import path by import path (ecg-language.md 4.10).
//
// The ICSI loader does not close the selection under imports. It keeps a map from each
// imported package to the packages that import it, merged group by group (a later group's
// entry for the same imported package replaces the earlier one), and before taking a group's
// definitions it sweeps that map once: an imported package joins the selection when one of
// its importers is already in it. A chain of imports is therefore followed only as far as
// the sweeps reach, and how far one sweep reaches depends on the order in which it visits
// the map: a Java HashMap's order, which is reproduced here (bucket by String.hashCode, then
// insertion order within a bucket, with the table sizes HashMap grows through).
#include <algorithm>
#include <cstdint>
#include <map>

#include "construe/text/utf8.hpp"
#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

// java.lang.String.hashCode over the UTF-16 code units of a UTF-8 name (a byte that is not
// UTF-8 counts as one unit of its own value; the readers have reported it already).
std::int32_t java_string_hash(std::string_view s) {
  std::uint32_t h = 0;
  auto add = [&](std::uint32_t unit) { h = 31u * h + unit; };
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    std::size_t len = construe::text::decode_utf8(s, i, cp);
    if (len == 0) {
      cp = static_cast<unsigned char>(s[i]);
      len = 1;
    }
    if (cp >= 0x10000) {
      add(0xD800u + ((static_cast<std::uint32_t>(cp) - 0x10000u) >> 10));
      add(0xDC00u + ((static_cast<std::uint32_t>(cp) - 0x10000u) & 0x3FFu));
    } else {
      add(static_cast<std::uint32_t>(cp));
    }
    i += len;
  }
  return static_cast<std::int32_t>(h);
}

// The iteration order of a java.util.HashMap<String, ...> (JDK 8 and later) built by put and
// putAll; values are kept alongside. Bins never hold the 8 entries that would make them trees.
class JavaHashMap {
 public:
  using Value = std::vector<std::string>;

  Value* find(const std::string& key) {
    auto it = index_.find(key);
    return it == index_.end() ? nullptr : &entries_[it->second].value;
  }

  void put(const std::string& key, Value value) {
    if (Value* v = find(key)) {
      *v = std::move(value);
      return;
    }
    if (capacity_ == 0) resize();
    index_.emplace(key, entries_.size());
    std::uint32_t h = static_cast<std::uint32_t>(java_string_hash(key));
    entries_.push_back({key, h ^ (h >> 16), std::move(value)});
    if (entries_.size() > threshold_) resize();
  }

  // HashMap.putAll: presizes an unallocated table for the incoming count, then puts each
  // entry in the other map's order.
  void put_all(const JavaHashMap& other) {
    std::size_t s = other.entries_.size();
    if (s == 0) return;
    if (capacity_ == 0) {
      auto t = static_cast<std::size_t>(static_cast<float>(s) / 0.75f + 1.0f);
      if (t > threshold_) threshold_ = table_size_for(t);
    } else {
      while (s > threshold_)
        resize();
    }
    for (const Entry* e : other.ordered())
      put(e->key, e->value);
  }

  struct Entry {
    std::string key;
    std::uint32_t spread_hash;
    Value value;
  };

  // The entries as a HashMap iterates them: by bin, and within a bin by insertion (a resize
  // splits a bin keeping the relative order, and new entries go to a bin's end).
  std::vector<const Entry*> ordered() const {
    std::vector<const Entry*> out;
    for (const Entry& e : entries_)
      out.push_back(&e);
    std::stable_sort(out.begin(), out.end(), [&](const Entry* a, const Entry* b) {
      return (a->spread_hash & (capacity_ - 1)) < (b->spread_hash & (capacity_ - 1));
    });
    return out;
  }

 private:
  static std::size_t table_size_for(std::size_t n) {
    std::size_t c = 1;
    while (c < n)
      c <<= 1;
    return c;
  }

  void resize() {
    if (capacity_ > 0) {
      std::size_t old = capacity_;
      capacity_ *= 2;
      threshold_ = old >= 16 ? threshold_ * 2
                             : static_cast<std::size_t>(static_cast<float>(capacity_) * 0.75f);
    } else if (threshold_ > 0) {
      capacity_ = threshold_;
      threshold_ = static_cast<std::size_t>(static_cast<float>(capacity_) * 0.75f);
    } else {
      capacity_ = 16;
      threshold_ = 12;
    }
  }

  std::size_t capacity_ = 0;
  std::size_t threshold_ = 0;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

// One group's map, imported package -> importers, in the order the imports are read.
JavaHashMap group_relations(const ImportGroup& group) {
  JavaHashMap rel;
  for (const ast::GrammarFile& f : group.files) {
    for (const ast::ImportDecl& i : f.imports) {
      if (JavaHashMap::Value* importers = rel.find(i.name.text)) {
        if (std::find(importers->begin(), importers->end(), i.package) == importers->end()) {
          importers->push_back(i.package);
        }
      } else {
        rel.put(i.name.text, {i.package});
      }
    }
  }
  return rel;
}

}  // namespace

std::vector<std::set<std::string, std::less<>>> icsi_declared_packages(const Project& project) {
  std::vector<std::string> declared{"global"};
  for (const std::string& p : project.package_names)
    declared.push_back(p);
  auto is_declared = [&](const std::string& p) {
    return std::find(declared.begin(), declared.end(), p) != declared.end();
  };
  JavaHashMap relations;
  std::vector<std::set<std::string, std::less<>>> out;
  for (const ImportGroup& group : project.groups) {
    relations.put_all(group_relations(group));
    for (const JavaHashMap::Entry* e : relations.ordered()) {
      for (const std::string& importer : e->value) {
        if (is_declared(importer) && !is_declared(e->key)) declared.push_back(e->key);
      }
    }
    out.emplace_back(declared.begin(), declared.end());
  }
  return out;
}

}  // namespace ecgc::detail
