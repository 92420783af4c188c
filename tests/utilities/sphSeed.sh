#!/bin/bash
# sphSeed on the damBreak tutorial: counts, mass within 1 % of rho0 times
# the water volume of alpha.water, and particles where they belong.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"

case="$(prepareCase "$tutorials/damBreak" sphSeed)" || exit 1
if ! sphSeed -case "$case" > "$case/log.sphSeed" 2>&1
then
    fail "sphSeed runs" "$(tail -n 5 "$case/log.sphSeed")"
    exit 0
fi
pass "sphSeed runs"

/usr/bin/python3 "$testLib/checkSeeding.py" "$case" --dx 0.0025 \
    --log "$case/log.sphSeed"
