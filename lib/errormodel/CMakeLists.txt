radreg_area(errormodel radreg_geo radreg_types Eigen3::Eigen)
