# SPDX-License-Identifier: GPL-3.0-or-later
"""The time window [skip, end] over which siloFlowRate fits Q and
siloWallLoads and siloOrificeProfile average: checked against the run
before anything is read or copied.

A window must start at or after t = 0 (a negative skip would quietly fit
from the start, with the start-up transient) and at or before the last
sample, and end after it starts; an end past the last sample is the last
sample.
"""

import math

__all__ = ["FitWindowError", "check_window"]


class FitWindowError(ValueError):
    """A fit window that does not lie in the run; the message says why."""


def check_window(skip, end, last, samples="sample"):
    """ValueError unless 0 <= skip <= last and skip < end (end None: the
    last sample).  samples names what last is, for the message."""
    def number(x):
        return isinstance(x, (int, float)) and not isinstance(x, bool) \
            and math.isfinite(x)
    if not number(skip):
        raise FitWindowError("the window start (--skip) %r is not a finite "
                             "number" % (skip,))
    if skip < 0:
        raise FitWindowError(
            "the window start (--skip) %g is before t = 0; allowed: "
            "[0, %g] (the last %s)" % (skip, last, samples))
    if skip > last:
        raise FitWindowError(
            "the window start (--skip) %g is after the last %s, t = %g; "
            "allowed: [0, %g]" % (skip, samples, last, last))
    if end is not None and not (number(end) and end > skip):
        raise FitWindowError(
            "the window end (--end) %r is not after its start %g; allowed: "
            "(%g, inf), where past %g means the last %s"
            % (end, skip, skip, last, samples))
