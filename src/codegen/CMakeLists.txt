# codegen: the header emitters (`adrc design --emit-header`); nothing below includes them.
file(GLOB ADRC_CODEGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_codegen STATIC ${ADRC_CODEGEN_SOURCES})
add_library(adrc::codegen ALIAS adrc_codegen)
target_link_libraries(adrc_codegen PUBLIC adrc::scenario PRIVATE fmt::fmt)
target_compile_options(adrc_codegen PRIVATE ${ADRC_WARNINGS})
