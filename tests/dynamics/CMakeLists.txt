ttlsim_glob_tests(MODULE dynamics DEPS ttlsim::dynamics)
# One day of both integrators in lockstep (≤ 1e-12 relative over 86400 s); the unit
# version over 2000 s is in test_integrators.cpp.
ttlsim_test(NAME dynamics_day_agreement SOURCES day_agreement.cpp DEPS ttlsim::dynamics
            LABELS integration TIMEOUT 300)
