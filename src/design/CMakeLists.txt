# design: host-only design layer (Eigen + SLICOT). One concept per file.
file(GLOB ADRC_DESIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_design STATIC ${ADRC_DESIGN_SOURCES})
add_library(adrc::design ALIAS adrc_design)
target_include_directories(adrc_design PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(adrc_design PUBLIC Eigen3::Eigen adrc::core
                      PRIVATE ${SLICOT_LIBRARY} LAPACK::LAPACK)
target_compile_options(adrc_design PRIVATE ${ADRC_WARNINGS})
