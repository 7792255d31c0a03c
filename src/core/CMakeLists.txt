ttlsim_module(NAME core SOURCES indexing.cpp DEPS Eigen3::Eigen)
