radreg_area(tracking radreg_geo radreg_types Eigen3::Eigen)
