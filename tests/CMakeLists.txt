include(GoogleTest)

# Fixtures bundled in the tree (tests/data) and, when present, ../shared next to the checkout.
set(RADREG_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(RADREG_SHARED ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# radreg_unit_test(<area> <libs...>): every *.cpp in tests/unit/<area>/ becomes one test
# executable test_<area>, linked with GoogleTest and the given libraries.
function(radreg_unit_test area)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT _src)
    return()  # an area whose tests are not written yet
  endif()
  add_executable(test_${area} ${_src})
  target_link_libraries(test_${area} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main radreg_warnings)
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  target_compile_definitions(test_${area} PRIVATE
    RADREG_TEST_DATA="${RADREG_TEST_DATA}" RADREG_SHARED="${RADREG_SHARED}")
  gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB _areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${_areas})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(NOT RADREG_LIB_ONLY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()
if(NOT RADREG_LIB_ONLY)
  add_subdirectory(package)
  add_subdirectory(regression)
endif()
if(RADREG_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The layering check (cmake/check_layering.cmake) passes on the tree, and fails on a tree whose
# daemon/ includes tools/ and whose lib/ uses threads and lib/io (tests/layering/bad).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DRADREG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME layering_rejects_a_reverse_dependency COMMAND ${CMAKE_COMMAND}
         -DRADREG_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/bad -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering_rejects_a_reverse_dependency PROPERTIES
  PASS_REGULAR_EXPRESSION "lib/ is pure computation.*only tools/, daemon/ and tests use lib/io.*daemon/ must not depend on tools/")
