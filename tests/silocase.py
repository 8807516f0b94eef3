# SPDX-License-Identifier: GPL-3.0-or-later
"""The silo tutorials as test cases: copy, edit, mesh, fill and run."""

import os
import re
import shutil

from conftest import ROOT, WORK
from foamcase import run
from silofoam import case as silofoam_case


def edit(case, rel, pattern, repl):
    """Replace the single match of pattern in case/rel."""
    path = os.path.join(case, rel)
    with open(path) as f:
        s = f.read()
    s2, n = re.subn(pattern, repl, s)
    assert n == 1, (rel, pattern, n)
    with open(path, "w") as f:
        f.write(s2)


def silo_case(group, name, tutorial="twoOrifice", cells=None, preset=None,
              control=None, friction=None, model=None, transport=None,
              scheme=None):
    """A fresh copy of a silo tutorial under tests/_work/group/name, meshed
    and filled (not run).

    cells or preset: the resolution (scheme: the numerics with cells,
    silofoam.case.SCHEME_PRESETS; viscousLimit by default); control:
    controlDict entries to set;
    friction: HeleShaw F; model: grain transportModel; transport:
    {coefficient: value} set in the coefficient dictionaries."""
    case = os.path.join(WORK, group, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", "silo", tutorial), case)
    if cells is not None:
        edit(case, "system/siloDict", r"(?m)^preset\s+\w+;",
             "cellsAcross %d;" % cells)
        silofoam_case.set_scheme(case, scheme or "viscousLimit",
                                 uniform=True)
    elif preset is not None:
        silofoam_case.set_preset(case, preset)
    if control:
        silofoam_case.set_entries(case, "controlDict", control)
    if friction:
        edit(case, "constant/granularProperties",
             r"(?ms)^(wallFriction\s*\{\s*)type\s+none;",
             r"\g<1>type HeleShaw; F %r;" % friction)
    if model is not None:
        edit(case, "constant/transportProperties", r"transportModel\s+muI;",
             "transportModel %s;" % model)
    for key, val in (transport or {}).items():
        edit(case, "constant/transportProperties",
             r"(?m)^(\s+%s\s+)[^;]+;" % key, r"\g<1>%s;" % val)
    run("/usr/bin/python3 -m silofoam.silomesh .", case, log="log.silomesh")
    run("blockMesh", case, log="log.blockMesh")
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run("setFields", case, log="log.setFields")
    return case


# granularProperties edit (for edit()): linear dilatancy instead of none
DILATANCY_ON = (r"(?ms)^(dilatancy\s*\{\s*)type\s+none;",
                r"\g<1>type linear; phiMax 0.6; phiMin 0.2; phiG 0.2; "
                r"relaxation 5;")


def silo_fields(case, t):
    """U, p_rgh and alpha.grains (internal, ascii) at time t."""
    from foamcase import read_internal_scalar, read_internal_vector
    return {name: reader(os.path.join(case, t, name)) for name, reader in
            (("U", read_internal_vector), ("p_rgh", read_internal_scalar),
             ("alpha.grains", read_internal_scalar))}


def max_relative_difference(a, b):
    """Largest max-norm difference of the fields of a and b, relative to
    each field's max-norm in a."""
    import numpy as np
    return max(np.max(np.abs(a[k] - b[k])) / max(np.max(np.abs(a[k])),
                                                  1e-300) for k in a)


def progress_lines(case, end):
    """The solver's progress lines of a run to t = end: one (t, outer
    iterations per step, Q_hat, t0, t1) per time unit, t0 ... t1 the
    interval of its Q_hat."""
    with open(os.path.join(case, "log.granularInterFoam")) as f:
        log = f.read()
    return [tuple(float(x) for x in m) for m in re.findall(
        r"(?m)^Progress: t = (\S+) / %g .*outer/step (\S+)  Q_hat (\S+) "
        r"\(t = (\S+) \.\.\. (\S+)\)" % end, log)]


def grain_volume_rate(case, t0, t1):
    """The mesh's grain volume lost per time unit between t0 and t1,
    from the logged grain volume."""
    import numpy as np
    from silofoam import flowrate
    vol = flowrate.read_series(case, "grainVolume")
    V0, V1 = (np.interp(t, vol[:, 0], vol[:, 1]) for t in (t0, t1))
    return (V0 - V1) / (t1 - t0)
