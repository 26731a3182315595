#!/usr/bin/env bash
# Configures and builds creepdem. Usage: scripts/build.sh [release|asan]  (default release)
# release: everything (the CLI, the Python package, tests, benchmarks); asan: the unit tests under
# AddressSanitizer + UBSan.
# Build trees: build/release, build/asan. Both compile each library floor in unity batches of 8 files
# (CREEPDEM_UNITY_FLOORS): a clean release build takes 6 min instead of 10 on 2 cores, with the same
# result hashes; an edit then recompiles its batch. Configure by hand without it for file-by-file builds.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
jobs=$(nproc 2>/dev/null || echo 2)
case "$kind" in
  release) cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DCREEPDEM_UNITY_FLOORS=ON >/dev/null ;;
  asan)    cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Debug -DCREEPDEM_SANITIZE=ON -DCREEPDEM_BENCH=OFF -DCREEPDEM_PYTHON=OFF \
                 -DCREEPDEM_UNITY_FLOORS=ON >/dev/null ;;
  *) echo "build.sh: unknown build kind '$kind' (expected release or asan)" >&2; exit 2 ;;
esac
# The sanitizer build is for the unit tests (scripts/test.sh runs `ctest -L unit` there): it builds
# only them and the libraries they link, not the application, the physics and CLI tests or the benchmarks,
# and compiles each library floor as one unity unit (half the compile time of file by file).
case "$kind" in
  release) cmake --build "build/$kind" -j "$jobs" ;;
  asan)    cmake --build "build/$kind" -j "$jobs" --target creepdem_unit_tests ;;
esac
