"""Section 2 of the page, the bonded oscillator, and its figure."""
import os

from .. import oscillator
from ..common import FIGS, M
from ..oscillator import OSC
from .plot import plot
from .shared import costs, fmt_cost, frac, order, pct


def period_order(osc):
    """The observed order of the period over the whole sweep."""
    return order(osc, "e_P", 10)


def per_entry6(rec):
    """The period in units of entry 6 as LAMMPS reports it for this contact."""
    return oscillator.closed_form()["P"] / rec["e6_osc"]


def figure(osc):
    plot(os.path.join(FIGS, "oscillator.png"), "Bonded pair: period of the normal oscillation",
         [("period", [o["per"] for o in osc], [o["loop"] for o in osc],
           [o["e_P"] for o in osc])],
         "steps per period",
         [("Verlet's dispersion, closed form", [o["per"] for o in osc],
           [o["verlet"] for o in osc])])


def section(runs):
    osc, rec = runs["osc"], runs["rec"]
    ocf = oscillator.closed_form()
    o_osc = period_order(osc)
    osc_e6 = per_entry6(rec)
    doc = []
    w = doc.append
    d0, A = OSC["delta0"], ocf["A"]
    w("## 2. Bonded pair: small-amplitude normal oscillation\n")
    w(f"Two equal discs (r = 0.01 m, 2600 kg/m^3) are created overlapping by delta0 = {d0:g} "
      f"m at rest, with kn = {OSC['kn']:g} Pa/m and T = c = {OSC['T']:g} Pa (`damping no "
      "tangential no`; `bench/accuracy/oscillator.lmp`). They bond at setup over the region "
      "I = {u_n >= 0} of that overlap, [-a0, a0] with a0 = sqrt(2 delta0 / kappa), b = 2 a0. "
      "Disc 2 is then moved out (prescribed, 20 steps) to delta0/3, where the bond carries "
      "no force, given a relative speed V0 = A omega along the line of centres "
      f"(A = delta0/10), and both discs are integrated for {OSC['periods']} periods.\n")
    w("**The closed form.** docs/model.md's region rule is region = I u (III n II), III the "
      "region of the step before, II = {f_n >= -T}, f_n = kn u_n without dashpots. While "
      "delta <= delta0, I lies inside [-a0, a0], and the edges x = +-a0 carry f_n = "
      "kn (delta - kappa a0^2/2) = kn (delta - delta0) >= -T as long as delta0 - delta <= "
      "T / kn: the region stays [-a0, a0]. The normal force is the integral of kn u_n over "
      "it,\n")
    w("    F_n(delta) = kn int_{-a0}^{a0} (delta - kappa x^2 / 2) dx = kn (b delta - "
      "kappa a0^3 / 3)\n")
    w("linear in delta with dF_n/d delta = kn b (per unit thickness): the bond is a linear "
      "spring of stiffness k = kn b, at rest at the overlap kappa a0^2 / 6 = delta0 / 3. Two "
      "equal masses m on a spring have m_red = m/2, so\n")
    w(f"    omega = sqrt(kn b / m_red) = {ocf['omega']:.6f} rad/s,   P = 2 pi sqrt(m_red / "
      f"(kn b)) = {ocf['P']:.6e} s   (b = {ocf['b']:.6e} m, m = {M:.6f} kg/m)\n")
    lo, hi = d0 / 3 - A, d0 / 3 + A
    w(f"The overlap stays within [delta0/3 - A, delta0/3 + A] = [{lo:.3g}, {hi:.3g}] m (seen: "
      f"[{min(o['ovmin'] for o in osc):.4g}, {max(o['ovmax'] for o in osc):.4g}]): below "
      f"delta0, and the edges' tension reaches kn (delta0 - {lo:.3g}) = "
      f"{OSC['kn'] * (d0 - lo) / OSC['T']:.2f} T at most. Checked in every run: the width that "
      "`compute pair/local` p4 reports is the closed-form b (largest difference "
      f"{max(abs(o['b_err']) for o in osc):.1e} of b) and does not change over the run "
      f"(largest spread {max(o['wspread'] for o in osc):.1e} of b); the force at the rest "
      f"overlap is {max(abs(o['fn0']) for o in osc):.1e} N/m. The period is measured from the "
      "zero crossings of the relative velocity (each located by the cubic through the four "
      "samples around it), as twice the least-squares slope of the crossing times against "
      "their index.\n")
    w("Velocity Verlet on a linear spring has a closed-form error of its own: its positions "
      "obey x_{k+1} - 2 x_k + x_{k-1} = -(omega dt)^2 x_k, a sinusoid of frequency omega_h = "
      "acos(1 - (omega dt)^2 / 2) / dt, so P_h / P - 1 = -(omega dt)^2 / 24 + ... = "
      "-pi^2 / (6 N^2) for N steps per period (the column \"Verlet\"): the measured error is "
      "the integrator's, nothing else.\n")
    w("| steps per period | dt (s) | dt / entry 6 | steps | period error | Verlet P_h / P - 1 | "
      "Loop time (ms) |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    for o in osc:
        w(f"| {o['per']} | {o['dt']:.3e} | {o['frac']:.4f} | {o['steps']} | {pct(o['e_P'], 4)} | "
          f"{pct(o['verlet'], 4)} | {o['loop'] * 1e3:.3f} |")
    w("")
    w(f"Entry 6 reported by LAMMPS for this contact: {rec['e6_osc']:.6e} s (its formula in "
      f"docs/model.md at rest: {ocf['dt_stable']:.6e} s, 2/omega; LAMMPS's takes the stiffness "
      f"at the overlap the contact's speed carries it to): "
      f"P = {osc_e6:.4f} x entry 6, so f x entry 6 is {osc_e6:.3f} / f steps per period.\n")
    c1, c2 = costs(osc, "e_P")
    w("| quantity | observed order | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    w(f"| period | {o_osc:.3f} | {fmt_cost(c1, 'steps per period')} ({frac(c1, osc_e6)}) | "
      f"{fmt_cost(c2, 'steps per period')} ({frac(c2, osc_e6)}) |")
    w("\n![oscillator](accuracy/oscillator.png)\n")
    return doc
