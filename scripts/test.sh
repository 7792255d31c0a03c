#!/usr/bin/env bash
# The test command: install packages, configure, build, run every test (ctest). Exit code ≠ 0 if
# anything fails.
#   TTLSIM_SANITIZE_PASS=1  also rebuild and run the unit tests under AddressSanitizer +
#                           UndefinedBehaviorSanitizer (a second full build: off by default until
#                           its cost on the 2-core CI machine is measured against the 30 min budget)
#   TTLSIM_JOBS=N           parallel build jobs
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${TTLSIM_JOBS:-$(nproc)}"
bash scripts/setup.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs"
(cd build && ctest --output-on-failure -j "$jobs")

if [ "${TTLSIM_SANITIZE_PASS:-0}" = "1" ]; then
  echo "== sanitizer pass (ASan + UBSan) on the unit tests"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTTLSIM_SANITIZE=ON -DTTLSIM_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$jobs" -L unit)
fi
