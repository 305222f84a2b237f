# studies: maps over many runs of one scenario (sweeps; Pareto fronts and
# tuning build on them), and the result table they read and write.
file(GLOB ADRC_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_studies STATIC ${ADRC_STUDIES_SOURCES})
add_library(adrc::studies ALIAS adrc_studies)
target_include_directories(adrc_studies PUBLIC ${PROJECT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)  # Debian libnlopt-dev: adrc tune's DIRECT-L, COBYLA, BOBYQA
target_link_libraries(adrc_studies PUBLIC adrc::io nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt Threads::Threads NLopt::nlopt)
target_compile_options(adrc_studies PRIVATE ${ADRC_WARNINGS})
# the point cache keys entries by version (point_cache.hpp)
target_compile_definitions(adrc_studies PRIVATE ADRC_VERSION="${PROJECT_VERSION}")
