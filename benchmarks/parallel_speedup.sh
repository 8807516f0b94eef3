#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# mpirun -np 2 speed-up of a silo: the same case to t = END
# serially and on 2 ranks (decomposePar simple 2 x 1), wall times of the
# solver runs.  Run it on an otherwise idle machine.
#
#   benchmarks/parallel_speedup.sh [PRESET [END]]     default: fine 1
#   benchmarks/parallel_speedup.sh --smoke   (32 cells to t = 0.05 in
#                                             benchmarks/_work: does it run?)
# Writes run/speedup/<PRESET>/speedup.txt.
#------------------------------------------------------------------------------
set -e
cd "$(dirname "$0")/.."
. etc/bashrc
if [ "${1:-}" = "--smoke" ]; then
    P=smoke END=0.05 top=benchmarks/_work/smoke_parallel_speedup
    resolution="cellsAcross 32;"
else
    P=${1:-fine}; END=${2:-1}; top=run/speedup/$P
    resolution="preset          $P;"
fi
rm -rf "$top"; mkdir -p "$top"
for mode in serial parallel; do
    c=$top/$mode
    cp -r tutorials/silo/twoOrifice "$c"
    sed -i "s/^preset .*/$resolution/" "$c/system/siloDict"
    grep -q "^$resolution" "$c/system/siloDict"
    sed -i "s/^endTime .*/endTime         $END;/" "$c/system/controlDict"
    (cd "$c" && /usr/bin/python3 -m silofoam.silomesh . > log.silomesh \
        && blockMesh > log.blockMesh && cp -r 0.orig 0 \
        && setFields > log.setFields)
done
# wall times of the solver runs alone (decomposePar not counted)
t0=$EPOCHREALTIME
(cd $top/serial && granularInterFoam > log.granularInterFoam 2>&1)
ts=$(echo "$EPOCHREALTIME - $t0" | bc -l)
(cd $top/parallel && decomposePar > log.decomposePar 2>&1)
t0=$EPOCHREALTIME
(cd $top/parallel \
    && mpirun -np 2 granularInterFoam -parallel > log.granularInterFoam 2>&1)
tp=$(echo "$EPOCHREALTIME - $t0" | bc -l)
steps=$(grep -c "^Time = " $top/serial/log.granularInterFoam)
cells=$(sed -n 's/.*nCells: \([0-9]*\).*/\1/p' $top/serial/log.blockMesh)
/usr/bin/python3 - "$P" "$END" "$ts" "$tp" "$steps" "$cells" <<'PY' | tee $top/speedup.txt
import sys
p, end, ts, tp, steps, cells = sys.argv[1:]
ts, tp = float(ts), float(tp)
print("preset %s to t = %s: %s cells, %s steps" % (p, end, cells, steps))
print("serial %.1f s, 2 ranks %.1f s: speed-up %.2f (efficiency %.0f %%)"
      % (ts, tp, ts / tp, 50 * ts / tp))
PY
