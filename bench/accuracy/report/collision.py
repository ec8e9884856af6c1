"""Section 1 of the page, the head-on collision, and its figure."""
import os

from .. import collision
from ..common import FIGS
from .plot import plot
from .shared import costs, fmt_cost, frac, order, pct


def orders(col):
    """Observed orders of the duration, peak overlap and rebound speed, over the runs with at
    least 20 steps per contact (the page's header says so)."""
    return tuple(order(col, k, 20) for k in ("e_dur", "e_peak", "e_reb"))


def per_entry6(rec):
    """The contact duration in units of entry 6 at the largest overlap."""
    return collision.closed_form()["tc"] / rec["e6_col"]


def figure(col):
    plot(os.path.join(FIGS, "collision.png"), "Head-on collision (3/2-power law)",
         [(name, [c["per"] for c in col], [c["loop"] for c in col], [c[key] for c in col])
          for name, key in (("contact duration", "e_dur"), ("peak overlap", "e_peak"),
                            ("rebound speed", "e_reb"))],
         "steps per contact duration", [])


def section(runs):
    col, rec = runs["col"], runs["rec"]
    ccf = collision.closed_form()
    o_dur, o_peak, o_reb = orders(col)
    col_e6 = per_entry6(rec)
    doc = []
    w = doc.append
    w("## 1. Head-on collision (normal springs only)\n")
    w("Two discs of radius r = 0.01 m (2600 kg/m^3 per unit thickness, m = rho pi r^2) fly at "
      "each other at 0.05 m/s each (`bench/accuracy/collision.lmp`: `damping no cohesion no "
      "tangential no`, kn = 1e11 Pa/m, the set-up of bench/bench.py). Without rotation u_n(x) = "
      "delta - kappa x^2 / 2 (kappa = 2 / r), the region is {u_n >= 0} of half-width "
      "a = sqrt(2 delta / kappa), and F = kn int (delta - kappa x^2/2) dx = 4/3 kn a delta = "
      "K delta^(3/2), K = 4/3 kn sqrt(2 / kappa). Energy conservation with m_red = m/2 and the "
      "relative speed V = 0.1 m/s gives\n")
    w(f"    delta_max = (5 m_red V^2 / (4 K))^(2/5) = {ccf['dmax']:.6e} m")
    w(f"    t_c = 2 (delta_max / V) int_0^1 (1 - x^(5/2))^(-1/2) dx = 2 x {ccf['c']:.6f} "
      f"delta_max / V = {ccf['tc']:.6e} s")
    w("    rebound speed = V (no dissipation)\n")
    w("(the integral is (2/5) B(2/5, 1/2) = (2/5) Gamma(2/5) Gamma(1/2) / Gamma(9/10); "
      "bench/bench.py and the test use 1.4716, 2.6e-5 low). Measured: the duration between "
      "the zero crossings of the overlap (interpolated linearly; the overlap is linear in time "
      "outside the contact), the peak overlap from the parabola through the three largest "
      "samples (the largest sample itself in brackets), the rebound speed at the end of the "
      "run (the discs apart).\n")
    w("| steps per contact | dt (s) | dt / entry 6 at delta_max | steps | duration error | "
      "peak overlap error | (largest sample) | rebound speed error | Loop time (ms) |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for c in col:
        w(f"| {c['per']} | {c['dt']:.3e} | {c['dt'] / rec['e6_col']:.3f} | {c['steps']} | "
          f"{pct(c['e_dur'])} | {pct(c['e_peak'])} | {pct(c['e_peak_raw'])} | "
          f"{pct(c['e_reb'])} | {c['loop'] * 1e3:.3f} |")
    w("")
    w(f"Entry 6 at the largest overlap: {rec['e6_col']:.5e} s as LAMMPS reports it (smallest "
      f"value over the contact at 40 steps per contact), {ccf['dt_stable']:.5e} s from its "
      f"formula in docs/model.md at delta_max: t_c = {col_e6:.3f} x entry 6. Entry 6 is 0 "
      "before the discs touch, so a deck that sets its timestep from it needs the contacts "
      "present (or the closed-form t_c).\n")
    w("| quantity | observed order | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    for name, key, o in (("contact duration", "e_dur", o_dur), ("peak overlap", "e_peak", o_peak),
                         ("rebound speed", "e_reb", o_reb)):
        c1, c2 = costs(col, key)
        w(f"| {name} | {o:.2f} | {fmt_cost(c1, 'steps per contact')} ({frac(c1, col_e6)}) | "
          f"{fmt_cost(c2, 'steps per contact')} ({frac(c2, col_e6)}) |")
    w("")
    c20 = col[collision.SWEEP.index(20)]
    w("The rebound speed converges faster than second order in this sweep, but its error "
      "depends on where the contact ends between two steps: the recommended run below, at "
      f"{rec['col']['per']:.2f} steps per contact, gives {pct(rec['col']['e_reb'])} against "
      f"{pct(c20['e_reb'])} at 20 (with an integer number of steps per contact after 2.5 "
      "steps of approach, every run of the sweep begins and ends its contact about half-way "
      "between two steps; the recommended run ends it elsewhere). Its "
      "fitted order is that of this sweep, not a property of the scheme; it stays far below "
      "the two others.\n")
    w("![collision](accuracy/collision.png)\n")

    return doc
