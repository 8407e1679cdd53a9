radreg_area(asterix radreg_types)
