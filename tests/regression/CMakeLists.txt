# Regression tests against golden outputs (gpsd's way): radreg-eval on every bundled scenario.
add_executable(test_regression golden_eval_test.cpp field_acceptance_test.cpp json_tolerance.cpp json_tolerance_test.cpp noise_prior_test.cpp
               reference_eval_test.cpp)
target_link_libraries(test_regression PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main radreg_warnings)
target_compile_definitions(test_regression PRIVATE RADREG_TEST_DATA="${RADREG_TEST_DATA}"
                           RADREG_EVAL="$<TARGET_FILE:radreg-eval>")
add_dependencies(test_regression radreg-eval)
gtest_discover_tests(test_regression DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
