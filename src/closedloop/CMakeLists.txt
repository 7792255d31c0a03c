ttlsim_module(
    NAME closedloop
    SOURCES spacecraft_loop.cpp orbit_sampler.cpp sim_products.cpp constellation.cpp maneuver.cpp
    DEPS ttlsim::dynamics ttlsim::sensing ttlsim::control ttlsim::orbits ttlsim::dsp tomlplusplus::tomlplusplus spdlog::spdlog)
