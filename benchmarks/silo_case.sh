#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# One two-orifice silo run with chosen settings, for the Δt / etaMax /
# fill-height tables of docs/numerics.md and tutorials/silo/README.md.
#
#   benchmarks/silo_case.sh NAME N endTime etaMax maxViscousNo fillHeight
#   e.g. benchmarks/silo_case.sh dt5 128 16 1800 5 140
#   benchmarks/silo_case.sh --smoke      (32 cells to t = 1: does it run?)
#
# Works in benchmarks/_work/NAME; prints the wall time and siloFlowRate's
# Q_hat over t >= 8 (t >= endTime/2 when endTime < 16).  Every edit must
# match: a tutorial changed since fails loudly.
#------------------------------------------------------------------------------
set -e
root="$(cd "$(dirname "$0")/.." && pwd -P)"
. "$root/etc/bashrc"
[ "${1:-}" = "--smoke" ] && set -- smoke_silo_case 32 1 1800 5 140
[ $# -eq 6 ] || { sed -n 5,8p "$0"; exit 2; }
name=$1 N=$2 tEnd=$3 etaMax=$4 visc=$5 fill=$6
script=silo_case.sh
. "$root/benchmarks/lib/silocase.sh"
copy_silo "$name"
sed -i "s/^preset .*/cellsAcross $N;/" system/siloDict
set_entry cellsAcross "$N" system/siloDict
set_entry fillHeight "$fill" system/siloDict
set_entry endTime "$tEnd" system/controlDict
set_entry writeInterval "$tEnd" system/controlDict
set_entry etaMax "$etaMax" constant/transportProperties
set_scheme viscousLimit
set_numeric controlDict maxViscousNo "$visc"
/usr/bin/python3 -m silofoam.silomesh . > log.silomesh
run_silo "$name" "$tEnd"
