// The ASCII picture of a state.
#include <algorithm>

#include "construe/solitaire/picture.hpp"

namespace construe::solitaire {

namespace {

constexpr std::size_t kCell = 4;  // "10H" and a space
constexpr std::size_t kWasteShown = 3;

std::string face(const PlacedCard& pc) {
  return pc.face_up ? short_name(pc.card) : "##";
}

// Cells padded to kCell columns, without trailing spaces.
std::string row(const std::vector<std::string>& cells) {
  std::string line;
  for (const std::string& cell : cells) {
    line += cell;
    line.append(kCell - std::min(kCell - 1, cell.size()), ' ');
  }
  while (!line.empty() && line.back() == ' ')
    line.pop_back();
  return line + "\n";
}

std::string top_line(const State& s) {
  std::string line = s.stock.empty() ? "--" : "## " + std::to_string(s.stock.size());
  line += "  ";
  if (s.waste.empty()) line += "--";
  const std::size_t shown = std::min(kWasteShown, s.waste.size());
  for (std::size_t i = s.waste.size() - shown; i < s.waste.size(); ++i) {
    line += short_name(s.waste[i].card);
    if (i + 1 < s.waste.size()) line += ' ';
  }
  for (std::size_t f = 0; f < s.foundations.size(); ++f) {
    line += f == 0 ? "    " : " ";
    line += std::string(1, "CDHS"[f]) + ":";
    line += s.foundations[f].empty() ? "--" : short_name(s.foundations[f].back().card);
  }
  return line + "\n";
}

}  // namespace

std::string text_picture(const State& s) {
  std::string out = top_line(s);
  std::vector<std::string> numbers;
  for (int c = 1; c <= kColumns; ++c)
    numbers.push_back(std::to_string(c));
  out += row(numbers);
  std::size_t height = 0;
  for (const Pile& p : s.tableau)
    height = std::max(height, p.size());
  for (std::size_t r = 0; r < height; ++r) {
    std::vector<std::string> cells;
    for (const Pile& p : s.tableau)
      cells.push_back(r < p.size() ? face(p[r]) : "");
    out += row(cells);
  }
  return out;
}

}  // namespace construe::solitaire
