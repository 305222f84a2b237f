# scenario: reading scenario files (TOML), their paths, the sweep and uncertainty
# specs, case lookup, the option names, and the models a scenario assembles.
file(GLOB ADRC_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_scenario STATIC ${ADRC_SCENARIO_SOURCES})
add_library(adrc::scenario ALIAS adrc_scenario)
target_link_libraries(adrc_scenario PUBLIC adrc::design adrc::sim tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(adrc_scenario PRIVATE ${ADRC_WARNINGS})
