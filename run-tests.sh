#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root), builds segwave in Release and runs
# every test with ctest. Idempotent; quick when everything is already there.
#   ./run-tests.sh            Release build in build/release, all tests
#   ./run-tests.sh --asan     also the AddressSanitizer/UBSan build (build/asan)
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs" --timeout 900
if [[ "${1:-}" == "--asan" ]]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs" --timeout 1800
fi
