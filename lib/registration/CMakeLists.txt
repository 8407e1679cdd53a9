radreg_area(registration radreg_geo radreg_types Eigen3::Eigen)
