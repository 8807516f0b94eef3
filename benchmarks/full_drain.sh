#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# Full drain (the reliability work, benchmark, not CI): a silo runs until it is empty or
# jammed, with no intervention, and its grain mass balance must close.
#
#   benchmarks/full_drain.sh [PRESET [TUTORIAL [QSTOP]]]
#   benchmarks/full_drain.sh --smoke   (32 cells to t = 0.5 in
#                                       benchmarks/_work: does it run?)
#     PRESET    coarse (default) | standard | fine
#     TUTORIAL  twoOrifice (default) | singleOrifice
#     QSTOP     the run stops once every outlet's grain flux is below QSTOP
#               (d^2 sqrt(g d), default 1, 5 % of the coarse silo's flowing
#               rate per outlet), checked from t = 20 on (runTimeControl);
#               endTime 3000 is only a ceiling.  The regularised mu(I) never
#               arrests: the heaps left beside the orifices creep out at a
#               rate ~ rho g h^2 W/etaMax (about 1 per outlet for etaMax
#               1800), so "jammed" means outflow below QSTOP
# Writes run/drain/<TUTORIAL>_<PRESET>/drain.json: drain time, grains left,
# why the run stopped and the mass-balance error (silofoam.flowrate).
#------------------------------------------------------------------------------
set -e
cd "$(dirname "$0")/.."
. etc/bashrc
if [ "${1:-}" = "--smoke" ]; then
    P=smoke T=twoOrifice QSTOP=1 C=benchmarks/_work/smoke_full_drain
    resolution="cellsAcross 32;" endTime=0.5 writeInterval=0.25 tStart=0.2
else
    P=${1:-coarse}; T=${2:-twoOrifice}; QSTOP=${3:-1}; C=run/drain/${T}_$P
    resolution="preset          $P;" endTime=3000 writeInterval=50 tStart=20
fi
rm -rf "$C"; mkdir -p "$(dirname "$C")"; cp -r tutorials/silo/$T "$C"
cd "$C"
sed -i "s/^preset .*/$resolution/" system/siloDict
grep -q "^$resolution" system/siloDict
sed -i "s/^endTime .*/endTime         $endTime;/; s/^writeInterval .*/writeInterval   $writeInterval;/" \
    system/controlDict
# one minMax condition per outlet flux function object, all in one group:
# the run ends when every outlet has (almost) stopped
conditions=""
for fo in $(sed -n 's/^    \(outlet[A-Za-z]*Flux\)$/\1/p' system/controlDict); do
    patch=$(/usr/bin/python3 -c "print('$fo'[:-4])")
    conditions="$conditions
        ${fo}Stopped
        {
            type            minMax;
            functionObject  $fo;
            fields          (\"sum($patch,alphaPhi0.grains)\");
            mode            minimum;
            value           $QSTOP;
            groupID         1;
        }"
done
[ -n "$conditions" ] || { echo "full_drain.sh: no outlet flux function objects in $T" >&2; exit 1; }
/usr/bin/python3 - "$conditions" "$tStart" <<'PY'
import sys
s = open("system/controlDict").read()
i = s.rindex("}")           # end of the functions dictionary
s = s[:i] + """
    drained
    {
        type            runTimeControl;
        libs            ("libutilityFunctionObjects.so");
        timeStart       %s;
        conditions
        {%s
        }
    }
""" % (sys.argv[2], sys.argv[1]) + s[i:]
open("system/controlDict", "w").write(s)
PY
/usr/bin/python3 -m silofoam.silomesh . > log.silomesh
blockMesh > log.blockMesh; cp -r 0.orig 0; setFields > log.setFields
t0=$(date +%s)
granularInterFoam > log.granularInterFoam 2>&1
wall=$(( $(date +%s) - t0 ))
/usr/bin/python3 - "$wall" "$P" <<'PY'
import glob, json, os, sys
import numpy as np
from silofoam import flowrate
wall = float(sys.argv[1])
outlets = sorted(os.path.basename(p)[:-4]
                 for p in glob.glob("postProcessing/*Flux"))
res, (t, V, tf, flux) = flowrate.analyse(".", outlets, t_skip=0.0)
log = open("log.granularInterFoam").read()
stopped = "condition satisfied" in log
left = float(V[-1] / V[0])
out = {
    "preset": sys.argv[2],
    "end_time": float(t[-1]),
    "stopped_by": "outflow below QSTOP (runTimeControl)" if stopped
                  else "endTime ceiling",
    "state": "empty" if left < 1e-3 else "jammed (grains left)",
    "grain_volume_left_fraction": left,
    "time_to_half_empty": float(t[np.argmax(V <= 0.5 * V[0])])
                          if V.min() <= 0.5 * V[0] else None,
    "mass_balance_rel_error": res["mass_balance_rel_error"],
    "finished_cleanly": log.rstrip().endswith("End"),
    "wall_s": wall,
}
json.dump(out, open("drain.json", "w"), indent=2)
print(json.dumps(out, indent=2))
# a condition whose result name is wrong counts as satisfied: refuse it
ok = (out["mass_balance_rel_error"] < 1e-6 and out["finished_cleanly"]
      and "Unable to find entry" not in log)
print("full drain: %s" % ("PASS (mass balance < 1e-6)" if ok else "FAIL"))
sys.exit(0 if ok else 1)
PY
