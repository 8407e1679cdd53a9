radreg_area(geo radreg_types PkgConfig::GEO Eigen3::Eigen)
