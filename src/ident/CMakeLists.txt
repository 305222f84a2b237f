# ident: system identification from measured data (docs/identification.md):
# the CSV reader, the model structures, the output-error fit (Ceres Solver)
# and its tests (compare, resid).
find_package(Ceres REQUIRED)
file(GLOB ADRC_IDENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_ident STATIC ${ADRC_IDENT_SOURCES})
add_library(adrc::ident ALIAS adrc_ident)
target_link_libraries(adrc_ident PUBLIC adrc::design adrc::sim nlohmann_json::nlohmann_json PRIVATE Ceres::ceres)
target_compile_options(adrc_ident PRIVATE ${ADRC_WARNINGS})
