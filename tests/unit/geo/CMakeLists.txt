radreg_unit_test(geo radreg_geo)
