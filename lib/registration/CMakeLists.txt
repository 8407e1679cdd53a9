radreg_area(registration radreg_errormodel radreg_geo radreg_types Eigen3::Eigen)
