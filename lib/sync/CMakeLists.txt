radreg_area(sync radreg_geo radreg_types Eigen3::Eigen)
