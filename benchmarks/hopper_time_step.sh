#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# The conical hopper tutorial at a given largest time step, with one
# element of its numerics changed, for the tables of docs/numerics.md
# "2026-12-20" (the hopper's flow rate depends on the time step) and
# "2026-12-20" (the term that carried the step).
#
#   benchmarks/hopper_time_step.sh NAME DT [VARIANT ...]
#   e.g. benchmarks/hopper_time_step.sh base_dt0.0125 0.0125
#        benchmarks/hopper_time_step.sh norelax_dt0.0125 0.0125 norelax
#   benchmarks/hopper_time_step.sh --smoke   (to t = 0.5: does it run?)
#
# The tutorial (30 degrees, 16 cells across the orifice, harmonic cap)
# with controlDict maxDeltaT DT (0 < DT <= 0.025) and the outer loop used until
# 2026-12-21: 8 iterations, the viscosity not relaxed (the tutorial's own
# loop since 2026-12-21: relaxEta0.3 outer32).
# VARIANTs:
#   norelax      fvSolution without relaxationFactors (no UEqn.relax)
#   uncorrected  laplacian and snGrad without the non-orthogonal correction
#   notranspose  fvSchemes viscousTranspose { type none; }
#   gmsh         hopperMesh gmsh (unstructured above the lip)
#   angleA       hopperHalfAngle A instead of 30 (e.g. angle45)
#   outerN       nOuterCorrectors N (e.g. outer16)
#   etaMaxN      etaMax N (e.g. etaMax600)
#   capCAP       muI etaMaxCap CAP instead of harmonic (capmin)
#   cellsN       orificeCells N across the orifice instead of the
#                preset's 16 (e.g. cells32)
#   flat         the flat-bottomed cylinder of the same size instead of
#                the cone (hopper_convergence.py's flat_mesh_entries:
#                graded, the courant scheme), with the hopper's numerics
#                (etc/caseDicts/conicalHopper) kept
#   relaxUF      every equation's relaxation factor F instead of 1 (e.g.
#                relaxU0.5): the momentum diagonal A divided by F, so the
#                1/A of the face flux's pressure smoothing times F, while
#                the converged momentum balance is unchanged
#   relaxEtaW    the grain viscosity relaxed between outer iterations,
#                nu <- W nu(U, p) + (1 - W) nu_prev (fvSolution
#                relaxationFactors fields nu1 W; e.g. relaxEta0.5)
#   ddtCORR      ddtFluxCorrection CORR (none or standard) instead of the
#                hopper's full (ddtnone: as before 2026-12-20)
# Works in benchmarks/_work/NAME, t = 0 ... 16 from rest (HOPPER_END_TIME=T
# in the environment: to T); prints the wall
# time, Q_hat over t >= 8 (t >= endTime/2 for the smoke run) and the mean
# last-iteration eta change of the last 300 steps.  Every edit must match:
# a tutorial changed since fails loudly.  The Coulomb-wall and nonlocal
# rows come from silofoam.sweep (--coulomb-wall, --nonlocal-A) with
# --max-delta-t.
#------------------------------------------------------------------------------
set -e
root="$(cd "$(dirname "$0")/.." && pwd -P)"
. "$root/etc/bashrc"
tEnd=${HOPPER_END_TIME:-16}
if [ "${1:-}" = "--smoke" ]; then
    set -- smoke_hopper_time_step 0.025 norelax uncorrected cells12
    tEnd=0.5
fi
[ $# -ge 2 ] || { sed -n 8,11p "$0"; exit 2; }
name=$1 dt=$2
shift 2
script=hopper_time_step.sh
. "$root/benchmarks/lib/silocase.sh"
case="$root/benchmarks/_work/$name"
rm -rf "$case"; mkdir -p "$(dirname "$case")"
cp -r "$root/tutorials/silo/conicalHopper" "$case"; cd "$case"
# the tutorial runs at the preset's step: DT over it
set_numeric controlDict maxDeltaT "$dt"
set_entry endTime "$tEnd" system/controlDict
# the outer loop used until 2026-12-21, which the variants below change
set_numeric fvSolution PIMPLE/nOuterCorrectors 8
# fvSolution's viscosity relaxation W (1: none), by silofoam.sweep's rule
relax_viscosity() {
    /usr/bin/python3 -c "import sys; sys.path.insert(0, sys.argv[1])
from silofoam.sweep import set_relaxation
set_relaxation('system/fvSolution', float(sys.argv[2]))" "$root/python" "$1"
}
relax_viscosity 1
# entries silomesh reads: before meshing
for v in "$@"; do
    [ "$v" = flat ] || continue
    sed -i '/^hopperHalfAngle \|^hopperMesh /d' system/siloDict
    entries=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, sys.argv[1])
