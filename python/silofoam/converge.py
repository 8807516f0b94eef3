# SPDX-License-Identifier: GPL-3.0-or-later
"""A grid estimate for any silo case: siloConverge.

    siloConverge CASE [--levels n1,n2,n3] [--jobs J] [-np N] [--skip T]

runs (or reuses) the case at three resolutions of its own geometry,
physics and numerics, its graded mesh with n1 < n2 < n3 cells across each
orifice (default: the case's n, 1.5 n and 2 n), each under
CASE/gridLevels/n<k> and fitted over the case's own window; then reports
Q-hat at each level, the observed order, the Richardson limit Q0 and its
band (silofoam.richardson), and the case's error against it.  The result
is CASE/gridEstimate.json, which siloFlowRate reports as the case's
discretisation error where no preset's measured one applies
(silofoam.discretisation).  A level whose folder has a flowRate.json
fitted over the same window is not run again; one whose run reached its
end time is only fitted again.  Levels that are not in
the asymptotic range are said to be, with the levels' spread as the band.
"""

import argparse
import concurrent.futures as cf
import json
import os
import re
import shutil
import sys

from . import richardson, silodict, sweep

__all__ = ["levels_of", "make_level", "estimate_case", "load", "main"]

#: what a level copies from the case
COPIED = ("system", "constant", "0.orig")
RESULT = "gridEstimate.json"
#: levels whose flow rates differ by more than this factor are on
#: different branches (flowing and creeping), not a grid series
BRANCH_RATIO = 1.5
#: the dictionaries an estimate holds for: changed, it no longer applies
SIGNED = ("system/siloDict", "system/controlDict", "system/fvSolution",
          "system/fvSchemes", "constant/transportProperties",
          "constant/granularProperties", "constant/g")


def signature(case):
    """A digest of the case's dictionaries (SIGNED)."""
    import hashlib
    h = hashlib.sha1()
    for rel in SIGNED:
        path = os.path.join(case, rel)
        h.update(rel.encode())
        if os.path.exists(path):
            with open(path, "rb") as f:
                h.update(f.read())
    return h.hexdigest()


def load(case):
    """The case's grid estimate, or None (none there, or made for other
    dictionaries than the case has now)."""
    path = os.path.join(case, RESULT)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        out = json.load(f)
    return out if out.get("signature") == signature(case) else None


def levels_of(geo, levels=None):
    """The levels' cells across an orifice: given, or the case's n, 1.5 n
    and 2 n (even on an axisymmetric wedge); GeometryError for a mesh
    that is not graded."""
    if geo.graded is None:
        raise silodict.GeometryError(
            "%s: siloConverge refines the cells across the orifice of a "
            "graded mesh (a graded preset or the graded entries); this case "
            "is uniform (cellsAcross)" % geo.source)
    n = geo.graded["orificeCells"]
    if levels is None:
        step = 2 if geo.axisymmetric else 1
        levels = [n, step * round(1.5 * n / step), 2 * n]
    if sorted(set(levels)) != list(levels) or len(levels) < 2:
        raise silodict.GeometryError(
            "--levels %s: two or more cell counts, rising"
            % ",".join(map(str, levels)))
    return list(levels)


def make_level(case, n):
    """CASE/gridLevels/n<n>: the case's dictionaries and initial fields
    with n cells across each orifice (siloDict orificeCells)."""
    level = os.path.join(case, "gridLevels", "n%d" % n)
    if os.path.exists(os.path.join(level, "system")):
        return level
    os.makedirs(level, exist_ok=True)
    for d in COPIED:
        shutil.copytree(os.path.join(case, d), os.path.join(level, d))
    path = os.path.join(level, "system", "siloDict")
    with open(path) as f:
        text = f.read()
    line = "orificeCells    %d;" % n
    text, k = re.subn(r"(?m)^orificeCells\s+[^;]+;", line, text)
    if not k:
        text, k = re.subn(r"(?m)^(preset\s+\w+;.*)$", r"\1\n" + line, text,
                          count=1)
    if k != 1:
        raise silodict.GeometryError("%s: no orificeCells or preset entry"
                                     % path)
    with open(path, "w") as f:
        f.write(text)
    silodict.read_silo_dict(level)          # a bad level stops here
    return level


def _finished(level):
    """Whether the level's run has written its end time (then only its
    fit is missing)."""
    from .foamdict import read
    try:
        end = float(read(os.path.join(level, "system",
                                      "controlDict"))["endTime"])
    except (OSError, KeyError, ValueError):
        return False
    times = []
    for name in os.listdir(level):
        try:
            times.append(float(name))
        except ValueError:
            pass
    return bool(times) and abs(max(times) - end) < 1e-9 * max(1.0, end)


def _fit(level, skip):
    """siloFlowRate on a finished level: (rc, wall time)."""
    import subprocess
    import time
    t0 = time.time()
    with open(os.path.join(level, "log.siloFlowRate"), "w") as log:
        rc = subprocess.call(["siloFlowRate", ".", "--skip", repr(skip)],
                             cwd=level, stdout=log, stderr=subprocess.STDOUT)
    return rc, time.time() - t0


