#include "ecgc/suggest.hpp"

#include <algorithm>
#include <vector>

namespace ecgc {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {

template <class Name>
std::string nearest(std::string_view wrong, std::span<const Name> names) {
  std::string_view best;
  std::size_t best_distance = std::max<std::size_t>(2, wrong.size() / 3) + 1;
  for (const Name& n : names) {
    std::string_view name(n);
    if (name == wrong) continue;
    std::size_t d = edit_distance(name, wrong);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return std::string(best);
}

}  // namespace

std::string nearest_name(std::string_view wrong, std::span<const std::string_view> names) {
  return nearest(wrong, names);
}

std::string nearest_name(std::string_view wrong, std::span<const std::string> names) {
  return nearest(wrong, names);
}

}  // namespace ecgc
