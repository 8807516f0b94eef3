#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# The two-orifice silo with or without Hele-Shaw wall friction under one
# time scheme and its variants, for the table of docs/numerics.md
# "2026-12-20: the Hele-Shaw effect depends on the time scheme".
#
#   benchmarks/hele_shaw_schemes.sh NAME SCHEME N F [VARIANT ...]
#   e.g. benchmarks/hele_shaw_schemes.sh vl_F viscousLimit 96 0.0333333
#        benchmarks/hele_shaw_schemes.sh c_lin_F courant 96 0.0333333 linear
#   benchmarks/hele_shaw_schemes.sh --smoke   (32 cells to t = 1: does it run?)
#
# SCHEME: viscousLimit or courant (silomesh's scheme on a uniform mesh of N
# cells across); F: the HeleShaw F (0: wallFriction none).  VARIANTs change
# one element of the scheme:
#   linear | harmonic   the face viscosity (fvSchemes interpolate(muEff)
#                       linear or grainHarmonic)
#   ddtstd              ddtFluxCorrection standard (fvSolution PIMPLE)
#   cellgrad            viscousTranspose wallTraction cellGradient
#   stab0               viscousTranspose stabilisation 0
#   piso                1 outer iteration, 3 correctors, not consistent
#   outer4              4 outer iterations, consistent yes
#   dtX                 maxDeltaT X
# Works in benchmarks/_work/NAME, t = 0 ... 16 from rest; prints the wall
# time and Q_hat over t >= 8 (t >= endTime/2 for the smoke run).  Every
# edit must match: a tutorial changed since fails loudly.
#------------------------------------------------------------------------------
set -e
root="$(cd "$(dirname "$0")/.." && pwd -P)"
. "$root/etc/bashrc"
tEnd=16
if [ "${1:-}" = "--smoke" ]; then
    set -- smoke_hele_shaw_schemes courant 32 0.0333333 linear
    tEnd=1
fi
[ $# -ge 4 ] || { sed -n 7,11p "$0"; exit 2; }
name=$1 scheme=$2 N=$3 F=$4
shift 4
script=hele_shaw_schemes.sh
. "$root/benchmarks/lib/silocase.sh"
copy_silo "$name"
grep -q "^preset " system/siloDict \
    || { echo "hele_shaw_schemes.sh: no preset in siloDict" >&2; exit 1; }
sed -i "s/^preset .*/cellsAcross $N;/" system/siloDict
set_entry endTime "$tEnd" system/controlDict
if [ "$F" != 0 ]; then
    /usr/bin/python3 -c "from silofoam.sweep import _set_block
_set_block('constant/granularProperties', 'wallFriction',
           'type HeleShaw; F $F;')"
fi
set_scheme "$scheme"
for v in "$@"; do
    case $v in
    linear) set_numeric fvSchemes "interpolationSchemes/interpolate(muEff)" \
        linear ;;
    harmonic) set_numeric fvSchemes "interpolationSchemes/interpolate(muEff)" \
        "grainHarmonic alpha.grains 0.99" ;;
    ddtstd) set_numeric fvSolution PIMPLE/ddtFluxCorrection standard ;;
    cellgrad) set_numeric fvSchemes viscousTranspose/wallTraction cellGradient ;;
    stab0) set_numeric fvSchemes viscousTranspose/stabilisation 0 ;;
    piso)
        set_numeric fvSolution PIMPLE/nOuterCorrectors 1
        set_numeric fvSolution PIMPLE/nCorrectors 3
        set_numeric fvSolution PIMPLE/consistent no ;;
    outer4)
        set_numeric fvSolution PIMPLE/nOuterCorrectors 4
        set_numeric fvSolution PIMPLE/consistent yes ;;
    dt*) set_numeric controlDict maxDeltaT "${v#dt}" ;;
    *) echo "hele_shaw_schemes.sh: unknown variant $v" >&2; exit 2 ;;
    esac
done
/usr/bin/python3 -m silofoam.silomesh . > log.silomesh
run_silo "$name ($scheme N = $N, F = $F${*:+, $*})" "$tEnd"
