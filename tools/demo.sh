#!/bin/sh
# demo.sh: `make demo`, the paper's case study from the bundled data into out/.
#
# The case study needs every stage; until they are all built this says which
# are missing and fails, rather than pretending.  The stages land one issue at
# a time (trajopt, bemt, hanson, sphere, beamtrace, footprint).
BUILD=${BUILD:-build}
missing=""
for s in trajopt bemt hanson sphere beamtrace footprint; do
    [ -x "$BUILD/bin/$s" ] || missing="$missing $s"
done
if [ -n "$missing" ]; then
    echo "demo: the case study needs all six stages; not built yet:$missing" >&2
    echo "demo: what exists now: $(ls "$BUILD/bin" | tr '\n' ' ')(see README.md)" >&2
    exit 1
fi
mkdir -p out
if [ -x tools/case_study.sh ]; then
    exec sh tools/case_study.sh
fi
echo "demo: tools/case_study.sh (the case-study driver) is not written yet" >&2
exit 1
