# construe_solitaire: Klondike solitaire as a game model (docs/solitaire.md). It knows no
# language and no robot: it links nothing of the front end, the world or the solver.
add_library(construe_solitaire STATIC
  src/cards.cpp
  src/deal.cpp
  src/game.cpp
  src/queries.cpp
  src/rules.cpp
  src/state_json.cpp
  src/svg_picture.cpp
  src/text_picture.cpp)
target_include_directories(construe_solitaire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# construe_format gives the project's Result type (construe/result.hpp) and nothing else used.
target_link_libraries(construe_solitaire
  PUBLIC construe_format nlohmann_json::nlohmann_json Boost::headers
  PRIVATE construe_warnings)
