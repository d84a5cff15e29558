# `ecg serve` (runtime/serve, runtime/cli/cmd_serve.cpp; docs/serve.md). The API tests start
# the workbench and its HTTP server in the test process on 127.0.0.1 and talk to it with a
# Beast client; the reload tests run the ecgc binary on a copy of the English grammar.
construe_add_test(test_serve
  SOURCES test_serve_api.cpp test_serve_requests.cpp test_serve_reload.cpp
  LIBS construe_serve construe_robot_app construe_solitaire_app)
add_dependencies(test_serve ecg ecgc grammar_en-robot grammar_es-robot grammar_en-solitaire)
construe_add_test(test_serve_load
  SOURCES test_serve_load.cpp
  LIBS construe_serve construe_robot_app)
add_dependencies(test_serve_load grammar_en-robot grammar_es-robot)

# The page in headless Chromium (tests/browser, node + playwright-core from npm, the
# browser from Debian). `tools/setup test` installs both and runs `npm ci` there; without
# them the test says so and is skipped (exit 77).
add_test(NAME serve_browser
         COMMAND ${CMAKE_SOURCE_DIR}/tests/browser/run.sh ${CMAKE_BINARY_DIR})
set_tests_properties(serve_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
