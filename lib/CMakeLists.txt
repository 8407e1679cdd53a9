# lib/: pure computation (Eigen, GeographicLib, std). No DDS, no threads, no wall clock, no files:
# the one exception is lib/io, the room for file formats (JSON configs, scenarios, recordings).
# cmake/check_layering.cmake enforces it at every build.
# Each area is its own static library so that a change in one never breaks the build of another.
# An area is a folder holding a CMakeLists.txt that defines radreg_<area>.
function(radreg_area name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(_src)
    add_library(radreg_${name} STATIC ${_src})
    target_include_directories(radreg_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
    target_link_libraries(radreg_${name} PUBLIC ${ARGN} PRIVATE radreg_warnings)
  else()
    add_library(radreg_${name} INTERFACE)
    target_include_directories(radreg_${name} INTERFACE ${PROJECT_SOURCE_DIR}/lib)
    target_link_libraries(radreg_${name} INTERFACE ${ARGN})
  endif()
endfunction()

# Order matters only for dependencies: an area may use the areas above it.
foreach(area types geo sync errormodel tracking association registration sim asterix eval io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Everything in lib/, for programs that want it all.
add_library(radreg_lib INTERFACE)
foreach(area types geo sync errormodel tracking association registration sim asterix eval io)
  if(TARGET radreg_${area})
    target_link_libraries(radreg_lib INTERFACE radreg_${area})
  endif()
endforeach()
