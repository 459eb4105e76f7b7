#!/usr/bin/env bash
# Submits a cohort to Slurm: one array task per case, then the cohort tables once all ended.
#   VALVESPH_BIN=$PWD/build/bin pipelines/slurm/submit_cohort.sh COHORT.csv OUT_DIR [sbatch args]
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: submit_cohort.sh COHORT.csv OUT_DIR [extra sbatch arguments]" >&2
  exit 2
fi
csv="$(realpath "$1")"; out="$(realpath -m "$2")"; shift 2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
driver="valvesph"
if [ -n "${VALVESPH_BIN:-}" ]; then driver="$VALVESPH_BIN/valvesph --bin $VALVESPH_BIN"; fi
# Data rows: lines that are neither blank nor '#' comments, less the header.
rows=$(( $(grep -v '^[[:space:]]*#' "$csv" | grep -c '[^[:space:]]') - 1 ))
if [ "$rows" -lt 1 ]; then echo "submit_cohort: error: $csv: no cases listed" >&2; exit 1; fi
array=$(sbatch --parsable --array="1-$rows" --export=ALL "$@" "$here/valvesph_array.sbatch" "$csv" "$out")
echo "submitted array job $array ($rows cases)"
tables=$(sbatch --parsable --dependency="afterany:$array" --job-name=valvesph-cohort \
  --output="$out/cohort-%j.out" --export=ALL --wrap "$driver cohort '$csv' --out '$out'")
echo "submitted cohort-table job $tables (after $array)"
