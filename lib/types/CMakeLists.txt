radreg_area(types Eigen3::Eigen)
