#!/usr/bin/env bash
# Installs what is missing, builds everything, fuzzes each reader for a bounded
# time, then runs the whole QTest suite through CTest (its summary is the last line).
#   FUZZ_SECONDS=N   seconds per fuzz harness (default 60; 0 skips fuzzing)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash packaging/install-deps.sh
cmake --preset default
cmake --build --preset default

fuzz_status=0
if [ "${FUZZ_SECONDS:-60}" != "0" ]; then
    bash tests/fuzz/run-fuzzers.sh || fuzz_status=$?
fi

test_status=0
ctest --preset default --timeout 600 || test_status=$?
[ "$fuzz_status" -eq 0 ] || echo "fuzzing found a problem (see above)"
exit $(( test_status != 0 || fuzz_status != 0 ))
