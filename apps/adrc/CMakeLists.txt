# adrc: the command-line tool. Thin: parse, call, print.
file(GLOB ADRC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(adrc ${ADRC_APP_SOURCES})
target_link_libraries(adrc PRIVATE adrc::codegen adrc::studies adrc::report CLI11::CLI11 fmt::fmt)
target_compile_options(adrc PRIVATE ${ADRC_WARNINGS})
set_target_properties(adrc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(adrc PRIVATE ADRC_VERSION="${PROJECT_VERSION}")
target_link_libraries(adrc PRIVATE adrc::ident)  # adrc identify
