radreg_area(association radreg_sync radreg_geo radreg_types Eigen3::Eigen)
