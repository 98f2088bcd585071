#!/usr/bin/env bash
# Submits a stwo sweep as a Slurm job array (one shard per task) and a merge
# job that runs once every task has succeeded (--dependency=afterok).
#
#   scripts/slurm/submit-sweep.sh --tasks 16 --cpus 4 --out runs/paper \
#       [--stwo build/stwo] [--sbatch-arg --time=02:00:00 ...] -- --vary uavs=40,80,120 --seeds 10
#
# Everything after `--` goes to `stwo sweep` (not --out, --shard or --threads:
# those are set here). Results: OUT/shard-<task>/ per task, OUT/all/ (runs.csv,
# summary.csv) after the merge; logs in OUT/logs/ (sweep-<array job>_<task>.out,
# merge-<job>.out). Prints the two job ids: "ARRAY_JOB MERGE_JOB".
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
usage() {
  echo "usage: $0 --tasks N --out DIR [--cpus C] [--stwo PATH] [--sbatch-arg ARG]... -- SWEEP_ARGS..." >&2
  exit 2
}

tasks="" out="" cpus=1 stwo="$here/../../build/stwo"
sbatch_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks) tasks=${2:-}; shift 2 || usage ;;
    --out) out=${2:-}; shift 2 || usage ;;
    --cpus) cpus=${2:-}; shift 2 || usage ;;
    --stwo) stwo=${2:-}; shift 2 || usage ;;
    --sbatch-arg) sbatch_args+=("${2:-}"); shift 2 || usage ;;
    --) shift; break ;;
    *) echo "submit-sweep.sh: unknown option $1" >&2; usage ;;
  esac
done
[[ "$tasks" =~ ^[1-9][0-9]*$ ]] || { echo "submit-sweep.sh: --tasks needs a positive integer" >&2; usage; }
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || { echo "submit-sweep.sh: --cpus needs a positive integer" >&2; usage; }
[ -n "$out" ] || { echo "submit-sweep.sh: --out DIR is required" >&2; usage; }
[ $# -gt 0 ] || { echo "submit-sweep.sh: give the sweep's arguments after --, e.g. -- --vary uavs=40,80" >&2; usage; }
for a in "$@"; do
  case "$a" in
    --out|--out=*|--shard|--shard=*|--threads|--threads=*)
      echo "submit-sweep.sh: $a is set by this script; leave it out of the sweep's arguments" >&2; exit 2 ;;
  esac
done
if [ ! -x "$stwo" ]; then
  stwo=$(command -v "$stwo" || true)
  [ -n "$stwo" ] || { echo "submit-sweep.sh: no stwo binary (build it, or give --stwo PATH)" >&2; exit 1; }
fi
stwo=$(realpath "$stwo")
out=$(realpath -m "$out")

mkdir -p "$out/logs"
array_job=$(sbatch --parsable --array="0-$((tasks - 1))" --cpus-per-task="$cpus" \
  --output="$out/logs/sweep-%A_%a.out" --export="ALL,STWO_BIN=$stwo" "${sbatch_args[@]}" \
  "$here/sweep.sbatch" "$out" -- "$@")
array_job=${array_job%%;*}  # "ID;CLUSTER" on multi-cluster sites
merge_job=$(sbatch --parsable --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.out" --export="ALL,STWO_BIN=$stwo" "${sbatch_args[@]}" \
  "$here/merge.sbatch" "$out")
merge_job=${merge_job%%;*}
echo "submit-sweep.sh: array job $array_job ($tasks tasks x $cpus CPUs), merge job $merge_job; results in $out/all" >&2
echo "$array_job $merge_job"
