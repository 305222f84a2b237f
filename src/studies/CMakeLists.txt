# studies: running scenarios (run, analyze) and studies over many points (sweep,
# robust, tune, the worst case, Pareto). The WebAssembly build (the web tuner)
# takes only what the page runs (a scenario's run and analysis, the result
# table's reader): no NLopt, no threads.
if(EMSCRIPTEN)
  add_library(adrc_studies STATIC run.cpp analyze.cpp pool.cpp result_table.cpp)
else()
  file(GLOB ADRC_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(adrc_studies STATIC ${ADRC_STUDIES_SOURCES})
endif()
add_library(adrc::studies ALIAS adrc_studies)
target_link_libraries(adrc_studies PUBLIC adrc::scenario nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  find_package(NLopt REQUIRED)  # Debian libnlopt-dev: adrc tune's DIRECT-L, COBYLA, BOBYQA
  target_link_libraries(adrc_studies PRIVATE Threads::Threads NLopt::nlopt)
endif()
target_compile_options(adrc_studies PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(adrc_studies PRIVATE ADRC_VERSION="${PROJECT_VERSION}")
