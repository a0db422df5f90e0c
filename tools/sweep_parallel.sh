#!/bin/sh
# sweep_parallel.sh [SETTING=VALUE ...] [GNU Parallel options]: the sweep of
# tools/sweep.mk through GNU Parallel instead of make -j: the same runs
# (tools/sweep_run.sh), the same OUTDIR/NAME/sweep.csv.
#
#   sh tools/sweep_parallel.sh -j2                          here, two at once
#   sh tools/sweep_parallel.sh VEHICLE=my/hexa.vehicle AREAS=45,55 -j2
#   sh tools/sweep_parallel.sh --sshloginfile hosts \
#       --workdir /scratch/vtolnoise -j1                     over ssh hosts
#
# The settings are sweep.mk's (VEHICLE, MISSION, SCENE, AREAS, PITCH, SPEED,
# OUTDIR, NAME, ROTORMAP, BUILD, POLARS, SWEEP_*), from the environment or
# as SETTING=VALUE arguments before the options of GNU Parallel; paths are
# relative to the working directory (over ssh, to --workdir) or absolute.
# Each job is `make -f tools/sweep.mk SETTINGS... DIR/p<P>_v<V>.row`, so
# a run already done is not done again; make then assembles the table.
# Over ssh, every host needs the built tree at the same path (a shared file
# system, or `make` run there) and writes its run folder under OUTDIR, so
# OUTDIR must be shared too.
set -eu
prog=sweep_parallel.sh
root=$(cd "$(dirname "$0")/.." && pwd)
settings="VEHICLE MISSION SCENE AREAS PITCH SPEED OUTDIR NAME ROTORMAP BUILD POLARS SWEEP_MAP_GRID
    SWEEP_SPACING SWEEP_DTHETA SWEEP_H SWEEP_GRID SWEEP_DT SWEEP_CHECK_TOL"
while [ "$#" -gt 0 ]; do
    case $1 in
    [A-Z]*=*)
        case " $(echo $settings) " in
        *" ${1%%=*} "*) export "$1"; shift; continue ;;
        *) echo "$prog: ${1%%=*}: not a setting of the sweep ($(echo $settings))" >&2; exit 2 ;;
        esac ;;
    esac
    break
done
command -v parallel > /dev/null 2>&1 || { echo "$prog: GNU Parallel is not installed" >&2; exit 1; }
# the settings as make arguments, each quoted for the shell that runs a job
args=
for s in $settings; do
    eval "set_=\${$s+y} val=\${$s-}"
    [ "$set_" = y ] || continue
    args="$args $s='$(printf '%s' "$val" | sed "s/'/'\\\\''/g")'"
done
mk="make -s --no-print-directory -f '$root/tools/sweep.mk'$args"
runs=$(eval "$mk runs")
[ -n "$runs" ] || { echo "$prog: no runs: PITCH and SPEED must each hold a value" >&2; exit 2; }
eval "$mk map" # the rotor map first, once (ROTORMAP=auto), not in every job
parallel "$@" "$mk {}" ::: $runs
eval "$mk all"
