ttlsim_module(NAME dynamics
  SOURCES spacecraft_dynamics.cpp arkode_stepper.cpp spacecraft_plant.cpp
  DEPS ttlsim::core SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
