ttlsim_test(NAME closedloop_noise_prediction SOURCES test_noise_prediction.cpp
            DEPS ttlsim::closedloop ttlsim::dsp LABELS unit TIMEOUT 120)
ttlsim_test(NAME closedloop_settling SOURCES test_settling.cpp DEPS ttlsim::closedloop LABELS unit TIMEOUT 60)
ttlsim_test(NAME closedloop_constellation SOURCES test_constellation.cpp
            DEPS ttlsim::closedloop ttlsim::instrument ttlsim::dsp LABELS unit TIMEOUT 120)
# The 1e5 s three-spacecraft run against the paper's Results: Jitter Shapes (~1 min CPU).
ttlsim_test(NAME closedloop_jitter_shapes SOURCES test_jitter_shapes.cpp
            DEPS ttlsim::closedloop ttlsim::instrument ttlsim::dsp LABELS integration TIMEOUT 900)
add_test(NAME closedloop_cli_simulate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_simulate.py
                                              $<TARGET_FILE:ttlsim> ${CMAKE_CURRENT_BINARY_DIR}/cli_simulate)
set_tests_properties(closedloop_cli_simulate PROPERTIES LABELS unit TIMEOUT 120
  ENVIRONMENT "TTLSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
ttlsim_test(NAME closedloop_maneuver SOURCES test_maneuver.cpp
            DEPS ttlsim::closedloop ttlsim::instrument ttlsim::inference ttlsim::dsp LABELS unit TIMEOUT 120)
