# `ecg serve` (docs/serve.md): the workbench as a local web page and a JSON HTTP API.
# HTTP is Boost.Beast (header-only, from libboost-dev); grammars are rebuilt by running the
# ecgc program (construe_process), never by linking it. The page's files are copied to
# share/serve.
add_library(construe_serve STATIC api.cpp api_dialog.cpp api_grammar.cpp builder.cpp
                                  corpus_runs.cpp grammar_files.cpp http.cpp task_session.cpp
                                  workbench.cpp)
target_include_directories(construe_serve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(construe_serve PUBLIC construe_format construe_analyzer construe_world
                      Boost::headers PRIVATE construe_dialog construe_robot_app construe_eval construe_coverage
                      construe_corpus construe_process nlohmann_json::nlohmann_json
                      Threads::Threads construe_warnings)

foreach(asset index.html app.js graph.js style.css)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/assets/${asset} ${CONSTRUE_SHARE_DIR}/serve/${asset}
                 COPYONLY)
endforeach()
