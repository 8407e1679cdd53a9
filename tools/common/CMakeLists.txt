# Code shared by the tools and the daemon that is not pure computation (files, JSON, child processes).
add_library(radreg_tools_common STATIC json_reader.cpp scenario_file.cpp recording.cpp eval_report.cpp child_process.cpp)
target_include_directories(radreg_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radreg_tools_common PUBLIC radreg_sim radreg_association radreg_errormodel radreg_eval nlohmann_json::nlohmann_json ZLIB::ZLIB PRIVATE radreg_warnings)
