# Code shared by the tools (and the tests) only: radreg-eval's report and child processes.
# Nothing in daemon/ may use it (cmake/check_layering.cmake).
add_library(radreg_tools_common STATIC eval_report.cpp child_process.cpp)
target_include_directories(radreg_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radreg_tools_common PUBLIC radreg_io radreg_sim radreg_association radreg_errormodel radreg_eval nlohmann_json::nlohmann_json PRIVATE radreg_warnings)
