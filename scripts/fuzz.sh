#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UndefinedBehaviorSanitizer) in
# build-fuzz/ and runs each one after the other, bounded in runs and time:
#   ./scripts/fuzz.sh                      every target, 1 000 000 runs or 1200 s each
#   ./scripts/fuzz.sh table model          some targets (table, model, options)
#   RUNS=10000000 TIME=3600 ./scripts/fuzz.sh options
# Needs clang (apt-get install clang; Debian 12's clang 14 ships libFuzzer). Not run by CI.
# The seed corpora are fuzz/corpus/<target>/ (read only); new inputs the fuzzer finds go to
# build-fuzz/corpus/<target>/. A crash, leak, timeout or broken invariant stops the run and
# leaves the input as build-fuzz/artifacts/<target>/crash-* (or leak-*, timeout-*): fix the
# bug, then copy the input to fuzz/regressions/<target>/ so that the FuzzRegressions tests of the
# normal build replay it from then on.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
runs=${RUNS:-1000000}
seconds=${TIME:-1200}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(table model options)
cxx=${CXX_FUZZ:-$(command -v clang++ || command -v clang++-14 || true)}
[ -n "$cxx" ] || { echo "clang++ not found: apt-get install clang" >&2; exit 2; }

# SUNDIALS' CMake package asks for OpenMP, which clang finds only with libomp-dev; the fuzz
# targets link neither SUNDIALS nor OpenMP, so FindOpenMP is pointed at GCC's libgomp instead.
gomp=$(g++ -print-file-name=libgomp.so 2>/dev/null || echo libgomp.so)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
      -DEXOTENDON_FUZZ=ON -DEXOTENDON_BUILD_TESTS=OFF -DEXOTENDON_BUILD_BENCH=OFF \
      -DOpenMP_CXX_FLAGS=-fopenmp -DOpenMP_CXX_LIB_NAMES=gomp -DOpenMP_gomp_LIBRARY="$gomp" \
      > build-fuzz.log 2>&1 ||
    { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j "$(nproc 2>/dev/null || echo 2)" \
      $(printf -- '--target fuzz_%s ' "${targets[@]}") >> build-fuzz.log 2>&1 ||
    { tail -n 60 build-fuzz.log; exit 1; }

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for t in "${targets[@]}"; do
    mkdir -p "build-fuzz/corpus/$t" "build-fuzz/artifacts/$t"
    dict=(); [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
    echo "== fuzz_$t: up to $runs runs or $seconds s"
    # The first corpus folder receives new inputs; the seeds and regressions are only read.
    "build-fuzz/fuzz_$t" "${dict[@]}" -runs="$runs" -max_total_time="$seconds" -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t/" \
        "build-fuzz/corpus/$t" "fuzz/corpus/$t" "fuzz/regressions/$t" 2>&1 |
        tee "build-fuzz/fuzz_$t.log" | grep -E "^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::|==[0-9]+==|SUMMARY)" || true
    status=${PIPESTATUS[0]}
    if [ "$status" -ne 0 ]; then
        echo "fuzz_$t failed (exit $status): see build-fuzz/fuzz_$t.log and build-fuzz/artifacts/$t/" >&2
        exit "$status"
    fi
done
echo "fuzzing done: no crash, leak, timeout or broken invariant"
