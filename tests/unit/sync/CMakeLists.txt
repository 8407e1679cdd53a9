radreg_unit_test(sync radreg_sync ZLIB::ZLIB)
