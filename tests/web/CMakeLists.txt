# The web tuner's tests (issue 15), run by node: the WebAssembly module against
# its native twin adrc_web_eval, and the page in Debian's headless chromium
# driven by playwright-core (tests/web/package.json; `npm ci --prefix
# tests/web`, done by .ci/install-deps). Both need the site built first:
# `cmake --preset wasm && cmake --build --preset wasm` (scripts/test does).
if(ADRC_SANITIZE)
  return()  # node runs the wasm; nothing native of the sanitizer build is in it
endif()
find_program(ADRC_NODE node)
find_program(ADRC_EMCMAKE emcmake)  # scripts/test builds the site when emscripten is there
if(NOT ADRC_NODE OR NOT ADRC_EMCMAKE OR NOT TARGET adrc_web_eval)
  message(STATUS "adrc web tests: skipped (needs node and Debian's emscripten)")
  return()
endif()
set(ADRC_WEB_SITE "${PROJECT_SOURCE_DIR}/build/wasm/web" CACHE PATH
    "The web tuner's site to test (cmake --build --preset wasm)")
add_test(NAME Web.WasmNative COMMAND ${ADRC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/wasm_native.test.mjs)
set_tests_properties(Web.WasmNative PROPERTIES TIMEOUT 300
  ENVIRONMENT "ADRC_WEB_DIR=${ADRC_WEB_SITE};ADRC_WEB_EVAL=$<TARGET_FILE:adrc_web_eval>")
add_test(NAME Web.Browser COMMAND ${ADRC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/browser.test.mjs)
# The page as a control engineer reads it (issue 28): labels, units, bounds, curves.
add_test(NAME Web.Reading COMMAND ${ADRC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/reading.test.mjs)
# The screenshot is kept in the build folder (CI's artifact).
set_tests_properties(Web.Browser Web.Reading PROPERTIES TIMEOUT 300 RUN_SERIAL ON
  ENVIRONMENT "ADRC_WEB_DIR=${ADRC_WEB_SITE};ADRC_CLI=$<TARGET_FILE:adrc>;ADRC_ARTIFACTS=${PROJECT_BINARY_DIR}/web_artifacts")
