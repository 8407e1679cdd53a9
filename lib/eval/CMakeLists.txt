radreg_area(eval radreg_sim radreg_geo radreg_types Eigen3::Eigen)
