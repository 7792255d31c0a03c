ttlsim_module(NAME io SOURCES hdf5_file.cpp timeseries.cpp DEPS ttlsim::core ttlsim_hdf5)
