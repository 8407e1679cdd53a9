# DDS types: generated at build time by fastddsgen into the build tree (never committed).
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(_out ${_gen}/radreg.h ${_gen}/radreg.cxx ${_gen}/radregPubSubTypes.h ${_gen}/radregPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND ${FASTDDSGEN} -replace -d ${_gen} ${CMAKE_CURRENT_SOURCE_DIR}/radreg.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/radreg.idl
  COMMENT "fastddsgen radreg.idl"
  VERBATIM)
add_library(radreg_idl STATIC ${_gen}/radreg.cxx ${_gen}/radregPubSubTypes.cxx)
target_include_directories(radreg_idl SYSTEM PUBLIC ${_gen})
target_link_libraries(radreg_idl PUBLIC fastrtps fastcdr)
