cmake_minimum_required(VERSION 3.25)
project(radreg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RADREG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RADREG_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RADREG_LIB_ONLY "Build only lib/ and its unit tests (no DDS, daemon or tools)" OFF)
option(RADREG_WERROR "Treat warnings in radreg's own code as errors" OFF)

# Warnings for radreg's own targets only (generated DDS code gets its own, milder set).
add_library(radreg_warnings INTERFACE)
target_compile_options(radreg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(RADREG_WERROR)
  target_compile_options(radreg_warnings INTERFACE -Werror)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(GEO REQUIRED IMPORTED_TARGET geographiclib)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
if(NOT RADREG_LIB_ONLY)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
endif()

include(GNUInstallDirs)

# The dependency order of the rooms (tools -> daemon -> lib/io -> lib), checked at every build.
add_custom_target(layering ALL
  COMMAND ${CMAKE_COMMAND} -DRADREG_SOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
  COMMENT "Checking the layering of lib/, daemon/ and tools/" VERBATIM)

add_subdirectory(lib)
add_subdirectory(tools)  # tools/common is built even with RADREG_LIB_ONLY (no DDS in it)
if(NOT RADREG_LIB_ONLY)
  add_subdirectory(idl)
  add_subdirectory(daemon)
endif()

if(RADREG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Installation (FHS) and the Debian package.
set(RADREG_CONFFILES radregd.json fastdds-production.xml fastdds-loopback.xml)
foreach(f ${RADREG_CONFFILES})
  install(FILES config/${f} DESTINATION /etc/radreg)
endforeach()
install(FILES systemd/radregd.service DESTINATION lib/systemd/system)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES systemd/examples/radreg-metrics.service systemd/examples/radreg-metrics.timer systemd/examples/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME radreg)
set(CPACK_PACKAGE_VENDOR "radreg")
set(CPACK_PACKAGE_CONTACT "radreg maintainers <radreg@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Real-time radar registration against ADS-B (radregd and tools)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION net)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
# /etc/radreg/* are conffiles: kept on upgrade and removal, removed on purge
set(_conffiles "")
foreach(f ${RADREG_CONFFILES})
  string(APPEND _conffiles "/etc/radreg/${f}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/debian/conffiles "${_conffiles}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_BINARY_DIR}/debian/conffiles)
include(CPack)
