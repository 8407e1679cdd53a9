radreg_area(eval radreg_association radreg_errormodel radreg_sim radreg_geo radreg_types Eigen3::Eigen)
