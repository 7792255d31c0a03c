ttlsim_test(NAME instrument_beatnotes SOURCES test_beatnotes.cpp DEPS ttlsim::instrument LABELS unit TIMEOUT 60)
ttlsim_test(NAME instrument_tdi_noise SOURCES test_tdi_noise.cpp DEPS ttlsim::instrument LABELS integration
            TIMEOUT 300)
