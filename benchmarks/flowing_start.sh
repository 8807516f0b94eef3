#!/bin/bash
#------------------------------------------------------------------------------
# Flowing start: run the standard two-orifice silo with the local,
# frictionless medium model to t = 6 (it flows), then switch on MODE and
# continue to t = 16 from that flowing state; siloFlowRate fits t >= 10.
# Used for the bistable models (nonlocal fluidity, high friction), whose
# runs from rest stay on a creeping branch (tutorials/silo/README.md).
#
#   benchmarks/flowing_start.sh MODE VALUE [L [XIMAX]]
#     MODE  F      Hele-Shaw wall friction F [1/d]
#           A      nonlocalFluidity with A (xiMax XIMAX, default 10)
#           phiG   linear dilatancy with phiG (relaxation 5)
#           high   high friction (0.77, 0.58); VALUE is ignored
#     L     edge-to-edge gap (default 18.75)
# The case is run/flowstart/<MODE><VALUE>[_L<L>][_xiMax<XIMAX>].
#------------------------------------------------------------------------------
set -e
cd "$(dirname "$0")/.."
. etc/bashrc
M=${1:?MODE}; V=${2:?VALUE}; L=${3:-18.75}; X=${4:-10}
C=run/flowstart/${M}$V
[ "$L" != "18.75" ] && C=${C}_L$L
[ "$X" != "10" ] && C=${C}_xiMax$X
rm -rf "$C"; mkdir -p run/flowstart; cp -r tutorials/silo/twoOrifice "$C"
cd "$C"
sed -i 's/^endTime .*/endTime         6;/' system/controlDict
sed -i "s/^separation .*/separation      $L;/" system/siloDict
/usr/bin/python3 -m silofoam.silomesh . > log.silomesh
blockMesh > log.blockMesh; cp -r 0.orig 0; setFields > log.setFields
granularInterFoam > log.granularInterFoam.start 2>&1
setblock() {  # file name body
    /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import re, sys
path, name, body = sys.argv[1:]
s = open(path).read()
s, n = re.subn(r"(?ms)^%s\s*\{.*?^\}" % name, "%s\n{\n    %s\n}" % (name, body), s)
assert n == 1, (path, name)
open(path, "w").write(s)
PY
}
case $M in
  F)    setblock constant/granularProperties wallFriction "type HeleShaw; F $V;" ;;
  phiG) setblock constant/granularProperties dilatancy \
            "type linear; phiMax 0.6; phiMin 0.2; phiG $V; relaxation 5;" ;;
  A)    sed -i 's/^\(\s*\)transportModel\s\+muI;.*/\1transportModel nonlocalFluidity;/; s/^\(\s*A\s\+\)[^;]*;/\1'"$V"';/; s/^\(\s*xiMax\s\+\)[^;]*;/\1'"$X"';/' constant/transportProperties ;;
  high) sed -i 's/^\(\s*mu_s\s\+\)[^;]*;/\10.77;/; s/^\(\s*dmu\s\+\)[^;]*;/\10.58;/' constant/transportProperties ;;
  *)    echo "flowing_start.sh: unknown MODE $M (F, A, phiG, high)" >&2; exit 1 ;;
esac
sed -i 's/^endTime .*/endTime         16;/' system/controlDict
granularInterFoam > log.granularInterFoam 2>&1
siloFlowRate . --skip 10 | tee log.siloFlowRate
