# adrc as a dependency, from outside (docs/install.md): the consumer project
# of project/ against an installed tree (find_package), the checkout
# (add_subdirectory) and an archive of it (FetchContent), by check.cmake.
# Label "consumer". The .deb is tests/consumer/deb-check (a stage of
# scripts/test). Not in sanitizer builds: their libraries need the
# sanitizer's runtime in every consumer.
if(ADRC_SANITIZE OR ADRC_FUZZ)
  return()
endif()

set(_modes subdirectory fetchcontent)
if(ADRC_INSTALL)
  list(PREPEND _modes package)
endif()
foreach(mode IN LISTS _modes)
  if(mode STREQUAL "package")
    set(name Consumer.FindPackage)
  elseif(mode STREQUAL "subdirectory")
    set(name Consumer.AddSubdirectory)
  else()
    set(name Consumer.FetchContent)
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode} "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
      "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DVERSION=${PROJECT_VERSION}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check.cmake)
  set_tests_properties(${name} PROPERTIES LABELS consumer TIMEOUT 1200)
endforeach()
