if(TARGET radreg_engine)
  radreg_unit_test(daemon radreg_engine radreg_eval radreg_sim radreg_tools_common)
  # the counting operator new of the tracking tests, for the hot path's no-allocation test
  target_sources(test_daemon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tracking/alloc_counter.cpp)
endif()
