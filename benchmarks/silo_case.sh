#!/bin/bash
#------------------------------------------------------------------------------
# One two-orifice silo run with chosen settings, for the Δt / etaMax /
# fill-height tables of docs/numerics.md and tutorials/silo/README.md.
#
#   benchmarks/silo_case.sh NAME N endTime etaMax maxViscousNo fillHeight
#   e.g. benchmarks/silo_case.sh dt5 128 16 1800 5 140
#
# Works in benchmarks/_work/NAME; prints the wall time and siloFlowRate's
# Q_hat over t >= 8.
#------------------------------------------------------------------------------
set -e
root="$(cd "$(dirname "$0")/.." && pwd -P)"
. "$root/etc/bashrc"
[ $# -eq 6 ] || { sed -n 5,7p "$0"; exit 2; }
name=$1 N=$2 tEnd=$3 etaMax=$4 visc=$5 fill=$6
case="$root/benchmarks/_work/$name"
rm -rf "$case"; mkdir -p "$(dirname "$case")"
cp -r "$root/tutorials/silo/twoOrifice" "$case"; cd "$case"
sed -i "s/^cellsAcross .*/cellsAcross $N;/; s/^fillHeight .*/fillHeight $fill;/" system/siloDict
sed -i "s/^endTime .*/endTime $tEnd;/; s/^writeInterval .*/writeInterval $tEnd;/; s/^maxViscousNo .*/maxViscousNo $visc;/" system/controlDict
sed -i "s/^\( *etaMax *\)[0-9.e+-]*;/\1$etaMax;/" constant/transportProperties
grep -q "etaMax *$etaMax;" constant/transportProperties
/usr/bin/python3 -m silofoam.silomesh . > log.silomesh
blockMesh > log.blockMesh; cp -r 0.orig 0; setFields > log.setFields
start=$(date +%s)
granularInterFoam > log.granularInterFoam 2>&1
echo "$name: wall $(( $(date +%s) - start )) s"
siloFlowRate . --skip 8 | head -2
