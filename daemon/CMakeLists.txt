add_subdirectory(dds)

# The daemon's logic without DDS (config, validation, engines): unit-testable.
add_library(radreg_engine STATIC config.cpp validate.cpp data_clock.cpp engine.cpp latency.cpp log.cpp state.cpp)
target_include_directories(radreg_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radreg_engine PUBLIC radreg_association radreg_registration radreg_errormodel radreg_tracking radreg_geo radreg_types radreg_io nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE radreg_warnings)

add_executable(radregd main.cpp service.cpp preflight.cpp)
target_link_libraries(radregd PRIVATE radreg_engine radreg_dds PkgConfig::SYSTEMD radreg_warnings)
install(TARGETS radregd RUNTIME DESTINATION ${CMAKE_INSTALL_SBINDIR})

# daemon/ depends on nothing in tools/ (the sources are checked by cmake/check_layering.cmake)
foreach(t radreg_engine radregd radreg_dds)
  get_target_property(_libs ${t} LINK_LIBRARIES)
  foreach(l ${_libs})
    if(l MATCHES "radreg_tools|radreg_asterix_bridge")
      message(FATAL_ERROR "${t} links ${l}: daemon/ must not depend on tools/")
    endif()
  endforeach()
endforeach()
