#!/usr/bin/env bash
# One Slurm array task per case of a cohort CSV: SLURM_ARRAY_TASK_ID is the 1-based data row.
# Submit with pipelines/slurm/submit_cohort.sh (it counts the rows and adds the cohort-table
# job), or by hand:
#   sbatch --array=1-N pipelines/slurm/valvesph_array.sbatch COHORT.csv OUT_DIR
# The driver (`valvesph`) is taken from VALVESPH_BIN (the build's bin folder) or from PATH.
#SBATCH --job-name=valvesph
#SBATCH --cpus-per-task=8
#SBATCH --mem=16G
#SBATCH --time=12:00:00
#SBATCH --output=valvesph-%A_%a.out
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=1-N valvesph_array.sbatch COHORT.csv OUT_DIR" >&2
  exit 2
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "valvesph_array: error: SLURM_ARRAY_TASK_ID is not set (submit with sbatch --array)" >&2
  exit 2
fi
driver=(valvesph)
if [ -n "${VALVESPH_BIN:-}" ]; then driver=("$VALVESPH_BIN/valvesph" --bin "$VALVESPH_BIN"); fi

# Same checks as a whole batch (missing case files, duplicate ids), then only this row; each
# task uses the cores Slurm gave it. The cohort tables come from a job after the array.
exec "${driver[@]}" batch "$1" --out "$2" --row "$SLURM_ARRAY_TASK_ID" --jobs 1 \
  --threads "${SLURM_CPUS_PER_TASK:-0}" --no-cohort
