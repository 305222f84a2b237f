# sim: closed-loop simulation (Boost.Odeint) of the runtime core on continuous plants.
file(GLOB ADRC_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(adrc_sim STATIC ${ADRC_SIM_SOURCES})
add_library(adrc::sim ALIAS adrc_sim)
target_include_directories(adrc_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(adrc_sim PUBLIC adrc::design Boost::headers)
target_compile_options(adrc_sim PRIVATE ${ADRC_WARNINGS})
