add_subdirectory(common)
if(NOT RADREG_LIB_ONLY)
  # DDS tools
endif()
