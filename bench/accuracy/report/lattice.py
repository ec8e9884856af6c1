"""Section 4 of the page, the elastic strip's modulus against the lattice's closed form, and
its figures."""
import math
import os

from .. import lattice
from ..common import FIGS, LAT_FRAC
from ..lattice import LAT, M_LAT
from ..numerics import cost_to_reach, fit_order, local_orders_dt
from .plot import plot
from .shared import fmt_cost, pct, reach_prefix


def against_finest(rows):
    fine = min(rows, key=lambda r: r["dt"])
    for r in rows:
        r["e_pull"] = r["s_pull"] / fine["s_pull"] - 1
        r["e_half"] = r["s_half"] / fine["s_half"] - 1
        r["e_mod"] = (r["s_end"] - r["s0"]) / (fine["s_end"] - fine["s0"]) - 1


def prepare(runs):
    """The dt sweeps against their finest run: the modulus and the dynamic stresses (no
    closed form for the dynamics). The section and the figures read these errors."""
    against_finest(runs["lat_dt"])
    against_finest(runs["lat_dt0"])


def local_orders(rows, key):
    """From successive halvings of dt, without a reference."""
    return local_orders_dt(rows, key, lattice.HALVINGS, lattice.FRACS[-1])


def fmt_orders(rows, key):
    return ", ".join(f"{x:.2f}" for x in local_orders(rows, key))


def resolution_orders(lat_ny):
    """The observed orders in 1/ny of the grip and the gauge modulus."""
    inv = [1.0 / r["ny"] for r in lat_ny]
    return tuple(fit_order(inv, [r[k] for r in lat_ny]) for k in ("e_grip", "e_gauge"))


def resolution_costs(lat_ny, key):
    """Where |error| in key falls below 1% and 0.1%, in rows and Loop time."""
    return tuple(cost_to_reach([r["ny"] for r in lat_ny], [r["loop"] for r in lat_ny],
                               [r[key] for r in lat_ny], t) for t in (1e-2, 1e-3))


def figures(runs):
    lat_ny, lat_dt, lat_dt0 = runs["lat_ny"], runs["lat_dt"], runs["lat_dt0"]
    plot(os.path.join(FIGS, "lattice.png"), "Lattice modulus (normal springs only): resolution",
         [(name, [r["ny"] for r in lat_ny], [r["loop"] for r in lat_ny], [r[k] for r in lat_ny])
          for name, k in (("grip strain (the example's modulus)", "e_grip"),
                          ("gauge strain", "e_gauge"),
                          ("gauge strain / height factor", "e_corr"))],
         f"rows ny (nx = 40 ny / 6, dt = {LAT_FRAC:g} x entry 6)",
         [("height factor - 1, closed form", [r["ny"] for r in lat_ny],
           [r["hf"] - 1 for r in lat_ny])])
    plot(os.path.join(FIGS, "lattice_dt.png"),
         "Lattice, 6 rows: timestep (errors against the finest run)",
         [(name, [r["per"] for r in rows], [r["loop"] for r in rows], [r[k] for r in rows])
          for name, k, rows in (
              ("modulus after the hold", "e_mod", lat_dt),
              ("stress at the end of the pull", "e_pull", lat_dt),
              ("stress half-way through the pull", "e_half", lat_dt),
              ("end of the pull, gamma = 0", "e_pull", lat_dt0),
              ("half-way, gamma = 0", "e_half", lat_dt0))],
         "entry 6 / dt", [])


def section(runs):
    return intro(runs) + resolution(runs) + timestep(runs) + loading(runs)


