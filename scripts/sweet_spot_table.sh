#!/usr/bin/env bash
# What the modelling choices of docs/model.md §12 do to the sweet spot on the embedded default
# stride: runs `exotendon sweep` for every compensation (constant, muscle) × metabolic model
# (minetti-alexander, umberger2010, bhargava2004) on one grid and prints a Markdown table of the
# refined sweet spot (N·m/rad and % K_SEE), the ankle's cost there relative to no exoskeleton,
# the saving, and the whole-body estimate (PF share 0.27); then the same with a worn device of
# DEVICE_MASS kg a leg (§13.4, default 0.5, illustrative) for both compensations with
# minetti-alexander; then the triceps as soleus + gastrocnemius (§13.2, --triceps split) with the
# knee's compensation none and constant (§13.3) for both compensations with minetti-alexander.
# The table "What the modelling choices do to the sweet spot" of
# docs/robustness.md is this output.
#   ./scripts/sweet_spot_table.sh [PROGRAM]     (PROGRAM defaults to build/exotendon)
# Environment: GRID (default 0:0.05:1.5, fractions of K_SEE), DEVICE_MASS (kg a leg, default 0.5),
# KEEP=1 keeps the sweep folders.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
program=${1:-$root/build/exotendon}
grid=${GRID:-0:0.05:1.5}
device_mass=${DEVICE_MASS:-0.5}
python=${EXOTENDON_PYTHON:-python3}
[ -x "$program" ] || { echo "error: $program is not an executable (build first)" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/exotendon-sweet-spots.XXXXXX")
if [ "${KEEP:-0}" = 1 ]; then
    trap 'echo "kept: $work" >&2' EXIT
else
    trap 'rm -rf "$work"' EXIT
fi
for compensation in constant muscle; do
    for model in minetti-alexander umberger2010 bhargava2004; do
        "$program" sweep --no-plots --stiffness "$grid" --compensation "$compensation" \
            --metabolics "$model" --out "$work/$compensation-$model" >/dev/null
    done
    "$program" sweep --no-plots --stiffness "$grid" --compensation "$compensation" \
        --device-mass "$device_mass" --out "$work/$compensation-minetti-alexander-device" >/dev/null
    for knee in none constant muscle; do
        "$program" sweep --no-plots --stiffness "$grid" --compensation "$compensation" \
            --triceps split --knee-compensation "$knee" \
            --out "$work/$compensation-minetti-alexander-split-$knee" >/dev/null
    done
done
"$python" - "$work" "$grid" "$device_mass" <<'PY'
import csv
import json
import os
import sys

work, grid, device_mass = sys.argv[1], sys.argv[2], sys.argv[3]
print(f"Default stride, model M_bio calibrated, grid {grid} K_SEE, parabolic refinement:\n")
print("| compensation | metabolic model | sweet spot [N·m/rad] | [% K_SEE] | ankle cost "
      "[% of no exo] | saving | whole-body change |")
print("|---|---|---|---|---|---|---|")


def row(folder, compensation, model):
    with open(os.path.join(work, folder, "summary.json")) as f:
        info = json.load(f)
    with open(os.path.join(work, folder, "summary.csv")) as f:
        no_exo = next(csv.DictReader(f))  # K_EXO = 0, worn or not
    spot = info["sweet_spot"]
    best = spot["refined"] if spot["parabolic_refinement"] else spot["grid"]
    rel = best["cost_relative_to_no_exo"]  # against W_total(0) as worn
    # the whole-body estimate is against normal walking: W_total(0) without the device (§13.4)
    worn = float(no_exo["w_total_J"])
    normal = worn - float(no_exo["w_device_J"])
    edge = " (grid edge)" if spot["at_grid_edge"] else ""
    print(f"| {compensation} | {model} | {best['k_rot_Nm_per_rad']:.0f}{edge} | "
          f"{best['percent_k_see']:.1f} | {100 * rel:.1f} | {100 * (1 - rel):.1f} % | "
          f"{100 * info['inputs']['pf_share'] * (rel * worn / normal - 1):+.1f} % |")


for compensation in ("constant", "muscle"):
    for model in ("minetti-alexander", "umberger2010", "bhargava2004"):
        row(f"{compensation}-{model}", compensation, model)
for compensation in ("constant", "muscle"):
    row(f"{compensation}-minetti-alexander-device",
        f"{compensation}, device {device_mass} kg a leg", "minetti-alexander")
for compensation in ("constant", "muscle"):
    for knee in ("none", "constant", "muscle"):
        row(f"{compensation}-minetti-alexander-split-{knee}",
            f"{compensation}, triceps split, knee {knee}", "minetti-alexander")
PY
