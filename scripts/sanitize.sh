#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer):
# configures build-asan/ with -DEXOTENDON_SANITIZE=ON (g++; any error aborts the process, so a
# test fails), builds and runs ctest. The end-to-end tests run the sanitized program too.
#   ./scripts/sanitize.sh
# Leaks reported inside Debian's Simbody libraries (not our code) are suppressed by
# scripts/lsan.supp, which says why; nothing of ours is suppressed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# -Wno-maybe-uninitialized: under -fsanitize=address g++ 12 reports false "may be used
# uninitialized" warnings inside libstdc++'s own <regex>/<functional> headers, which -Werror turns
# into errors. Every other warning stays an error here, and the normal build keeps this one too.
# -O1 -g1 (line tables: the reports still name function, file and line): the sanitized build
# compiles in less than half the time of -O2 -g, which kept CI over its time budget; the checks are
# the same at every optimisation level.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEXOTENDON_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DEXOTENDON_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS=-Wno-maybe-uninitialized \
      > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
cmake --build build-asan -j "$jobs" >> build-asan.log 2>&1 || { tail -n 60 build-asan.log; exit 1; }
echo "built: build-asan (AddressSanitizer + UndefinedBehaviorSanitizer)"
ctest --test-dir build-asan --output-on-failure -j "$jobs"
