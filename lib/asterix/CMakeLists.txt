radreg_area(asterix radreg_types radreg_geo)
