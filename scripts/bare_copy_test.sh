#!/usr/bin/env bash
# The test suite of the repository alone, as a new user's clone has it: the committed tree (git
# archive of HEAD) is unpacked into a fresh temporary folder with nothing beside it — no shared
# data, so $EXOTENDON_SHARED_DATA is unset and the configured default names a folder that does
# not exist —, and the README's commands run there: `./scripts/quickstart.sh test` (build in
# Release, ctest) and `./scripts/quickstart.sh` (the main job). Passes only if no test fails, the
# skipped tests are exactly those of tests/unlicensed_tests.txt, each naming the unlicensed file
# it misses (scripts/check_unlicensed_skips.py report --bare), and the main job writes its
# results. Run by .ci/run.
#   ./scripts/bare_copy_test.sh          (KEEP=1 keeps the temporary folder and says where)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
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
# The README's two commands, as a new user runs them (the second builds and tests).
status=0
./scripts/quickstart.sh test || status=$?
if [ -f build/ctest-results.xml ]; then
    "$python" scripts/check_unlicensed_skips.py report --bare --junit build/ctest-results.xml \
        --list tests/unlicensed_tests.txt || status=1
else
    status=1
fi
if [ "$status" -eq 0 ]; then
    ./scripts/quickstart.sh > main-job.log 2>&1 || { cat main-job.log; status=1; }
    [ -f results-default/summary.json ] || { echo "the main job wrote no results" >&2; status=1; }
fi
if [ "$status" -ne 0 ]; then
    echo "bare copy: FAILED (a failure, or skips other than tests/unlicensed_tests.txt)" >&2
    exit 1
fi
echo "bare copy: passed; only the tests of tests/unlicensed_tests.txt were skipped"
