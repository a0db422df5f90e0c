#!/bin/sh
# sweep.slurm [SETTING=VALUE ...]: the sweep of tools/sweep.mk as a Slurm
# job array, one run a task.  From the built tree, on a shared file system:
#
#   make -f tools/sweep.mk map && sbatch --array=0-8 tools/sweep.slurm
#   sbatch --array=0-3 tools/sweep.slurm VEHICLE=my/hexa.vehicle PITCH="5 15" SPEED="20 40"
#   then: make -f tools/sweep.mk SETTINGS...    (the same settings: it finds
#         every run done and only assembles OUTDIR/NAME/sweep.csv)
#
# The settings are sweep.mk's (VEHICLE, MISSION, SCENE, AREAS, PITCH, SPEED,
# OUTDIR, NAME, ROTORMAP, BUILD, POLARS, SWEEP_*), from the environment
# (sbatch passes it on) or as SETTING=VALUE arguments; paths are relative to
# the folder the job was submitted from, or absolute.  The array has one
# task per (pitch, speed) pair: 0 to (number of PITCH x number of SPEED) - 1;
# `make -f tools/sweep.mk runs` lists them in order.  Task i runs
# `make -f tools/sweep.mk SETTINGS... DIR/p<P>_v<V>.row` for the i-th.
# Build the sweep's rotor map first (make -f tools/sweep.mk SETTINGS... map,
# for ROTORMAP=auto), or every task builds its own copy of it at once.
# Slurm runs a copy of this script, so the tree is the submit folder; from
# elsewhere, set SWEEP_ROOT to the tree.
#SBATCH --job-name=vtolnoise-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=00:20:00
set -eu
prog=sweep.slurm
settings="VEHICLE MISSION SCENE AREAS PITCH SPEED OUTDIR NAME ROTORMAP BUILD POLARS SWEEP_MAP_GRID
    SWEEP_SPACING SWEEP_DTHETA SWEEP_H SWEEP_GRID SWEEP_DT SWEEP_CHECK_TOL"
for a in "$@"; do
    case " $(echo $settings) " in
    *" ${a%%=*} "*) case $a in *=*) export "$a"; continue ;; esac ;;
    esac
    echo "$prog: '$a' is not SETTING=VALUE for a setting of the sweep ($(echo $settings))" >&2
    exit 2
done
root=${SWEEP_ROOT:-${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/.." && pwd)}}
[ -f "$root/tools/sweep.mk" ] ||
    { echo "$prog: $root/tools/sweep.mk: no such file (set SWEEP_ROOT to the vtolnoise tree)" >&2; exit 1; }
i=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task}
mk="make -s --no-print-directory -f $root/tools/sweep.mk"
run=$($mk runs | sed -n "$((i + 1))p")
[ -n "$run" ] || { echo "$prog: task $i: the sweep has only $($mk runs | wc -l) runs" >&2; exit 2; }
$mk "$run"
