# DDS glue shared by radregd and the DDS tools: participant/topics/QoS and the type adapter.
add_library(radreg_dds STATIC node.cpp adapter.cpp)
target_include_directories(radreg_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radreg_dds PUBLIC radreg_idl radreg_types radreg_geo fastrtps fastcdr Eigen3::Eigen PRIVATE radreg_warnings)
