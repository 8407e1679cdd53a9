radreg_area(sim radreg_sync radreg_geo radreg_types Eigen3::Eigen PkgConfig::GEO)
