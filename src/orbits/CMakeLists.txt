ttlsim_module(NAME orbits
  SOURCES orbits.cpp geometric_ltt.cpp keplerian_orbits.cpp static_orbits.cpp piecewise_poly.cpp
          lisa_orbits_file.cpp oem_orbits.cpp orbits_factory.cpp
  DEPS ttlsim::core ttlsim::io)
