ttlsim_module(NAME control
  SOURCES state_space.cpp dfacs_config.cpp loop.cpp linear_plant.cpp loop_analysis.cpp
  DEPS ttlsim::core)