def intro(runs):
    """The strip, the deck and the closed form with the stress convention's height factor."""
    lcf = lattice.closed_form(6)
    l6 = runs["lat_ny"][lattice.ROWS.index(6)]
    doc = []
    w = doc.append
    w("## 4. Elastic strip: the lattice modulus against its closed form\n")
    w("The strip of `examples/tension/in.tension -var tangential no` (10 mm discs in hexagonal "
      "rows, bonded at an overlap of 2 um, sandstone.plane: kn = 1e12 Pa/m, T = 2e6 Pa; normal "
      "springs only), in `bench/accuracy/lattice.lmp`, at ny rows of nx = 40 ny / 6 discs "
      "(the example's aspect ratio; nx = 40, ny = 6 is the example). The two outermost columns "
      "at each end are grips; the right one is pulled at a constant speed to a strain of "
      f"{LAT['strain']:g} in tload, then held for thold while fix viscous gamma damps the "
      "rest; the stress is the grip force over H + d (H between the bottom and top row "
      "centres), the strain that of the grips' distance (the example's modulus) or that of "
      "two slabs at x = -L/4 and L/4 (the gauge, away from the grips). Made for a sweep in dt "
      "and size, the deck differs from the example in three ways: it starts from the relaxed "
      "state exactly (the discs bond at the initial overlap, then every position is scaled so "
      "that each bond sits at its force-free overlap overlap/3; the stress there is "
      f"{l6['s0']:.1e} Pa), it has no dashpots (`damping no`: the damping is gamma alone), and "
      "its times and damping are physical: dt = tload / ceil(tload / (f x entry 6)), so that "
      f"every run samples the same times, and tload = {LAT['tload']:g} s x ny/6, thold = "
      f"{LAT['thold']:g} s x ny/6, gamma = {LAT['gamma']:g} N s/m^2 x 6/ny (the strip's slowest "
      "mode, its bending, goes as 1/ny at a fixed aspect ratio; gamma damps it near "
      "critically).\n")
    w("**The closed form.** With the bonded region fixed (its edges stay below T), a bond is a "
      "linear spring K = kn b, b = 2 sqrt(2 overlap / kappa) (section 2), and a triangular "
      "lattice of central springs K has the plane modulus and Poisson ratio\n")
    w(f"    E = 2 K / sqrt(3) = {lcf['E']:.6e} Pa,   nu = 1/3   (K = {lcf['K']:.6e} N/m per "
      f"unit thickness, b = {lcf['b']:.3e} m)\n")
    w("Under uniaxial stress the strain eps along the rows and -eps/3 across them leaves the "
      "bonds at +-60 degrees unstretched (eps cos^2 60 - eps/3 sin^2 60 = 0): the free top "
      "and bottom rows carry no force across, uniform strain is exact for the finite strip "
      "away from the grips, and each row carries K a eps. The ny rows of spacing a (at rest: "
      "d - overlap/3) then carry ny a sqrt(3)/2 of height, not the H + d = (ny - 1) a0 "
      "sqrt(3)/2 + d that the stress divides by: the measured modulus is E times the height "
      "factor\n")
    w("    f_h(ny) = ny a sqrt(3)/2 / ((ny - 1) a0 sqrt(3)/2 + d)   (a0 = d - overlap; 0.1340 a "
      "of height too many, -0.155/ny to leading order)\n")
    w(f"a closed-form property of the stress convention ({lattice.closed_form(4)['hf']:.5f} at "
      f"4 rows, {lcf['hf']:.5f} at 6, {lattice.closed_form(24)['hf']:.5f} at 24), not an "
      "error of the model. The grips add the rest: they hold the ends' width (no lateral "
      "contraction there, so the ends are stiffer) and their rigid discs are part of the "
      "length over which the strain is taken.\n")
    return doc


