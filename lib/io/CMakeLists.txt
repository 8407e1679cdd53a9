# lib/io: the one room of lib/ that touches files and file formats (strict JSON reading of configs
# and scenarios, scenario trajectories, radreg-record's recordings). Everything else in lib/ is
# pure computation; this area sits below both daemon/ and tools/.
radreg_area(io radreg_sim radreg_geo radreg_types nlohmann_json::nlohmann_json ZLIB::ZLIB)