from hopper_convergence import flat_mesh_entries
print(flat_mesh_entries(16).replace(chr(10), r'\n'))" "$root/benchmarks")
    sed -i "s/^preset .*$/$entries/" system/siloDict
    grep -q "^expansionRatio " system/siloDict \
        || { echo "$script: no preset entry to replace" >&2; exit 1; }
done
for v in "$@"; do
    case $v in
    flat) ;;
    cells*)
        if grep -q "^ *orificeCells " system/siloDict; then
            set_entry orificeCells "${v#cells}" system/siloDict
        else
            sed -i "s/^\(preset .*\)$/\1\norificeCells ${v#cells};/" \
                system/siloDict
        fi ;;
    gmsh) set_entry hopperMesh gmsh system/siloDict ;;
    angle*) set_entry hopperHalfAngle "${v#angle}" system/siloDict ;;
    outer*) set_numeric fvSolution PIMPLE/nOuterCorrectors "${v#outer}" ;;
    etaMax*) set_entry etaMax "${v#etaMax}" constant/transportProperties ;;
    cap*) set_entry etaMaxCap "${v#cap}" constant/transportProperties ;;
    esac
done
/usr/bin/python3 -m silofoam.silomesh . --mesh > log.silomesh 2>&1 \
    || { tail -n 5 log.silomesh >&2; exit 1; }
# the rest of the numerics
for v in "$@"; do
    case $v in
    gmsh|angle*|outer*|etaMax*|cap*|cells*|flat) ;;
    ddt*) set_numeric fvSolution PIMPLE/ddtFluxCorrection "${v#ddt}" ;;
    relaxEta*) relax_viscosity "${v#relaxEta}" ;;
    relaxU*)
        grep -q '^ *"\.\*"  *1;' system/fvSolution \
            || { echo "$script: no relaxation factor \".*\" 1" >&2; exit 1; }
        sed -i "s/^\( *\"\.\*\"  *\)1;/\1${v#relaxU};/" system/fvSolution ;;
    norelax)
        /usr/bin/python3 - <<'EOF'
import re
p = "system/fvSolution"
s = open(p).read()
s, n = re.subn(r"\nrelaxationFactors\s*\{[^{}]*\{[^{}]*\}\s*\}", "", s)
assert n == 1, "hopper_time_step.sh: no relaxationFactors in " + p
open(p, "w").write(s)
EOF
        ;;
    uncorrected)
        set_numeric fvSchemes laplacianSchemes/default \
            "Gauss linear uncorrected"
        set_numeric fvSchemes snGradSchemes/default uncorrected ;;
    notranspose)
        /usr/bin/python3 -c "from silofoam import case
case.replace_entry('.', 'fvSchemes', 'viscousTranspose', {'type': 'none'})" ;;
    *) echo "$script: unknown variant $v" >&2; exit 2 ;;
    esac
done
cp -r 0.orig 0; setFields > log.setFields
start=$(date +%s)
granularInterFoam > log.granularInterFoam 2>&1
echo "$name (hopper, dt $dt${*:+, $*}): wall $(( $(date +%s) - start )) s"
skip=$(/usr/bin/python3 -c "print(min(8.0, $tEnd/2))")
siloFlowRate . --skip "$skip" | grep "Q_hat ="
grep "^Outer iterations" log.granularInterFoam | tail -n 300 \
    | sed 's/,//g' | awk '{e += $13; n++}
        END {printf "mean last eta change: %.2e over %d steps\n", e/n, n}'
