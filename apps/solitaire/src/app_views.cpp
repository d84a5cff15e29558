// The game's views for the dialog engine (JSON, the text picture, the SVG picture, the
// banner), and the task's starting state: a state file or a deal from a seed.
#include <fstream>
#include <sstream>

#include "construe/solitaire/application.hpp"
#include "construe/solitaire/picture.hpp"
#include "construe/solitaire/state_json.hpp"
#include "construe/text/markup.hpp"

namespace construe::solitaire {

namespace {

using nlohmann::json;

constexpr std::string_view kDealFormat = "construe-klondike-deal";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

// {"format": "construe-klondike-deal", "version": 1, "seed": N, "draw": 1 or 3}: every key
// required, no other allowed.
Result<Game, Error> deal_from_json(const json& j) {
  for (const auto& [key, value] : j.items()) {
    if (key != "format" && key != "version" && key != "seed" && key != "draw")
      return failure(Error{"deal file: unknown key '" + key + "'"});
  }
  if (!j.contains("version") || j["version"] != 1)
    return failure(Error{"deal file: version: must be 1"});
  if (!j.contains("seed") || !j["seed"].is_number_unsigned())
    return failure(Error{"deal file: seed: must be a whole number of at least 0"});
  if (!j.contains("draw") || (j["draw"] != 1 && j["draw"] != 3))
    return failure(Error{"deal file: draw: must be 1 or 3"});
  const DrawCount draw = j["draw"] == 3 ? DrawCount::three : DrawCount::one;
  return new_game(j["seed"].get<std::uint64_t>(), draw);
}

// A deal or a state, as the JSON of a state file; `source` names it in the error.
Result<Game, Error> game_from_json(const json& j, std::string_view source) {
  const std::string where(source);
  if (j.is_object() && j.contains("format") && j["format"] == kDealFormat) {
    auto game = deal_from_json(j);
    if (!game) return failure(Error{where + ": " + game.error().message});
    return game;
  }
  auto state = state_from_json(j);
  if (!state) return failure(Error{where + ": " + state.error().message});
  return Game{std::move(state).value(), {}};
}

Result<Game, Error> read_game(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return failure(Error{path.string() + ": cannot be read"});
  std::string text(kMaxStateBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxStateBytes) {
    return failure(
        Error{path.string() + ": larger than " + std::to_string(kMaxStateBytes) + " bytes"});
  }
  const json j = json::parse(text, nullptr, false);
  if (j.is_object() && j.contains("format") && j["format"] == kDealFormat)
    return game_from_json(j, path.string());
  auto state = parse_state(text);
  if (!state) return failure(Error{path.string() + ": " + state.error().message});
  return Game{std::move(state).value(), {}};
}

app::Factory factory_of(Game start) {
  return [start = std::move(start)]() -> Result<std::unique_ptr<app::Application>, Error> {
    return std::unique_ptr<app::Application>(std::make_unique<SolitaireApplication>(start));
  };
}

}  // namespace

json SolitaireApplication::state_json() const {
  return state_to_json(game_.state);
}

std::string SolitaireApplication::state_table(const reply::Replies&) const {
  return text_picture(game_.state);
}

std::string SolitaireApplication::picture(const reply::Replies&,
                                          const app::PictureText& text) const {
  // The picture holds no word; the title and caption go in as the SVG's own title and
  // description.
  std::string svg = svg_picture(game_.state);
  const std::size_t open_end = svg.find('>', svg.find("<svg"));
  if (open_end == std::string::npos) return svg;
  const std::string inner = "<title>" + text::escape_markup(text.title) + "</title><desc>" +
                            text::escape_markup(text.caption) + "</desc>";
  svg.insert(open_end + 1, inner);
  return svg;
}

std::vector<std::string> SolitaireApplication::banner_lines(const reply::Replies&) const {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text_picture(game_.state)))
    out.push_back("  " + line);
  return out;
}

std::string SolitaireApplication::speaker(const app::Outcome&, const json&) const {
  return "";
}

Result<app::Factory, Error> factory(const std::filesystem::path& state_file) {
  auto game = read_game(state_file);
  if (!game) return game.error();
  return factory_of(std::move(game).value());
}

Result<app::Factory, Error> factory_of_json(const json& state, std::string_view source) {
  auto game = game_from_json(state, source);
  if (!game) return game.error();
  return factory_of(std::move(game).value());
}

std::filesystem::path default_state_path(const std::filesystem::path& exe_dir) {
  const std::filesystem::path built = exe_dir / ".." / "share" / "solitaire" / "default.json";
  std::error_code ec;
  if (!exe_dir.empty() && std::filesystem::exists(built, ec)) return built.lexically_normal();
  return std::filesystem::path(CONSTRUE_SOLITAIRE_DATA_DIR) / "default.json";
}

}  // namespace construe::solitaire
