# SPDX-License-Identifier: GPL-3.0-or-later
"""Richardson extrapolation of a flow rate to the grid limit.

Q(h) = Q0 - c h^p on levels of cell size h (any ratios): three levels
give the observed order p and Q0; two levels give Q0 for an assumed p.
The estimate's band spans the limits at the observed order and at the
orders 1 and 2 from the finest pair, the two orders measured on the
tutorials' silos (docs/accuracy.md): it is not a fit's statistical
error.  Levels that are not monotone, or whose observed order lies
outside ORDER_RANGE, are "not in the asymptotic range": their limit is
the finest pair's at order 1, and their band also holds the finest level
(and the last three levels where they are not monotone).
"""


__all__ = ["ORDER_RANGE", "observed_order", "limit", "estimate"]

#: orders accepted as asymptotic
ORDER_RANGE = (0.5, 4.0)


def observed_order(h, q):
    """p with (q1 - q0)/(q2 - q1) = (h0^p - h1^p)/(h1^p - h2^p) for three
    levels h0 > h1 > h2 (q in the same order), by bisection in
    [0.05, 8]; None if the differences change sign or no p fits."""
    (h0, h1, h2), (q0, q1, q2) = h, q
    d1, d2 = q1 - q0, q2 - q1
    if d1 == 0 or d2 == 0 or (d1 > 0) != (d2 > 0):
        return None
    target = d1 / d2

    def f(p):
        return (h0 ** p - h1 ** p) / (h1 ** p - h2 ** p) - target
    lo, hi = 0.05, 8.0
    if f(lo) * f(hi) > 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def limit(h, q, p):
    """Q0 from the two finest levels (h1 > h2) at order p."""
    (h1, h2), (q1, q2) = h[-2:], q[-2:]
    return q2 + (q2 - q1) * h2 ** p / (h1 ** p - h2 ** p)


def _monotone(q):
    d = [b - a for a, b in zip(q, q[1:])]
    return all(x * y > 0 for x, y in zip(d, d[1:]))


def estimate(h, q):
    """{'Q0', 'band': (lo, hi), 'order' (None with two levels or outside
    the range), 'asymptotic', 'note'} for levels sorted coarse to fine."""
    if len(h) < 2 or len(h) != len(q):
        raise ValueError("estimate: two or more levels, one Q each")
    if any(a <= b for a, b in zip(h, h[1:])):
        raise ValueError("estimate: cell sizes must fall from level to level")
    bracket = [limit(h, q, 1.0), limit(h, q, 2.0)]
    out = {"order": None, "asymptotic": False}
    if len(h) >= 3:
        p = observed_order(h[-3:], q[-3:])
        if p is not None and ORDER_RANGE[0] <= p <= ORDER_RANGE[1]:
            q0 = limit(h, q, p)
            out.update(order=p, asymptotic=True, Q0=q0,
                       band=(min(bracket + [q0]), max(bracket + [q0])),
                       note="observed order %.2f" % p)
            return out
        why = ("the levels are not monotone" if not _monotone(q[-3:]) else
               "the differences do not shrink with the cell size"
               if p is None else
               "observed order %.2f outside [%g, %g]" % ((p,) + ORDER_RANGE))
        out["note"] = "not in the asymptotic range: " + why
    else:
        out["note"] = "two levels: order assumed 1 ... 2"
    # the first-order limit of the finest pair; where the levels are not
    # monotone, their spread too
    spread = [q[-1]] if _monotone(q[-3:]) else list(q[-3:])
    out.update(Q0=bracket[0], band=(min(bracket + spread),
                                    max(bracket + spread)))
    return out
