if(TARGET radreg_engine)
  radreg_unit_test(daemon radreg_engine radreg_eval radreg_sim radreg_tools_common)
endif()
