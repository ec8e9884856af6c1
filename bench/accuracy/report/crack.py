"""Section 6b of the page, the beam's first-crack strength against its Richardson limit in
d/h, its figure and its row of the summary."""
import os

from .. import crack
from ..common import FIGS
from ..numerics import cost_to_reach, fit_order, no_order, power_law_fit, richardson
from .plot import plot
from .shared import fmt_reach, pct


def fmt_or_none(v, f):
    """v formatted by f, or "none" (no order or limit)."""
    return "none" if v is None else f.format(v)


def fmt_extrapolation(x):
    """(rows, Loop time) from analyse's beyond, as text."""
    return f"about {x[0]:.0f} rows, {x[1]:.2g} s by extrapolation" if x else ""


def analyse(data):
    """The numbers the section, its figure and the summary share: the rows (copies, with their
    error against the reference), the Richardson triples, a least-squares cross-check of the
    limit, the costs of 1% and 0.1%."""
    rows = [dict(r) for r in data["crack_ny"]]
    for r in rows + data["crack_ks"] + data["crack_rate"] + data["crack_rough"]:
        r["S"] = (2 * r["ks"] - 1) * r["a"]      # the span of the run's own ks
    base = next(r for r in rows if r["ny"] == crack.BASE)
    hs = [r["d"] / r["h"] for r in rows]
    qs = [r["sigma"] for r in rows]
    trip = [richardson(hs[i:i + 3], qs[i:i + 3]) for i in range(len(rows) - 2)]
    p_fin, q_inf = trip[-1]
    ref = q_inf if q_inf else qs[-1]
    for r in rows:
        r["e_ref"] = r["sigma"] / ref - 1
    # a cross-check of the reference: q_inf + C (d/h)^p by least squares over the rows from 8
    # on (p on a grid, q_inf and C linear)
    p_ls, q_ls, _, rms_ls = power_law_fit([h for r, h in zip(rows, hs) if r["ny"] >= 8],
                                             [q for r, q in zip(rows, qs) if r["ny"] >= 8])
    ny = [r["ny"] for r in rows]
    lt = [r["loop"] for r in rows]
    c1, c2 = (cost_to_reach(ny, lt, [r["e_ref"] for r in rows], t) for t in (1e-2, 1e-3))
    o_ls = fit_order(hs, [r["e_ref"] for r in rows])

    def beyond(thr):
        """Rows and Loop time where |error| = thr by the finest triple's C (d/h)^p and the
        ny^3 cost (None without an order)."""
        if not p_fin or abs(rows[-1]["e_ref"]) <= thr:
            return None
        n = rows[-1]["ny"] * (abs(rows[-1]["e_ref"]) / thr) ** (1 / p_fin)
        return n, rows[-1]["loop"] * (n / rows[-1]["ny"]) ** 3
    x1, x2 = beyond(1e-2), beyond(1e-3)
    return dict(rows=rows, base=base, hs=hs, qs=qs, trip=trip, p_fin=p_fin, q_inf=q_inf,
                ref=ref, p_ls=p_ls, q_ls=q_ls, rms_ls=rms_ls, ny=ny, lt=lt, c1=c1, c2=c2,
                o_ls=o_ls, x1=x1, x2=x2)


def reach(a, c, x):
    """A cost in rows, or how far the finest run is (and the extrapolation's cost)."""
    rows = a["rows"]
    return fmt_reach(c, "rows") if c else \
        f"not reached (finest: {pct(rows[-1]['e_ref'], 3)} at {rows[-1]['ny']} rows)" + \
        (f"; {fmt_extrapolation(x)}" if x else "")


def section(data):
    """The lines of section 6b, its summary row and its figure's series."""
    a = analyse(data)
    lines = intro() + table(a) + limits(a) + checks(data, a) + meaning(data, a)
    series = [("first-crack strength, against the Richardson limit", a["ny"], a["lt"],
               [r["e_ref"] for r in a["rows"]])]
    return lines, summary_row(a), series


