#!/usr/bin/env bash
# Set-up in one step on Debian 12: install what is missing (apt), build in Release, then
#   ./scripts/quickstart.sh         run the main job (a stiffness sweep on the default stride)
#   ./scripts/quickstart.sh test    run the whole test suite (ctest report: build/ctest-results.xml)
set -euo pipefail
mode=${1:-main}
case "$mode" in main|test) ;; *) echo "usage: $0 [main|test]" >&2; exit 2 ;; esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

packages=(cmake g++ ninja-build libsimbody-dev libsundials-dev libeigen3-dev libgtest-dev
          libbenchmark-dev nlohmann-json3-dev libcli11-dev libnlopt-cxx-dev python3-matplotlib python3-numpy)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "installing: ${missing[*]}"
    sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "$jobs" >> build.log 2>&1 || { tail -n 60 build.log; exit 1; }
echo "built: build/exotendon"

if [ "$mode" = main ]; then
    exec build/exotendon sweep --out results-default
fi
ctest --test-dir build --output-on-failure -j "$jobs" --output-junit ctest-results.xml
# Tests on unlicensed data, which the project does not distribute, skip where it is absent: say
# why, and fail if any other test skipped (tests/data/README.md).
python3 scripts/check_unlicensed_skips.py report --explain --junit build/ctest-results.xml
