# design: host-only design layer (Eigen, and SLICOT + LAPACK unless
# ADRC_WITH_SLICOT is OFF: then the Eigen-only kernels of portable.hpp
# serve the public functions). One concept per file.
file(GLOB ADRC_DESIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_design STATIC ${ADRC_DESIGN_SOURCES})
add_library(adrc::design ALIAS adrc_design)
# The headers are adrc::core's include directory; the public ones need C++17.
target_compile_features(adrc_design PUBLIC cxx_std_17)
target_link_libraries(adrc_design PUBLIC Eigen3::Eigen adrc::core)
if(ADRC_WITH_SLICOT)
  target_link_libraries(adrc_design PRIVATE adrc::slicot LAPACK::LAPACK)
  target_compile_definitions(adrc_design PUBLIC ADRC_WITH_SLICOT=1)
else()
  target_compile_definitions(adrc_design PUBLIC ADRC_WITH_SLICOT=0)
endif()
target_compile_options(adrc_design PRIVATE ${ADRC_WARNINGS})