def intro():
    """The deterministic specimen: what is scaled with d, what is kept, the supports."""
    g0 = crack.geometry(crack.BASE)
    out = []
    w = out.append
    w("### 6b. The beam's first-crack strength against the resolution\n")
    w("Section 6's resolution sequence cuts another random packing at each D, and the seed "
      "scatter hides the trend. Here the specimen is deterministic: the quasi-static "
      "three-point bending test of `examples/beam/in.quasistatic` (README, section "
      "\"Quasi-static test: the first-crack load\") with equal discs (`-var spread 0`), at the "
      f"physical height h = {g0['h']:.7g} m and span S0 = {g0['S0']:.6g} m (S0/h = "
      f"{g0['S0'] / g0['h']:.4f}) of its 10-row beam, built from ny rows of discs of "
      "diameter d(ny) = h / ((ny - 1) (1 - 2e-4) sqrt(3)/2 + 1), so that refining changes only "
      "d/h. The material is the deck's (sandstone.plane's modulus form kn = E / (r_i + r_j): "
      "the lattice modulus does not depend on d), and so are the indenter (radius 0.03 m), "
      "its speed (travelcrack 2e-4 m in 7 lowest bending periods, from the beam theory: the "
      "same physical rate at every ny) and dt = 0.5 x entry 6. Scaled with d: the bonding "
      "overlap 2e-4 d (= T/kn: every bond is the 10-row bond scaled by d), nx = 10 ny, the "
      "background damping gamma ~ d^2 (the same per unit area), the load's running mean "
      "`window` ~ 1/d (the same time: dt ~ d). The supports sit under the bottom-row disc "
      "nearest to S0 (`-var ks`), within 1.1% of it; the observable is the flexural strength "
      "3PS/(2h^2) at the first crack (the load averaged over `window` steps up to the step "
      "the first bond breaks), which takes the span out to first order (what is left is "
      "measured below). New deck variables, all with defaults that leave the deck as it was: "
      "`start scaled` starts from the relaxed lattice exactly (every position scaled to the "
      "force-free overlap, equal discs only) instead of 7000 damped steps, `postcrack no` "
      "stops at the first crack, `ks` sets the span, `supports` the supports' material, "
      "`pairopts` adds pair_style keywords. The supports are frictionless rollers (`-var "
      "supports steel0`: steel with mu = 0, added to a copy of sandstone.plane) and no "
      "contact carries a rolling moment (`-var pairopts \"rolling no\"`; before the first "
      "crack every beam contact is a bond, so this concerns the supports and the indenter "
      "only): on the deck's own supports (mu = 0.3, rolling moments) the beam sticks and "
      "slips on them, the load rings by a few % all along the loading and the strength does "
      "not vary smoothly (below). The indenter keeps steel's friction (mu = 0.3): at midspan "
      "the symmetric solution does not slide, and it holds the beam in x (frictionless "
      "everywhere, nothing does: the beam slid off the indenter in a trial run). The "
      "reference is the Richardson extrapolation in d/h through the three finest "
      "resolutions, q(d/h) = q_inf + C (d/h)^p (p solved from the differences). Cost: the "
      "Loop time of one run (loading to the first crack; no relaxation), growing as ny^3 "
      "(ny^2 discs, dt ~ 1/ny).\n")
    return out


def table(a):
    rows, hs = a["rows"], a["hs"]
    out = []
    w = out.append
    w("| rows ny | discs nx | d (mm) | d/h | ks | S/S0 - 1 | discs | steps | Loop time (s) | "
      "first-crack load P (N/m) | 3PS/(2h^2) (Pa) | against the reference | E_kin/E_strain "
      "at the crack | at 0.4-0.6 of the load | bending periods to the crack | first broken "
      "bond |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
      "--- | --- |")
    for r, h in zip(rows, hs):
        w(f"| {r['ny']} | {r['nx']} | {r['d'] * 1e3:.4f} | {h:.5f} | {r['ks']} | "
          f"{pct(r['S'] / r['S0'] - 1, 2) if abs(r['S'] / r['S0'] - 1) > 1e-9 else 0} | "
          f"{r['n']} | {r['steps']} | {r['loop']:.2f} | "
          f"{r['P']:.8g} | {r['sigma']:.8g} | {pct(r['e_ref'], 3)} | {r['ratio']:.3e} | "
          f"{r['rhalf']:.3e} | {r['periods_to']:.4g} | "
          + ("bottom row, midspan" if r["bottom_mid"] else
             f"{r['broken']} at x {r['xc']:.3g} m, y {r['yc']:.3g} m") + " |")
    w("")
    return out


