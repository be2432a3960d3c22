#!/usr/bin/env bash
# Renders a LightShop sequence as one Slurm job array: array task I of N renders frames A+I,
# A+I+N, … of A-B (`lsrender --shard slurm`), skipping frames already on disk, each frame written
# atomically. A failed or killed task is simply resubmitted (docs/farm.md).
#
#   sbatch --array=0-7 scripts/slurm/lsrender-array.sbatch SCENE SHADER A-B 'OUT/%04d.png' [lsrender options]
#
# Set LSRENDER to the lsrender binary when it is not on PATH on the nodes. Relative paths are
# taken from the folder sbatch was run in (Slurm starts the task there). The #SBATCH lines are
# defaults; options given to sbatch win.
#SBATCH --job-name=lsrender
#SBATCH --array=0-7
#SBATCH --cpus-per-task=1
#SBATCH --output=lsrender-%A_%a.log
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: sbatch [--array=0-N] $0 SCENE SHADER A-B 'OUT/%04d.png' [lsrender options]" >&2
  exit 2
fi
scene=$1 shader=$2 frames=$3 output=$4
shift 4
echo "lsrender-array: task ${SLURM_ARRAY_TASK_ID:-?} of array ${SLURM_ARRAY_JOB_ID:-?} on $(hostname)"
exec "${LSRENDER:-lsrender}" "$scene" "$shader" --frames "$frames" --shard slurm -o "$output" "$@"
