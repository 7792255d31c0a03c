ttlsim_module(
    NAME inference
    SOURCES coefficients.cpp regressors.cpp filtering.cpp estimators.cpp diagnostics.cpp bias.cpp assembly.cpp
    DEPS ttlsim::core ttlsim::dsp ttlsim::tdi Eigen3::Eigen)