def limits(a):
    """The Richardson triples, the least-squares cross-check and the observed orders."""
    rows, qs, trip, p_fin, q_inf = a["rows"], a["qs"], a["trip"], a["p_fin"], a["q_inf"]
    p_ls, q_ls, rms_ls, ref = a["p_ls"], a["q_ls"], a["rms_ls"], a["ref"]
    c1, c2, x1, x2, o_ls = a["c1"], a["c2"], a["x1"], a["x2"], a["o_ls"]
    out = []
    w = out.append
    w("Richardson in d/h per triple of successive resolutions (coarse to fine, "
      + ", ".join(f"{rows[i]['ny']}-{rows[i + 2]['ny']}" for i in range(len(trip))) +
      " rows): orders " + ", ".join(fmt_or_none(p, "{:.3f}") for p, _ in trip) + "; limits " +
      ", ".join(fmt_or_none(q, "{:.6g}") for _, q in trip) + " Pa. " +
      (f"The finest triple ({rows[-3]['ny']}, {rows[-2]['ny']}, {rows[-1]['ny']} rows) gives "
       f"order p = {p_fin:.3f} and the reference 3PS/(2h^2) -> {q_inf:.8g} Pa; the finest run "
       f"is {pct(rows[-1]['e_ref'], 3)} from it." if p_fin else
       f"The finest triple admits no order ({no_order(qs[-3:])}): the errors are against the "
       "finest run.") + "\n")
    w(f"Least squares q_inf + C (d/h)^p over the rows from 8 on: p = {p_ls:.3f}, q_inf = "
      f"{q_ls:.6g} Pa ({pct(q_ls / ref - 1, 3)} from the reference), residuals rms "
      f"{rms_ls:.3g} Pa ({rms_ls / q_ls * 100:.2g}%): the sequence is smooth to about that, "
      "and the differences that the extrapolation uses are "
      + ", ".join(f"{abs(qs[i + 1] - qs[i]):.4g}" for i in range(len(qs) - 3, len(qs) - 1)) +
      f" Pa (the coarser triples' orders and limits, above, move with that scatter and with "
      "the terms of higher order). The two estimates of the limit differ by "
      f"{abs(q_ls / ref - 1) * 100:.2g}%: the limit is known to about that, not to the digits "
      "printed, and a cost of 0.1% against it is an estimate.\n")
    w("| observable | observed order in d/h | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    w(f"| first-crack strength 3PS/(2h^2), against the extrapolation | "
      f"{fmt_or_none(p_fin, '{:.2f}')} (Richardson, finest triple); {p_ls:.2f} "
      f"(least-squares power law, rows from 8 on); {o_ls:.2f} (slope of log|error| against "
      "log d/h, all rows) | "
      f"{reach(a, c1, x1)} | {reach(a, c2, x2)} |")
    w("")
    return out


def checks(data, a):
    """At the deck's own resolution: the span, the loading rate and the deck's supports."""
    rows, base = a["rows"], a["base"]
    out = []
    w = out.append
    # the span, the loading rate and the deck's own supports, at 10 rows
    ksr = sorted(data["crack_ks"] + [base], key=lambda r: r["ks"])
    dS = [r["S"] / base["S"] - 1 for r in ksr]
    ds = [r["sigma"] / base["sigma"] - 1 for r in ksr]
    slope = (ds[-1] - ds[0]) / (dS[-1] - dS[0])
    smis = max(abs(r["S"] / r["S0"] - 1) for r in rows)
    rate = data["crack_rate"][0]
    rough = sorted(data["crack_rough"], key=lambda r: r["ks"])
    w(f"**Checks at {crack.BASE} rows.** The span (ks = "
      + ", ".join(str(r["ks"]) for r in ksr) + ", S = "
      + ", ".join(f"{r['S']:.6g}" for r in ksr) + " m): 3PS/(2h^2) = "
      + ", ".join(f"{r['sigma']:.8g}" for r in ksr) + f" Pa, smooth, d ln(3PS/(2h^2)) / d ln S "
      f"= {slope:.3g}: the span mismatch of the sequence (at most {smis * 100:.2g}%) moves "
      f"the strength by at most {abs(slope) * smis:.1e}. The loading rate: twice as slow "
      f"(periods 14) {rate['sigma']:.8g} Pa, {pct(rate['sigma'] / base['sigma'] - 1, 3)} "
      f"(E_kin/E_strain at the crack {rate['ratio']:.3e}); the sequence runs at one physical "
      "rate, so this is a common offset of all its points, not a share of the resolution "
      "error. The deck's own supports (mu = 0.3, rolling moments), same three spans: "
      + ", ".join(f"{r['sigma']:.8g}" for r in rough) + " Pa, "
      + ("not monotonic in the span" if (rough[1]["sigma"] - rough[0]["sigma"]) *
         (rough[2]["sigma"] - rough[1]["sigma"]) < 0 else "monotonic in the span") +
      f" and {pct(rough[1]['sigma'] / base['sigma'] - 1, 3)} from the frictionless supports "
      "at the same span: the supports' friction holds the beam's ends back (an arch's "
      "thrust), and the load rings by a few % all along the loading (its load curve; with the "
      "frictionless supports it rises smoothly), so that the first crack comes at a load "
      "that depends on details; a sequence with them does not converge smoothly (an earlier "
      "trial at 4, 6, 8, 10, 12, 14 and 16 rows, not rerun by this script, 4 and 6 rows "
      "from the damped relaxation: 36981.142, 39850.626, 44438.146, 42177.424, 42581.58, "
      "42952.983, 43118.077 Pa; CTest accuracy_crack fails on them).\n")
    w("![beam first crack: resolution](accuracy/crack.png)\n")
    return out


