#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# Cost per time step of each extension, counted in instructions (callgrind:
# repeatable whatever else the machine does).  Coarse two-orifice silo, 30
# fixed steps of dt = 1e-3 from rest; prints instructions and the ratio to
# the base model.  Measured numbers: docs/choosing-models.md.
#   benchmarks/cost_extensions.sh            (about 10 minutes)
#   benchmarks/cost_extensions.sh --smoke    (32 cells, 2 steps: does it run?)
#------------------------------------------------------------------------------
set -e
cd "$(dirname "$0")/.."
. etc/bashrc
work=benchmarks/_work/cost_extensions
resolution="preset coarse;" endTime=0.03
if [ "${1:-}" = "--smoke" ]; then
    work=benchmarks/_work/smoke_cost_extensions
    resolution="cellsAcross 32;" endTime=0.002
fi
rm -rf "$work"; mkdir -p "$work"

make_case() {   # name: a meshed coarse silo with fixed dt
    local c=$work/$1
    cp -r tutorials/silo/twoOrifice "$c"
    sed -i "s/^preset .*/$resolution/" "$c/system/siloDict"
    grep -q "^$resolution" "$c/system/siloDict"
    sed -i "s/^endTime .*/endTime $endTime;/; s/^adjustTimeStep .*/adjustTimeStep no;/; s/^writeInterval .*/writeInterval 100;/" "$c/system/controlDict"
    (cd "$c" && /usr/bin/python3 -m silofoam.silomesh . >/dev/null && blockMesh >/dev/null && cp -r 0.orig 0 && setFields >/dev/null)
}
# each edit must change its file: a tutorial edited since fails loudly
friction() { sed -i -z 's/wallFriction\n{\n    type            none;/wallFriction\n{\n    type HeleShaw; F 0.0333333;/' "$work/$1/constant/granularProperties"
             grep -q "type HeleShaw" "$work/$1/constant/granularProperties"; }
dilatancy() { sed -i -z 's/dilatancy\n{\n    type            none;/dilatancy\n{\n    type linear; phiMax 0.6; phiMin 0.2; phiG 0.2; relaxation 5;/' "$work/$1/constant/granularProperties"
              grep -q "type linear" "$work/$1/constant/granularProperties"; }
nonlocal() { sed -i 's/^\(\s*\)transportModel\s\+muI;.*/\1transportModel nonlocalFluidity;/' "$work/$1/constant/transportProperties"
             grep -q "transportModel nonlocalFluidity" "$work/$1/constant/transportProperties"; }

for c in base friction dilatancy nonlocal all; do make_case $c; done
friction friction; dilatancy dilatancy; nonlocal nonlocal
friction all; dilatancy all; nonlocal all

base=""
printf "%-10s %16s %7s\n" case instructions ratio
for c in base friction dilatancy nonlocal all; do
    (cd "$work/$c" && valgrind --tool=callgrind --callgrind-out-file=callgrind.out granularInterFoam > log.granularInterFoam 2>&1)
    grep -q "^End" "$work/$c/log.granularInterFoam"
    n=$(grep -m1 '^summary\|^totals' "$work/$c/callgrind.out" | awk '{print $2}')
    [ -z "$base" ] && base=$n
    printf "%-10s %16s %7.3f\n" "$c" "$n" "$(echo "$n/$base" | bc -l)"
done
