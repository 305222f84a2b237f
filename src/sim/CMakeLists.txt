# sim: closed-loop simulation (Boost.Odeint) of the runtime core on continuous plants.
# Each file of plants/ declares one builtin plant (ADRC_REGISTER_PLANT(<file name>));
# the registry's list is generated from the file names (docs/plants.md).
file(GLOB ADRC_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB ADRC_PLANT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plants/*.cpp)
list(SORT ADRC_PLANT_SOURCES)
set(decls "")
set(calls "")
foreach(src IN LISTS ADRC_PLANT_SOURCES)
  get_filename_component(ident ${src} NAME_WE)
  if(NOT ident MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "src/sim/plants/${ident}.cpp: a plant file's name must be a lower-case identifier")
  endif()
  string(APPEND decls "PlantInfo adrc_declare_plant_${ident}();\n")
  string(APPEND calls "      &adrc_declare_plant_${ident},\n")
endforeach()
set(ADRC_PLANT_LIST_DECLS "${decls}")
set(ADRC_PLANT_LIST_CALLS "${calls}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/plant_list.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/plant_list.hpp @ONLY)

find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

add_library(adrc_sim STATIC ${ADRC_SIM_SOURCES} ${ADRC_PLANT_SOURCES})
add_library(adrc::sim ALIAS adrc_sim)
target_include_directories(adrc_sim PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(adrc_sim PUBLIC adrc::design Boost::headers fmt::fmt PRIVATE PkgConfig::MUPARSER)
target_compile_options(adrc_sim PRIVATE ${ADRC_WARNINGS})