def _fitted(level, skip):
    window = sweep.fitted_window(level)
    if window is None or abs(window[0] - skip) > sweep.WINDOW_TOL:
        return None
    with open(os.path.join(level, "flowRate.json")) as f:
        return json.load(f)


def level_estimate(rows):
    """The Richardson estimate of the levels (rows: 'dx', 'Q_hat',
    'steady', 'orificeCells'), not asymptotic where their flow rates differ
    by more than BRANCH_RATIO, and naming the levels that are not
    steady."""
    qs = [r["Q_hat"] for r in rows]
    est = richardson.estimate([r["dx"] for r in rows], qs)
    if min(qs) <= 0 or max(qs) > BRANCH_RATIO * min(qs):
        est = dict(est, asymptotic=False, note=(
            "the levels sit on different flow branches (Q_hat %.3g ... "
            "%.3g): a grid estimate needs them on one; start them flowing "
            "(sweep --flowing-start) or refine further" % (min(qs),
                                                           max(qs))))
    unsteady = [r["orificeCells"] for r in rows if r["steady"] is False]
    if unsteady:
        est = dict(est, note=est["note"] + "; not steady at n = %s"
                   % ", ".join(map(str, unsteady)))
    return est


def estimate_case(case, levels=None, jobs=1, np_=1, skip=None, log=print):
    """Run (or reuse) the levels and return the estimate (also written to
    CASE/gridEstimate.json)."""
    geo = silodict.read_silo_dict(case)
    levels = levels_of(geo, levels)
    if skip is None:
        own = sweep.fitted_window(case)
        skip = own[0] if own else sweep.case_skip
    dirs = {n: make_level(case, n) for n in levels}
    todo = [n for n in levels if _fitted(dirs[n], skip) is None]
    with cf.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        runs = {(pool.submit(_fit, dirs[n], skip) if _finished(dirs[n])
                 else pool.submit(sweep.run_case, dirs[n], np_, skip=skip)): n
                for n in todo}
        for fut in cf.as_completed(runs):
            rc, wall = fut.result()
            log("siloConverge: n = %d %s (%.0f s)" % (
                runs[fut], "done" if rc == 0 else "FAILED, rc %d" % rc, wall))
    rows = []
    for n in levels:
        fr = _fitted(dirs[n], skip)
        if fr is None:
            raise RuntimeError("siloConverge: level n = %d has no flow rate "
                               "(see %s/log.*)" % (n, dirs[n]))
        rows.append({"orificeCells": n, "dx": geo.w / n,
                     "Q_hat": fr["Q_hat"], "steady": fr.get("steady")})
    est = level_estimate(rows)
    n0 = geo.graded["orificeCells"]
    own = next((r["Q_hat"] for r in rows if r["orificeCells"] == n0), None)
    out = dict(est, levels=rows, skip=skip, orificeCells=n0,
               band=list(est["band"]), signature=signature(case))
    if own is not None:
        out["relative"] = own / est["Q0"] - 1
        out["band_relative"] = [own / b - 1 for b in est["band"]]
    with open(os.path.join(case, RESULT), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    return out


def describe(out):
    """The lines siloConverge prints."""
    lines = ["  n = %3d  dx_o = %.4f d  Q_hat = %.4f%s"
             % (r["orificeCells"], r["dx"], r["Q_hat"],
                "" if r["steady"] in (None, True) else "  (not steady)")
             for r in out["levels"]]
    lines.append("  grid limit Q0 = %.3f, band %.3f ... %.3f (%s)"
                 % (out["Q0"], out["band"][0], out["band"][1], out["note"]))
    if "relative" in out:
        lines.append("  the case (n = %d): %+.1f %% against Q0 (%+.1f ... "
                     "%+.1f %% over the band)" % (
                         out["orificeCells"], 100 * out["relative"],
                         100 * min(out["band_relative"]),
                         100 * max(out["band_relative"])))
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(prog="siloConverge", description=(
        "Q-hat at three orifice resolutions of a case and its grid limit"))
    ap.add_argument("case")
    ap.add_argument("--levels", default=None,
                    help="cells across an orifice, rising (default: the "
                    "case's n, 1.5 n, 2 n)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("-np", type=int, default=1, dest="np_")
    ap.add_argument("--skip", type=float, default=None,
                    help="fit from this time (default: the case's own "
                    "flowRate.json window, else %g)" % sweep.case_skip)
    a = ap.parse_args(argv)
    try:
        levels = ([int(x) for x in a.levels.split(",")] if a.levels
                  else None)
    except ValueError:
        ap.error("--levels %s: integers, comma-separated" % a.levels)
    if a.jobs < 1 or a.np_ < 1:
        ap.error("--jobs and -np must be >= 1")
    try:
        out = estimate_case(a.case, levels, a.jobs, a.np_, a.skip)
    except (silodict.GeometryError, RuntimeError) as err:
        print("siloConverge: ERROR: %s" % err, file=sys.stderr)
        return 1
    print("siloConverge: %s, fit t >= %g" % (a.case, out["skip"]))
    for line in describe(out):
        print(line)
    print("siloConverge: wrote %s" % os.path.join(a.case, RESULT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
