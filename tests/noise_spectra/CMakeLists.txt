# Welch-ASD checks of the shaped noises (core) with the dsp module's Welch estimator.
ttlsim_test(NAME noise_spectra SOURCES test_noise_spectra.cpp DEPS ttlsim::core ttlsim::dsp LABELS unit TIMEOUT 120)
