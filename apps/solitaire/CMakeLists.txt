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

# construe_solitaire_app: the game as an application of the dialog engine
# (construe/solitaire/application.hpp): objects and descriptor matching, commands,
# questions and views, over the model above. It includes the engine's interface (whose
# phrases are still the solver's type), never the robot's application or world.
add_library(construe_solitaire_app STATIC
  src/application.cpp
  src/app_commands.cpp
  src/app_objects.cpp
  src/app_questions.cpp
  src/app_views.cpp)
target_include_directories(construe_solitaire_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(construe_solitaire_app
  PUBLIC construe_solitaire construe_app
  PRIVATE construe_text construe_warnings)
target_compile_definitions(construe_solitaire_app PRIVATE
  CONSTRUE_SOLITAIRE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The task's default state, beside the binaries: build/bin/ecg finds it at ../share/solitaire/.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/data/default.json
               ${CONSTRUE_SHARE_DIR}/solitaire/default.json COPYONLY)
