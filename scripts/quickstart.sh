#!/usr/bin/env bash
# Quickstart: install, build, run the default job, print a summary, write a figure.
# The default job (until the campaign runner lands): half a day of the LISA interferometry chain —
# App. A instrument noises on Keplerian orbits at 16 Hz, ADC to 4 Hz, second-generation TDI — and
# the ASD of TDI-X against the analytic TDI-2 noise.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target ttlsim
out=out/quickstart
mkdir -p "$out"
ttlsim=build/src/app/ttlsim
"$ttlsim" instrument --orbits keplerian --duration 43200 --seed 1 --out "$out/beatnotes.h5"
"$ttlsim" tdi "$out/beatnotes.h5" --out "$out/tdi.h5"
"$ttlsim" psd "$out/tdi.h5" timeseries/tdi/X --navg 5 --out "$out/asd_x.csv"
/usr/bin/python3 scripts/figures/quickstart_tdi.py "$out/asd_x.csv" --out "$out/tdi_x.png"
