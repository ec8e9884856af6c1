"""Section 3 of the page, the quasi-static pull-off, and its figure."""
import os

from .. import pulloff
from ..common import FIGS
from ..pulloff import PO
from .plot import plot
from .shared import costs, fmt_cost, order, pct


def peak_order(pof):
    """The observed order of the peak force over the whole sweep (odd N: the worst case)."""
    return order(pof, "e_F", 3)


def figure(pof):
    plot(os.path.join(FIGS, "pulloff.png"), "Quasi-static pull-off: peak tensile force",
         [("peak force", [p["per"] for p in pof], [p["loop"] for p in pof],
           [p["e_F"] for p in pof])],
         "steps per pull-off stretch T/kn",
         [("closed-form force sampled on the grid", [p["per"] for p in pof],
           [p["sampled"] for p in pof])])


def section(runs):
    pof, pspeed, rec = runs["pof"], runs["pspeed"], runs["rec"]
    pcf = pulloff.closed_form()
    o_po = peak_order(pof)
    doc = []
    w = doc.append
    w("## 3. Quasi-static pull-off\n")
    w("The set-up of `PullOff.LargestTensileForceMatchesClosedForm` "
      "(unittest/lammps/test_closed_forms.cpp), in `bench/accuracy/pulloff.lmp`: two discs of "
      f"r = 0.01 m, kn = {PO['kn']:g} Pa/m, ks = kn/2, mu = 0.5, T = c = {PO['T']:g} Pa, "
      "no damping; disc 1 held, disc 2 (prescribed, fix move) pressed in from touching to "
      f"delta = D = T/kn = {pcf['D']:g} m in N steps at u = {PO['u']:g} m/s, then pulled out "
      "at the same speed until the bond breaks. Pulled to delta = -s (0 < s < D), the region "
      "is II = {f_n >= -T}, |x| <= a(s) = sqrt(2 (D - s) / kappa), which lies inside the "
      "bonded region, and the tension is F(s) = kn a (2 D + 4 s) / 3, largest at s = D/2:\n")
    w(f"    F_max = 4/3 T sqrt(T / (kn kappa)) = {pcf['F']:.6f} N/m\n")
    w("The same peak holds for any bond formed at an overlap of at least D/2. Without "
      "dashpots the law has no rate, and with prescribed positions the force at every sample "
      "is the closed form at that overlap: the only error is that the samples delta_k = "
      "D - k D/N miss the peak. An odd N puts the peak halfway between two samples, the worst "
      "case, -3/(8 N^2) to leading order (F''/F = -3/D^2 at the peak); an even N samples it "
      "exactly. The timestep enters only through the pull per step u dt = D / N, so the "
      "pulling speed and dt are one variable, and entry 6 (the discs' dynamics) plays no "
      "part. (Derived, not run: with free discs and no dashpots the peak is the same, "
      "reached when the stretch first passes D/2, since the parts torn off before do not "
      "come back; there too only its sampling depends on dt.)\n")
    w("| steps per D | dt (s) | steps | peak force error | closed form on the same grid | "
      "Loop time (ms) |")
    w("| --- | --- | --- | --- | --- | --- |")
    for p in pof:
        w(f"| {p['per']} | {p['dt']:.3e} | {p['steps']} | {pct(p['e_F'], 4)} | "
          f"{pct(p['sampled'], 4)} | {p['loop'] * 1e3:.3f} |")
    w("")
    w("Pulling speed at a fixed number of steps per D (N = 7), and an even N:\n")
    w("| u (m/s) | dt (s) | steps per D | peak force error |")
    w("| --- | --- | --- | --- |")
    for p in [pof[pulloff.SWEEP.index(7)]] + pspeed + [rec["po"][0]]:
        w(f"| {p['u']:g} | {p['dt']:.3e} | {p['per']} | {p['e_F']:+.6e} |")
    w("")
    c1, c2 = costs(pof, "e_F")
    w("| quantity | observed order | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    w(f"| peak tensile force (odd N) | {o_po:.3f} | {fmt_cost(c1, 'steps per D')} | "
      f"{fmt_cost(c2, 'steps per D')} |")
    w("\n![pulloff](accuracy/pulloff.png)\n")
    return doc