def meaning(data, a):
    """Why the convergence is slow, and what the equal-disc limit is the limit of."""
    rows, base, p_fin, q_inf = a["rows"], a["base"], a["p_fin"], a["q_inf"]
    c1, x1 = a["c1"], a["x1"]
    rate = data["crack_rate"][0]
    out = []
    w = out.append
    w(f"**What it means.** With equal discs the first crack is a deterministic event: the "
      "bottom-row bond at midspan (every run above) breaks when the lattice's own bond "
      "strength is reached, and its flexural strength converges to the limit of this lattice "
      f"({fmt_or_none(q_inf, '{:.6g}')} Pa), "
      + (f"at order {p_fin:.2f} in d/h" if p_fin else "with no clear order") +
      f". The convergence is slow: {pct(rows[0]['e_ref'], 3)} at {rows[0]['ny']} rows, "
      f"{pct(base['e_ref'], 3)} at the deck's {crack.BASE}, {pct(rows[-1]['e_ref'], 3)} at "
      f"{rows[-1]['ny']}. The bottom row's bonds sit d/2 inside the fibre that 3PS/(2h^2) "
      "takes (an error of order d/h) and the lattice adds terms of higher order; the "
      "observed orders lie between 1 and 2. The loading rate is part of the limit: twice as "
      f"slow moves the strength by {pct(rate['sigma'] / base['sigma'] - 1, 3)} at "
      f"{crack.BASE} rows (above), so the quasi-static limit of this lattice lies a little "
      "below the reference. The seeded packings (the deck's default spread of 1 "
      "um; README, seed table: 19.3% scatter at 10 rows) scatter around a limit of their "
      "own: their first crack is a weakest-link event among bonds of random widths, and "
      "its mean and scatter, not one packing, are what converge with the resolution (on the "
      "deck's own supports the equal-disc beam of 10 rows lies above all five seeds, "
      "README); the equal-disc limit here is the strength of one lattice, the upper end of "
      "that scatter, not the mean of the packings. A strength to 1% by direct simulation needs "
      + (fmt_extrapolation(x1) if x1 else
         (fmt_reach(c1, "rows") if c1 else "more rows than the sequence")) +
      "; the extrapolation is the practical reference.\n")
    return out


def summary_row(a):
    rows, base, p_fin, q_inf = a["rows"], a["base"], a["p_fin"], a["q_inf"]
    c1, c2, x1, x2 = a["c1"], a["c2"], a["x1"], a["x2"]
    return (f"| beam first-crack strength 3PS/(2h^2) (in.quasistatic, equal discs, fixed h, "
           f"rollers) | in d/h {fmt_or_none(p_fin, '{:.2f}')} (Richardson, "
           f"{rows[-3]['ny']}/{rows[-2]['ny']}/{rows[-1]['ny']} rows; limit "
           f"{fmt_or_none(q_inf, '{:.6g}')} Pa) | {reach(a, c1, x1)} | {reach(a, c2, x2)} | the "
           "deck's 0.5 x "
           f"entry 6, periods 7 | {crack.BASE} rows: {base['sigma']:.8g} Pa, "
           f"{pct(base['e_ref'], 3)} from the limit, {base['loop']:.3g} s |")


def figure(series):
    plot(os.path.join(FIGS, "crack.png"), "Beam, equal discs: first-crack strength against "
         "the resolution (h fixed)", series, "rows ny (d/h ~ 1/ny)", [])
