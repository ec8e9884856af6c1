"""What the sections share: percentages, costs of an error level and how they read, the
observed order over a sweep."""
from ..numerics import cost_to_reach, fit_order


def pct(x, d=3):
    """A relative error in percent with its sign, d significant digits; 0 exactly as 0."""
    return f"{x * 100:+.{d}g}%" if x != 0 else "0"


def fmt_cost(c, unit="steps"):
    """A cost from cost_to_reach in units of the sweep and ms (two discs run in ms)."""
    if c is None:
        return "not reached"
    tag, s, t = c
    if tag == "<=":
        return f"reached at the coarsest point ({s:.0f} {unit}, {t * 1e3:.3g} ms)"
    return reach_prefix(tag) + f"{s:.3g} {unit}, {t * 1e3:.3g} ms"


def reach_prefix(tag):
    """'<= ' (reached at the coarsest point), 'by ' (at that point, the error changing sign
    since the one before) or nothing (interpolated)."""
    return {"<=": "<= ", "by": "by "}.get(tag, "")


def fmt_reach(c, unit, fmt="{:.3g}"):
    """A cost from cost_to_reach in units of the sweep and s (the strips and beams)."""
    if c is None:
        return "not reached"
    tag, s, t = c
    return reach_prefix(tag) + fmt.format(s) + f" {unit}, {t:.3g} s"


def costs(rows, key):
    """Where |rows[key]| falls below 1% and 0.1% for good, in steps per unit and Loop time."""
    s = [r["per"] for r in rows]
    t = [r["loop"] for r in rows]
    e = [r[key] for r in rows]
    return cost_to_reach(s, t, e, 1e-2), cost_to_reach(s, t, e, 1e-3)


def frac(c, per_e6):
    """A cost as a fraction of entry 6 (per_e6: units per entry 6)."""
    if c is None:
        return "not reached"
    return reach_prefix(c[0]) + f"{per_e6 / c[1]:.3g} x entry 6"


def order(rows, key, lo):
    """The observed order in dt over the rows with at least lo steps per unit."""
    return fit_order([r["dt"] for r in rows if r["per"] >= lo],
                     [r[key] for r in rows if r["per"] >= lo])