def resolution(runs):
    lat_ny = runs["lat_ny"]
    o_grip, o_gauge = resolution_orders(lat_ny)
    doc = []
    w = doc.append
    w(f"**Resolution** (dt = {LAT_FRAC:g} x entry 6): errors against E; the last column "
      "divides the gauge modulus by the closed-form height factor as well, which leaves what "
      "the discretisation does not explain.\n")
    w("| rows ny | discs nx | discs | steps | Loop time (s) | f_h - 1 | modulus (grip strain) | "
      "modulus (gauge) | gauge / f_h | grip / f_h (grips' share) | Poisson ratio (gauge) |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in lat_ny:
        w(f"| {r['ny']} | {r['nx']} | {r['n']} | {r['steps']} | {r['loop']:.3f} | "
          f"{pct(r['hf'] - 1, 4)} | {pct(r['e_grip'], 4)} | {pct(r['e_gauge'], 4)} | "
          f"{pct(r['e_corr'], 3)} | {pct(r['e_end'], 4)} | {r['nu']:.5f} |")
    w("")
    g1, g2 = resolution_costs(lat_ny, "e_grip")
    h1, h2 = resolution_costs(lat_ny, "e_gauge")
    c1, c2 = resolution_costs(lat_ny, "e_corr")
    w("| modulus | observed order in 1/ny | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    flips = any(a["e_grip"] * b["e_grip"] < 0 for a, b in zip(lat_ny, lat_ny[1:]))
    w(f"| grip strain (the example's) | {'none: changes sign' if flips else f'{o_grip:.2f}'} | "
      f"{fmt_cost(g1, 'rows')} | {fmt_cost(g2, 'rows')} |")
    w(f"| gauge strain | {o_gauge:.2f} | {fmt_cost(h1, 'rows')} | {fmt_cost(h2, 'rows')} |")
    w(f"| gauge strain / f_h | - | {fmt_cost(c1, 'rows')} | {fmt_cost(c2, 'rows')} |")
    w("")
    ends = [r["e_end"] for r in lat_ny]
    w("(cost: Loop time of the whole deck, one run without per-step output; interpolation in "
      "ny as for the steps above). The gauge modulus is the closed form times f_h to "
      f"{max(abs(r['e_corr']) for r in lat_ny) * 100:.2g}% or better at every resolution: the "
      "discretisation error of the lattice modulus measured away from the grips is the stress "
      "convention's height, first order in 1/ny, and the model adds nothing measurable. The "
      f"grips' share (grip strain / f_h) falls from {pct(ends[0], 3)} at {lattice.ROWS[0]} "
      f"rows to {pct(ends[-1], 3)} at {lattice.ROWS[-1]}, more slowly than 1/ny (the rigid "
      "grip discs are a "
      "fraction 1/nx of the length, the held width of the ends a fixed fraction at a fixed "
      "aspect ratio). The example's modulus (grip strain) has the two errors of opposite sign, "
      "the height (-) and the grips (+): it lies within 1% of E from about 4 rows on because "
      "they partly cancel, crosses zero between 12 and 16 rows and grows again, so that its "
      "0.1% is no convergence. To measure the lattice's own modulus, divide the grip force "
      "by ny a sqrt(3)/2 and take the gauge strain.\n")
    w("![lattice: resolution](accuracy/lattice.png)\n")
    return doc


def timestep(runs):
    lat_dt, lat_dt0 = runs["lat_dt"], runs["lat_dt0"]
    lcf = lattice.closed_form(6)
    l6 = runs["lat_ny"][lattice.ROWS.index(6)]
    doc = []
    w = doc.append
    rho = M_LAT / (LAT["d"] ** 2 * math.sqrt(3) / 2)
    P_ax = 2 * (40 - 2) * LAT["d"] / math.sqrt(lcf["E"] / rho)
    w(f"**Timestep** (6 rows, dt = f x entry 6; entry 6 = {l6['e6']:.6e} s for this strip, "
      "normal springs only and no dashpots; the example's own dt, 0.3 x its entry 6 with "
      f"tangential springs, is 3.2408e-06 s = {3.24082483077828e-06 / l6['e6']:.3f} x this "
      "one). Errors against the finest run of the sweep: the modulus after the hold, and the "
      "stresses at the end of the pull and half-way through it, a dynamic state (the grip "
      "starts at a constant speed, which sends a stress wave along the strip, and stops "
      "there). The observed order is taken from successive halvings of dt "
      f"({', '.join(f'{f:g}' for f in lattice.HALVINGS)} x entry 6), without a reference: "
      "log(|q(2h) - q(h)| / |q(h) - q(h/2)|) / log 2, one value per triple, coarse to fine. "
      "The same pull without any damping (gamma = 0, hold left out) shows the dynamic "
      "stress of an undamped strip.\n")
    w("| f = dt / entry 6 | dt (s) | steps | Loop time (s) | modulus (grip) against E | "
      "modulus against the finest dt | stress, end of pull | stress, half-way |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in lat_dt:
        w(f"| {r['frac']:.4f} | {r['dt']:.4e} | {r['steps']} | {r['loop']:.3f} | "
          f"{pct(r['e_grip'], 6)} | {r['e_mod']:+.2e} | {r['e_pull']:+.3e} | "
          f"{r['e_half']:+.3e} |")
    w("")
    w("gamma = 0:\n")
    w("| f = dt / entry 6 | dt (s) | Loop time (s) | stress, end of pull | stress, half-way |")
    w("| --- | --- | --- | --- | --- |")
    for r in lat_dt0:
        w(f"| {r['frac']:.4f} | {r['dt']:.4e} | {r['loop']:.3f} | {r['e_pull']:+.3e} | "
          f"{r['e_half']:+.3e} |")
    w("")

    def costs_1_and_01pct(rows, key):
        return [cost_to_reach([r["per"] for r in rows], [r["loop"] for r in rows],
                              [r[key] for r in rows], t) for t in (1e-2, 1e-3)]
    fmt_cost_entry6 = lambda c: "not reached" if c is None else \
        (reach_prefix(c[0]) + f"{1 / c[1]:.3g} x entry 6, {c[2]:.3g} s")
    w("| quantity | local orders in dt, coarse to fine | largest error | 1% reached at | "
      "0.1% reached at |")
    w("| --- | --- | --- | --- | --- |")
    for name, key, rows in (("modulus after the hold", "e_mod", lat_dt),
                            ("stress at the end of the pull", "e_pull", lat_dt),
                            ("stress half-way through the pull", "e_half", lat_dt),
                            ("end of the pull, gamma = 0", "e_pull", lat_dt0),
                            ("half-way, gamma = 0", "e_half", lat_dt0)):
        a, b = costs_1_and_01pct(rows, key)
        w(f"| {name} | {fmt_orders(rows, key)} | {max(abs(r[key]) for r in rows):.2e} | "
          f"{fmt_cost_entry6(a)} | {fmt_cost_entry6(b)} |")
    w("")
    w("The quasi-static modulus does not depend on dt: it moves by "
      f"{max(abs(r['e_mod']) for r in lat_dt):.1e} at most over the sweep (what is left of the "
      "transient; its local orders are noise), since a static state is a fixed point of "
      "velocity Verlet whatever the step. What the timestep changes is the "
      "dynamics on the way, and there the error is small at any stable dt: the strip's "
      "response is carried by its slow modes (the axial one: 2 L / c = "
      f"{P_ax * 1e3:.2f} ms for the L = 38 d between the grips, c = sqrt(E / rho), rho = "
      "m / (a^2 sqrt(3)/2), some "
      f"{P_ax / l6['e6']:.0f} x entry 6), and gamma damps the disc-scale modes that the grip's "
      "start excites. Damped, the end-of-pull stress converges at second order at the "
      "coarse steps and more slowly at the fine ones, where the differences are of order "
      "1e-7 of the stress (not isolated: LAMMPS computes velocity-dependent forces, here fix "
      "viscous, from the half-step velocity, which is first order in dt). Undamped, the "
      "disc-scale modes stay, their phase at a given time depends on dt, and the stresses "
      "approach their limit irregularly (the local orders above), with errors up to "
      f"{max(abs(r['e_pull']) for r in lat_dt0):.1e} (end of the pull) and "
      f"{max(abs(r['e_half']) for r in lat_dt0):.1e} (half-way) of the stress, still below 1%. "
      "The cost of an elastic strip is set by the stability limit and by the number "
      "of rows, not by accuracy in dt.\n")
    w("![lattice: timestep](accuracy/lattice_dt.png)\n")
    return doc


def loading(runs):
    """What the loading rate and the damping do to the modulus."""
    lat_load = runs["lat_load"]
    l6 = runs["lat_ny"][lattice.ROWS.index(6)]
    doc = []
    w = doc.append
    w("**Loading and settling** (6 rows, dt = 0.3 x entry 6): what the rate of loading and "
      "the damping do to the measured modulus, and the stress overshoot at the end of the "
      "pull against the settled stress.\n")
    w("| gamma (N s/m^2) | tload (s) | thold (s) | modulus (grip) against E | stress at the end "
      "of the pull / stress at the end of the hold - 1 |")
    w("| --- | --- | --- | --- | --- |")
    for r in lat_load:
        w(f"| {r['gamma']:g} | {r['tload']:g} | {r['thold']:g} | {pct(r['e_grip'], 4)} | "
          f"{pct(r['overshoot'], 3)} |")
    w("")
    w("gamma = 20 with a hold of 0.0194 s is the example's damping and hold (6000 steps of "
      f"its dt): there the strip has not settled ({1 + lat_load[0]['e_grip']:.5f} x E, "
      f"{1 + lat_load[1]['e_grip']:.5f} after 0.08 s, against the settled "
      f"{1 + l6['e_grip']:.5f} at gamma = {LAT['gamma']:g}). The example's own printed ratio "
      "(0.9969 in examples/tension/README.md, with its own relaxation and dashpots) is such "
      "an unsettled value. Settled, the modulus does not depend on the loading rate (tload "
      "0.0025 and 0.04 s above); the overshoot at the end of the pull does.\n")
    return doc
