# The Klondike game model (apps/solitaire): rules, deals, undo, state files and pictures.
construe_add_test(test_solitaire
  SOURCES test_solitaire.cpp test_solitaire_game.cpp test_solitaire_files.cpp
          test_solitaire_layering.cpp
  LIBS construe_solitaire Boost::headers Boost::filesystem)
