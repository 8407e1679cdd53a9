# Tests that start real processes over DDS. Each test uses its own DDS domain id.
add_executable(test_integration e2e_test.cpp service_test.cpp asterix_test.cpp asterix_out_test.cpp node_test.cpp)
target_link_libraries(test_integration PRIVATE radreg_tools_common radreg_eval radreg_engine radreg_dds
                      radreg_asterix radreg_asterix_bridge
                      GTest::gtest GTest::gtest_main radreg_warnings)
target_compile_definitions(test_integration PRIVATE
  RADREG_TEST_DATA="${RADREG_TEST_DATA}" RADREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RADREG_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_integration radregd radreg-sim radreg-record radreg-mon radreg-asterix radreg-asterix-out)
gtest_discover_tests(test_integration DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
