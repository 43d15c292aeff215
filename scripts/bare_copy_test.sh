#!/usr/bin/env bash
# The test suite of the repository alone, as a new user's clone has it: the committed tree (git
# archive of HEAD) is unpacked into a fresh temporary folder with nothing beside it — no shared
# data, so $EXOTENDON_SHARED_DATA is unset and the configured default names a folder that does
# not exist —, built in Release and tested with ctest. Passes only if no test fails and the
# skipped tests are exactly those of tests/unlicensed_tests.txt, each naming the unlicensed file
# it misses (scripts/check_unlicensed_skips.py report --bare). Run by .ci/run.
#   ./scripts/bare_copy_test.sh          (KEEP=1 keeps the temporary folder and says where)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
python=${EXOTENDON_PYTHON:-python3}

work=$(mktemp -d "${TMPDIR:-/tmp}/exotendon-bare.XXXXXX")
if [ "${KEEP:-0}" = 1 ]; then
    trap 'echo "kept: $work"' EXIT
else
    trap 'rm -rf "$work"' EXIT
fi
mkdir "$work/src"
git -C "$root" archive --format=tar HEAD | tar -x -C "$work/src"
if [ -e "$work/shared" ]; then echo "error: $work/shared exists" >&2; exit 1; fi
echo "bare copy of $(git -C "$root" rev-parse --short HEAD): $work/src (nothing beside it)"

cd "$work/src"
unset EXOTENDON_SHARED_DATA
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DEXOTENDON_BUILD_BENCH=OFF \
      > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "$jobs" >> build.log 2>&1 || { tail -n 60 build.log; exit 1; }
echo "built: $work/src/build"
status=0
ctest --test-dir build --output-on-failure -j "$jobs" --output-junit ctest-results.xml || status=$?
"$python" scripts/check_unlicensed_skips.py report --bare --junit build/ctest-results.xml \
    --list tests/unlicensed_tests.txt || status=1
if [ "$status" -ne 0 ]; then
    echo "bare copy: FAILED (a failure, or skips other than tests/unlicensed_tests.txt)" >&2
    exit 1
fi
echo "bare copy: passed; only the tests of tests/unlicensed_tests.txt were skipped"
