// Klondike solitaire as an application of the dialog engine (construe/app/application.hpp):
// it carries out the requests of the solitaire grammars (move, put, place, draw, turn over,
// undo; where, which, how many, yes/no) over a klondike::Game, resolves their descriptors
// against the face-up cards and the piles, and asks back when a definite description fits
// several. docs/solitaire.md, "The application", describes it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "construe/app/application.hpp"
#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

class SolitaireApplication final : public app::Application {
 public:
  explicit SolitaireApplication(Game game) : game_(std::move(game)) {}

  std::string_view task() const override { return "solitaire"; }
  app::Outcome carry_out(const request::Request& request, const app::TypeOracle& isa) override;
  app::Outcome refused_ntuple(const request::Error& e) const override;
  ReferenceQuery reference_query(const app::TypeOracle& isa) const override;
  app::Snapshot snapshot() const override;
  void restore(const app::Snapshot& s) override;
  nlohmann::json state_json() const override;
  std::string state_table(const reply::Replies& words) const override;
  std::string picture(const reply::Replies& words, const app::PictureText& text) const override;
  std::vector<std::string> banner_lines(const reply::Replies& words) const override;
  // Nobody: the game itself answers.
  std::string speaker(const app::Outcome& o, const nlohmann::json& ntuple) const override;

  const Game& game() const { return game_; }

 private:
  // A request other than a clarification's answer, all or nothing.
  app::Outcome run(const request::Request& request, const app::TypeOracle& isa);
  app::Outcome answer_pending(const request::Request& answer, const app::TypeOracle& isa);
  // The pending question asked again, after `why` when there is something to add.
  app::Outcome ask_again(const app::Pending& p, std::optional<app::Phrase> why);

  Game game_;
  std::optional<app::Pending> pending_;  // the question asked back, until it is answered
};

// The task's starting state: a state file (docs/solitaire.md, "State files") or a deal file
// {"format": "construe-klondike-deal", "version": 1, "seed": N, "draw": 1}, read and checked
// once; every application the factory makes starts from it. The error names the file.
Result<app::Factory, Error> factory(const std::filesystem::path& state_file);
// The same from a state or deal given as JSON (`ecg serve`: a session's "world"); `source`
// names it in the error.
Result<app::Factory, Error> factory_of_json(const nlohmann::json& state, std::string_view source);
// The default state file: share/solitaire/default.json beside the binaries, else the source
// tree's apps/solitaire/data/default.json.
std::filesystem::path default_state_path(const std::filesystem::path& exe_dir);

}  // namespace construe::solitaire
