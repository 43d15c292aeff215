#!/bin/bash
# Integration test of the Slurm workflow (issue 16): a one-node cluster (scripts/slurm-local.sh),
# a batch of a few small trials submitted as a job array through scripts/exotendon-batch.sbatch
# with `sbatch --wait`, merged by a dependent job (`exotendon merge`), and compared byte for byte
# with the unsharded run. Installs slurm-wlm and munge with apt-get when missing (as root).
# Run by .ci/run; runnable alone after a build:  scripts/slurm_test.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
app=$build/exotendon
[ -x "$app" ] || { echo "slurm_test.sh: $app not built" >&2; exit 1; }

if ! command -v sbatch > /dev/null || ! [ -x /usr/sbin/slurmctld ] || ! [ -x /usr/sbin/munged ]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge > /dev/null
fi

tmp=$(mktemp -d /tmp/exotendon-slurm-test.XXXXXX)
export EXOTENDON_SLURM_DIR=$tmp/cluster
cleanup() {
    "$here/scripts/slurm-local.sh" stop || true
    rm -rf "$tmp"
}
trap cleanup EXIT
eval "$("$here/scripts/slurm-local.sh" start | tail -n 1)"

raj=$here/tests/data/rajagopal2016
cat > "$tmp/manifest.csv" << CSV
id,kinematics,moments,heel_strikes,resample,mass,speed
d70,,,,200,,1.25
d60,,,,200,60,
raj,$raj/coordinates.sto,$raj/id_walk.sto,0.45;1.4112,200,,1.25
d85,,,,250,85,1.1
d75,,,,150,75,
CSV
options=(--stiffness 0,0.25,0.5,0.75,1 --no-plots)

"$app" batch "$tmp/manifest.csv" --out "$tmp/unsharded" "${options[@]}" > /dev/null 2>&1

cd "$tmp"
export EXOTENDON=$app
jobid=$(sbatch --parsable --wait --array=0-2 --cpus-per-task=1 --mem-per-cpu=500M \
    --output="$tmp/task-%a.log" "$here/scripts/exotendon-batch.sbatch" \
    "$tmp/manifest.csv" "$tmp/runs" "${options[@]}") || {
    echo "slurm_test.sh: the job array failed" >&2
    cat "$tmp"/task-*.log >&2 || true
    exit 1
}
sbatch --wait --dependency=afterok:"$jobid" --mem=500M --output="$tmp/merge.log" \
    --wrap "'$app' merge '$tmp'/runs/shard-* --out '$tmp/merged' --no-plots" > /dev/null || {
    echo "slurm_test.sh: the merge job failed" >&2
    cat "$tmp/merge.log" >&2 || true
    exit 1
}
for s in 0 1 2; do
    grep -q "in shard $((s + 1))/3" "$tmp/task-$s.log" ||
        { echo "slurm_test.sh: task $s did not run shard $((s + 1))/3" >&2; cat "$tmp/task-$s.log" >&2; exit 1; }
done
if diff -r "$tmp/unsharded" "$tmp/merged" > "$tmp/diff.txt"; then
    echo "slurm_test.sh: OK: job array of 3 shards + merge = the unsharded batch, byte for byte" \
        "($(find "$tmp/merged" -type f | wc -l) files)"
else
    echo "slurm_test.sh: FAILED: the merged result differs from the unsharded run:" >&2
    head -n 20 "$tmp/diff.txt" >&2
    exit 1
fi
