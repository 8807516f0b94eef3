#!/bin/bash
#------------------------------------------------------------------------------
# mpirun -np 2 speed-up of a silo (issue G): the same case to t = END
# serially and on 2 ranks (decomposePar simple 2 x 1), wall times from the
# solver's ClockTime.  Run it on an otherwise idle machine.
#
#   benchmarks/parallel_speedup.sh [PRESET [END]]     default: fine 1
# Writes run/speedup/<PRESET>/speedup.txt.
#------------------------------------------------------------------------------
set -e
cd "$(dirname "$0")/.."
. etc/bashrc
P=${1:-fine}; END=${2:-1}
top=run/speedup/$P
rm -rf "$top"; mkdir -p "$top"
for mode in serial parallel; do
    c=$top/$mode
    cp -r tutorials/silo/twoOrifice "$c"
    sed -i "s/^preset .*/preset          $P;/" "$c/system/siloDict"
    sed -i "s/^endTime .*/endTime         $END;/" "$c/system/controlDict"
    (cd "$c" && /usr/bin/python3 -m silofoam.silomesh . > log.silomesh \
        && blockMesh > log.blockMesh && cp -r 0.orig 0 \
        && setFields > log.setFields)
done
(cd $top/serial && granularInterFoam > log.granularInterFoam 2>&1)
(cd $top/parallel && decomposePar > log.decomposePar 2>&1 \
    && mpirun -np 2 granularInterFoam -parallel > log.granularInterFoam 2>&1)
wall() { grep "ClockTime" "$1/log.granularInterFoam" | tail -1 \
         | sed 's/.*ClockTime = \([0-9.e+]*\) s.*/\1/'; }
ts=$(wall $top/serial); tp=$(wall $top/parallel)
steps=$(grep -c "^Time = " $top/serial/log.granularInterFoam)
cells=$(sed -n 's/.*nCells: \([0-9]*\).*/\1/p' $top/serial/log.blockMesh)
/usr/bin/python3 - "$P" "$END" "$ts" "$tp" "$steps" "$cells" <<'PY' | tee $top/speedup.txt
import sys
p, end, ts, tp, steps, cells = sys.argv[1:]
ts, tp = float(ts), float(tp)
print("preset %s to t = %s: %s cells, %s steps" % (p, end, cells, steps))
print("serial %.0f s, 2 ranks %.0f s: speed-up %.2f (efficiency %.0f %%)"
      % (ts, tp, ts / tp, 50 * ts / tp))
PY
