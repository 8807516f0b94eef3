# SPDX-License-Identifier: GPL-3.0-or-later
"""An ascii working copy of a case, for the post-processing tools.

The tools never touch the case's own results: they copy ``system``,
``constant`` and the time directories they need into a sub-folder (e.g.
CASE/snapshot/), convert it to ascii (``foamFormatConvert``), write the
cell and face centres and the cell volumes (``postProcess -funcs
"(writeCellCentres writeCellVolumes)"``) and read
from there.  ``one_step`` also advances the copy by one time step with the
grain model's ``writeFields true``, so that the model writes what it
computes (I, muI, etaCapped; g/g_loc for nonlocalFluidity).
"""

import os
import re
import shutil
import subprocess

from .fitwindow import FitWindowError, check_window

__all__ = ["time_dirs", "latest_time", "ascii_copy", "one_step",
           "CaseCopyError"]


#: cell centres C (boundary values: face centres) and volumes V
CENTRES = "(writeCellCentres writeCellVolumes)"


class CaseCopyError(RuntimeError):
    pass


def time_dirs(case):
    """The case's time directories except 0, sorted by time."""
    if not os.path.isdir(case):
        raise CaseCopyError("%s is not a directory" % case)
    times = [d for d in os.listdir(case)
             if re.fullmatch(r"[0-9.e+-]+", d)
             and os.path.isdir(os.path.join(case, d))]
    times = [t for t in times if float(t) > 0]
    return sorted(times, key=float)


def latest_time(case):
    times = time_dirs(case)
    if not times:
        raise CaseCopyError("no time directory after 0 in %s" % case)
    return times[-1]


def _edit_control_dict(work, entries):
    ctrl = os.path.join(work, "system", "controlDict")
    with open(ctrl) as f:
        s = f.read()
    for key, val in entries:
        s, n = re.subn(r"(?m)^%s\s+[^;]+;" % key, "%s %s;" % (key, val), s)
        if not n:
            s += "\n%s %s;\n" % (key, val)
    s = re.sub(r"(?ms)^functions\s*\{.*?^\}", "functions {}", s)
    with open(ctrl, "w") as f:
        f.write(s)


def _run(work, cmd, log):
    with open(os.path.join(work, log), "w") as f:
        r = subprocess.run(cmd, cwd=work, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode:
        raise CaseCopyError("%s failed; see %s"
                            % (" ".join(cmd), os.path.join(work, log)))


def ascii_copy(case, times, work):
    """Copy system, constant and ``times`` of ``case`` to ``work`` (emptied
    first), in ascii, with the cell centres C written for each time."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for d in ["system", "constant"] + list(times):
        src = os.path.join(case, d)
        if not os.path.isdir(src):
            raise CaseCopyError("%s has no %s" % (case, d))
        shutil.copytree(src, os.path.join(work, d))
    _edit_control_dict(work, [("writeFormat", "ascii")])
    _run(work, ["foamFormatConvert"], "log.foamFormatConvert")
    _run(work, ["postProcess", "-funcs", CENTRES], "log.C")
    return work


def one_step(case, time, work):
    """Copy ``time`` of ``case`` to ``work``, advance it by one step with
    the grain model's writeFields on, in ascii; the new time's name."""
    ascii_copy(case, [time], work)
    _edit_control_dict(work, [("startFrom", "latestTime"),
                              ("stopAt", "writeNow")])
    tp = os.path.join(work, "constant", "transportProperties")
    with open(tp) as f:
        s = f.read()
    s = re.sub(r"(?m)^\s*writeFields\s+\w+;\n", "", s)
    # writeFields true at the end of the grain model's coefficients
    m = re.search(r"transportModel\s+(muI|nonlocalFluidity)\s*;", s)
    block = m and re.search(r"\b%sCoeffs\s*\{" % m.group(1), s)
    if not block:
        raise CaseCopyError("%s: no grain model muI or nonlocalFluidity with "
                            "its Coeffs dictionary" % tp)
    depth, k = 1, block.end()
    while depth:
        depth += (s[k] == "{") - (s[k] == "}")
        k += 1
    s = s[:k - 1] + "    writeFields true;\n    " + s[k - 1:]
    with open(tp, "w") as f:
        f.write(s)
    _run(work, ["granularInterFoam"], "log.granularInterFoam")
    new = latest_time(work)
    _run(work, ["postProcess", "-funcs", CENTRES, "-time", new], "log.C")
    return new


def window_times(case, skip, end=None):
    """The written times t with skip <= t <= end (default: the latest);
    a window before t = 0 or after the latest time is refused."""
    times = time_dirs(case)
    if times:
        try:
            check_window(skip, end, float(times[-1]), "written time")
        except FitWindowError as err:
            raise CaseCopyError("%s: %s" % (case, err)) from None
    out = [t for t in times if float(t) >= skip - 1e-9
           and (end is None or float(t) <= end + 1e-9)]
    if not out:
        raise CaseCopyError("no written time in [%g, %s] in %s (written: %s)"
                            % (skip, "end" if end is None else "%g" % end,
                               case, " ".join(times) or "none after 0"))
    return out


def wall_patches(case):
    """Names of the patches of type wall in constant/polyMesh/boundary."""
    path = os.path.join(case, "constant", "polyMesh", "boundary")
    with open(path) as f:
        text = f.read()
    return [m.group(1) for m in
            re.finditer(r"(\w+)\s*\{[^{}]*?\btype\s+wall;", text)]
