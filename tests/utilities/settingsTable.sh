#!/bin/bash
# sphFoam: weakly compressible SPH on OpenFOAM cases
# SPDX-License-Identifier: GPL-3.0-or-later (see the file LICENSE)
# The README's table of constant/sphProperties entries against the entries
# the code reads and their defaults: sphSeed on a case with only dx set,
# then on cases that select every alternative model.
. "$SPHFOAM_PROJECT_DIR/tests/lib/testFunctions"
plan 5

case="$(prepareCase "$tutorials/hydrostaticTank" settingsTable)" || exit 1
printf 'FoamFile { version 2.0; format ascii; class dictionary; object sphProperties; }\ndx 0.02;\n' \
    > "$case/constant/sphProperties"
sphSeed -case "$case" > "$case/log.defaults" 2>&1 \
    || fail "sphSeed runs with only dx" "$(tail -n 3 "$case/log.defaults")"

# Each line: the entries of one run selecting alternative models
logs=()
i=0
while read -r entries
do
    i=$((i + 1))
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object sphProperties; }\ndx 0.02;\n%s\n' \
        "$entries" > "$case/constant/sphProperties"
    sphSeed -case "$case" > "$case/log.models$i" 2>&1 \
        || fail "sphSeed runs with: $entries" "$(tail -n 3 "$case/log.models$i")"
    logs+=("$case/log.models$i")
done <<'MODELS'
kernel cubicSpline; momentum asymmetric; c0 20; viscosity laminar; sps on; densityDiffusion fourtakas; boundary mdbc; densityFilter mls; timeScheme symplectic; kernelGradientCorrection on;
MODELS

runChecker "settings table" "$testLib/checkSettingsTable.py" \
    "$SPHFOAM_PROJECT_DIR/README.md" \
    "$case/log.defaults" "${logs[@]}"
