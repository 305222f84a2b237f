# io: the only layer that reads or writes files (scenario TOML, JSON, text reports).
file(GLOB ADRC_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_io STATIC ${ADRC_IO_SOURCES})
add_library(adrc::io ALIAS adrc_io)
target_link_libraries(adrc_io PUBLIC adrc::design adrc::sim tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(adrc_io PRIVATE ${ADRC_WARNINGS})
