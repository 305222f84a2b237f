# web: the web tuner's facade (facade.hpp), JSON in and out. Under emscripten
# (the wasm preset) it becomes the module adrc_web.js + adrc_web.wasm, and the
# page of web/ is copied beside it into <build>/web/, ready for any static
# server. In a native build with tests it is the twin adrc_web_eval, which the
# tests run on the same requests as the module (tests/web/; not in the
# sanitizer build, which does not run them).
if(NOT EMSCRIPTEN AND (NOT ADRC_BUILD_TESTS OR ADRC_SANITIZE))
  return()
endif()
add_library(adrc_web_facade STATIC facade.cpp labels.cpp)
target_link_libraries(adrc_web_facade PUBLIC adrc::report adrc::codegen PRIVATE nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus fmt::fmt)
target_compile_options(adrc_web_facade PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(adrc_web_facade PRIVATE ADRC_WEB_VERSION="${PROJECT_VERSION}")

if(NOT EMSCRIPTEN)
  add_executable(adrc_web_eval eval_main.cpp)
  target_link_libraries(adrc_web_eval PRIVATE adrc_web_facade)
  target_compile_options(adrc_web_eval PRIVATE ${ADRC_WARNINGS})
  return()
endif()

set(ADRC_WEB_DIR ${CMAKE_BINARY_DIR}/web)
add_executable(adrc_web bind.cpp)
target_link_libraries(adrc_web PRIVATE adrc_web_facade)
target_compile_options(adrc_web PRIVATE ${ADRC_WARNINGS})
# -O2 (not -Os: emscripten's -Os stops inlining and Eigen code runs ~100x
# slower); a modular loader for the Web Worker and for node (which is given
# the wasm bytes: emscripten 3.1.6's loader would fetch() a file path there).
target_link_options(adrc_web PRIVATE --bind -O2 -sMODULARIZE=1 -sEXPORT_NAME=createAdrc
                    -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,worker,node)
set_target_properties(adrc_web PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${ADRC_WEB_DIR})

# The site: web/ (the page, the worker, the styles), the module, and the
# shipped scenarios with an index the page lists (web/site.cmake).
file(GLOB_RECURSE ADRC_WEB_PAGE CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/*)
file(GLOB ADRC_WEB_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml
     ${PROJECT_SOURCE_DIR}/scenarios/examples/*.toml)
add_custom_command(
  OUTPUT ${ADRC_WEB_DIR}/scenarios/index.json
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${ADRC_WEB_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/site.cmake
  DEPENDS ${ADRC_WEB_PAGE} ${ADRC_WEB_SCENARIOS} ${CMAKE_CURRENT_SOURCE_DIR}/site.cmake
  COMMENT "web tuner: the page and the scenarios into ${ADRC_WEB_DIR}")
add_custom_target(adrc_web_site ALL DEPENDS adrc_web ${ADRC_WEB_DIR}/scenarios/index.json)
