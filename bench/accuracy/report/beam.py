"""Section 5 of the page, the elastic beam against the beam theories and its own limit in
1/ny, its figures and its row of the summary."""
import os

from .. import beam
from ..beam import BEAM
from ..common import FIGS, REC_FRACTION
from ..numerics import cost_to_reach, fit_order, local_orders_of, richardson
from .plot import plot
from .shared import fmt_reach, pct


def analyse(data):
    """The numbers the section, its figures and the summary share. Adds to the rows their
    errors against the extrapolated limit (e_inf) and against the finest dt (e_stat, e_q)."""
    rows, rdt = data["beam_ny"], data["beam_dt"]
    # the continuum limit is not a beam theory: Richardson in 1/ny of w / w_T, per triple
    qs = [r["defl"] / r["cf"]["dT"] for r in rows]
    ps = [richardson([1.0 / rows[i + k]["ny"] for k in range(3)], qs[i:i + 3])
          for i in range(len(rows) - 2)]
    p_fin, q_inf = ps[-1]
    for r, q in zip(rows, qs):
        r["e_inf"] = q / q_inf - 1 if q_inf else float("nan")
    ny = [r["ny"] for r in rows]
    lt = [r["loop"] for r in rows]
    o_T = fit_order([1.0 / n for n in ny], [r["e_T"] for r in rows])
    o_inf = fit_order([1.0 / n for n in ny], [r["e_inf"] for r in rows])
    res = {key: tuple(cost_to_reach(ny, lt, [r[key] for r in rows], t) for t in (1e-2, 1e-3))
           for key in ("e_EB", "e_T", "e_inf")}
    ny01 = t01 = None
    if p_fin and abs(rows[-1]["e_inf"]) > 1e-3:     # where 0.1% of the limit lies, by C ny^-p
        ny01 = rows[-1]["ny"] * (abs(rows[-1]["e_inf"]) / 1e-3) ** (1 / p_fin)
        t01 = rows[-1]["loop"] * (ny01 / rows[-1]["ny"]) ** 3
    fine = min(rdt, key=lambda r: r["dt"])
    for r in rdt:
        r["e_stat"] = r["defl"] / fine["defl"] - 1
        r["e_q"] = r["dq"] / fine["dq"] - 1
    lo_s = local_orders_of(rdt, "defl", beam.HALVINGS)
    lo_q = local_orders_of(rdt, "dq", beam.HALVINGS)
    return dict(ps=ps, p_fin=p_fin, q_inf=q_inf, o_T=o_T, o_inf=o_inf, res=res, ny01=ny01,
                t01=t01, fine=fine, lo_s=lo_s, lo_q=lo_q)


def section(data):
    """The lines of section 5 and its summary row."""
    a = analyse(data)
    lines = intro(data) + resolution(data, a) + resolution_cost(data, a) + timestep(data, a)
    return lines, summary_row(data, a)


def intro(data):
    """The beam, the deck and the closed forms of Euler-Bernoulli and Timoshenko."""
    rows, rdt = data["beam_ny"], data["beam_dt"]
    c6 = beam.closed_form(6)
    out = []
    w = out.append
    w("## 5. Elastic beam: midspan deflection against Euler-Bernoulli and Timoshenko\n")
    w("The beam of `examples/beam/in.elastic` (a simply supported strip of the 10 mm bonded "
      "discs of section 4 under a small load at midspan), in `bench/accuracy/beam.lmp`, at ny "
      "rows of nx = 100 ny / 6 discs with the supports under the bottom-row discs at "
      "x = +-(ks - 1/2) a, ks = round(0.43 x 100 ny / 6) (the example's aspect ratio; ny = 6, "
      "nx = 100, ks = 43 is the example). Made for a sweep in dt and size, as the strip of "
      "section 4: normal springs only and no dashpots (`tangential no damping no`), the exact "
      "relaxed start (the positions scaled to the force-free overlap), the supports two "
      "bottom-row discs held in y (rollers, free in x, without a contact of their own), the "
      f"load P = {BEAM['P']:g} N/m on the top disc at midspan from the start, and fix viscous "
      "gamma = 2 m omega_1 (critical for the lowest bending mode, omega_1 = (pi/S)^2 "
      "sqrt(E I / mu), mu = ny m / a the mass per length) over a hold of "
      f"{BEAM['settle']:g} / omega_1 ({c6['thold']:.4f} s at 6 rows); dt = thold / (4 "
      "ceil(thold / (4 f x entry 6))), so that every run samples the same times. The "
      "deflection is that of in.elastic: the midspan bottom discs against the supports. "
      f"P is a tenth of in.elastic's 50 N/m: at 50 N/m the bending stretches the bottom bonds' "
      "edges past T/kn and the regions shrink; here the summed width of all bonded regions "
      "(`compute pair/local` p4) is unchanged over every run (largest relative change "
      f"{max(abs(r['wchange']) for r in rows + rdt):.1e}) and no bond breaks: the beam is the "
      "linear lattice of section 4.\n")
    w("**The closed form.** With the lattice's E = 2 K / sqrt(3) = "
      f"{c6['E']:.6e} Pa and nu = 1/3 (section 4; G = E / (2 (1 + nu)) = 3 E / 8), the height "
      "that ny rows of spacing a carry, h = ny a sqrt(3)/2 (section 4's gauge modulus is E to "
      "0.004% with it), I = h^3 / 12 and the span S between the supports:\n")
    w("    Euler-Bernoulli:  w_EB = P S^3 / (48 E I)")
    w("    Timoshenko:       w_T  = w_EB + P S / (4 k G h),  k = 5/6:  w_T / w_EB = 1 + "
      "(E / (k G)) (h/S)^2 = 1 + 3.2 (h/S)^2\n")
    w(f"(at 6 rows S = {c6['S']:.6f} m, h = {c6['h']:.6f} m, S/h = {c6['S'] / c6['h']:.3f}, "
      f"w_EB = {c6['dEB']:.6e} m, shear share {pct(c6['shear'], 4)}; the shear share is the "
      "same at every ny to the rounding of ks, since the aspect ratio is fixed). Both are beam "
      "theories: the plane-stress solution of a point-loaded strip differs from Timoshenko "
      "by terms of order (h/S)^2 as well (the load's local field, the supports at the bottom "
      "fibre), so that neither is the continuum limit of this sweep. That limit is taken "
      "from the runs: a Richardson extrapolation in 1/ny of w / w_T, q(ny) = q_inf + "
      "C ny^-p, through the three finest resolutions (p solved from their differences).\n")
    return out


def resolution(data, a):
    rows = data["beam_ny"]
    c6 = beam.closed_form(6)
    ps, q_inf = a["ps"], a["q_inf"]
    out = []
    w = out.append
    w("**Resolution** (dt = " f"{BEAM['frac']:g} x entry 6; the static deflection does not "
      "depend on dt, see below). Settling: the deflection at 3/4 of the hold against its "
      "end.\n")
    w("| rows ny | discs nx | discs | steps | Loop time (s) | deflection (m) | w / w_EB | "
      "against w_EB | against w_T | against the extrapolated limit | settling |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        w(f"| {r['ny']} | {r['nx']} | {r['n']} | {r['steps']} | {r['loop']:.3f} | "
          f"{r['defl']:.9e} | {r['ratio']:.5f} | {pct(r['e_EB'], 4)} | {pct(r['e_T'], 4)} | "
          f"{pct(r['e_inf'], 3)} | {r['settle']:+.1e} |")
    w("")
    w("Richardson in 1/ny of w / w_T, per triple of successive resolutions (coarse to fine): "
      "orders " + ", ".join(f"{p:.3f}" if p else "none" for p, _ in ps) + "; limits " +
      ", ".join(f"{q:.6f}" if q else "none" for _, q in ps) + ". The finest triple gives "
      f"w / w_T -> {q_inf:.6f} (w / w_EB -> {q_inf * (1 + rows[-1]['cf']['shear']):.6f} at "
      f"{rows[-1]['ny']} rows' span), {pct(q_inf - 1, 3)} from Timoshenko.\n")
    w("| deflection against | observed order in 1/ny | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    for name, key, o in (("Euler-Bernoulli", "e_EB", None), ("Timoshenko", "e_T", a["o_T"]),
                         ("the extrapolated limit", "e_inf", a["o_inf"])):
        c1, c2 = a["res"][key]
        ot = f"{o:.2f} (least squares, all rows)" if o is not None else \
            f"none: tends to the shear share {pct(c6['shear'], 3)}"
        if key == "e_T":    # Timoshenko is not the limit: its error tends to the limit's offset
            ot = f"{o:.2f}: an apparent slope (least squares, all rows; the error tends to " \
                f"{pct(q_inf - 1, 3)}, not to 0)"
        fin = f" (finest: {pct(rows[-1][key], 3)} at {rows[-1]['ny']} rows)"
        w(f"| {name} | {ot} | {fmt_reach(c1, 'rows')}{'' if c1 else fin} | "
          f"{fmt_reach(c2, 'rows')}{'' if c2 else fin} |")
    w("")
    return out


def resolution_cost(data, a):
    """What the resolution costs, and why the beam never reaches Euler-Bernoulli."""
    rows = data["beam_ny"]
    c6 = beam.closed_form(6)
    r6 = rows[beam.ROWS.index(6)]
    q_inf, ny01, t01 = a["q_inf"], a["ny01"], a["t01"]
    out = []
    w = out.append
    w("(cost: Loop time of the whole deck, interpolated in ny as in section 4; it grows as "
      "ny^3, ny^2 discs for a hold proportional to the bending period, proportional to ny at "
      "a fixed aspect ratio.) At a fixed aspect ratio the beam never reaches Euler-Bernoulli: "
      "the deflection tends to the continuum's, which has the shear share of Timoshenko "
      f"({pct(c6['shear'], 3)}) and {'a little more' if q_inf > 1 else 'a little less'} "
      f"({pct(q_inf - 1, 3)} against Timoshenko by the extrapolation; the plane-stress "
      "corrections to the beam theory are of order (h/S)^2 = "
      f"{(c6['h'] / c6['S']) ** 2:.2e}). The discreteness error of a few rows is large and "
      "falls as about 1/ny^2: "
      f"{pct(rows[0]['e_T'], 3)} against Timoshenko at {rows[0]['ny']} rows, "
      f"{pct(r6['e_T'], 3)} at 6 (in.elastic's section), {pct(rows[-1]['e_T'], 3)} at "
      f"{rows[-1]['ny']}" + (
          f"; 0.1% of the limit would take about {ny01:.0f} rows by the finest triple's "
          f"C ny^-p, some {t01:.2g} s by the ny^3 cost" if ny01 else "") +
      ". examples/beam's 1.145 (README) is a different comparison: "
      "tangential springs as well, the modulus 2.7428e8 Pa that examples/tension measures "
      "with its grips (its own errors: section 4), and h = H + d; here, with the lattice's "
      f"closed-form E and h, the same 6-row beam gives w / w_EB = {r6['ratio']:.5f}.\n")
    w("![beam: resolution](accuracy/beam.png)\n")
    return out


def timestep(data, a):
    rdt = data["beam_dt"]
    r6 = data["beam_ny"][beam.ROWS.index(6)]
    fine, lo_s, lo_q = a["fine"], a["lo_s"], a["lo_q"]
    out = []
    w = out.append
    w(f"**Timestep** (6 rows, dt = f x entry 6, entry 6 = {r6['e6']:.6e} s; errors against "
      "the finest run): the deflection at the end of the hold (static) and at a quarter of "
      "it (t = 5 / omega_1, a dynamic state: the beam is still moving towards its rest, at "
      f"{pct(fine['dq'] / fine['defl'] - 1, 3)} of it). Local orders from the halvings "
      f"({', '.join(f'{f:g}' for f in beam.HALVINGS)} x entry 6), as in section 4.\n")
    w("| f = dt / entry 6 | dt (s) | steps | Loop time (s) | deflection (m) | against the "
      "finest dt | at a quarter of the hold, against the finest dt |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rdt:
        w(f"| {r['frac']:.4f} | {r['dt']:.4e} | {r['steps']} | {r['loop']:.3f} | "
          f"{r['defl']:.9e} | {r['e_stat']:+.2e} | {r['e_q']:+.3e} |")
    w("")
    w(f"Local orders, coarse to fine: static {fmt_local_orders(lo_s)}; at a quarter of the hold "
      f"{fmt_local_orders(lo_q)}. The static deflection moves by "
      f"{max(abs(r['e_stat']) for r in rdt):.1e} at most over the sweep, what is left of the "
      "transient (settling column above): the static state is a fixed point of velocity "
      "Verlet at any dt, and with the regions fixed the lattice is linear, so the timestep "
      "has no share in the error against the beam theories. In the dynamic state the "
      f"differences are at most {max(abs(r['e_q']) for r in rdt):.1e} of the deflection, "
      "first order (LAMMPS's fix viscous takes the half-step velocity). Recommended: any "
      f"stable dt for the static deflection (here {BEAM['frac']:g} x entry 6 for the sweep); "
      f"the recommended {REC_FRACTION:g} x entry 6 costs 5 times as much for the same "
      "number (CTest `accuracy_beam` checks it at 4 rows). The accuracy of a beam is set by "
      "its rows.\n")
    w("![beam: timestep](accuracy/beam_dt.png)\n")
    return out


def fmt_local_orders(v):
    return ", ".join(f"{x:.2f}" for x in v)


def summary_row(data, a):
    rows = data["beam_ny"]
    r6 = rows[beam.ROWS.index(6)]
    lo_q, o_inf, ny01 = a["lo_q"], a["o_inf"], a["ny01"]
    c1T, c2T = a["res"]["e_T"]
    c1i, c2i = a["res"]["e_inf"]
    row = (f"| elastic beam: midspan deflection | in dt none (static; at a quarter of the "
           f"hold local orders {fmt_local_orders(lo_q)}); in 1/ny {o_inf:.2f} (against the "
           "extrapolated limit) | "
           f"{fmt_reach(c1T, 'rows')} (w_T), {fmt_reach(c1i, 'rows')} (limit); w_EB not "
           f"reached ({pct(rows[-1]['e_EB'], 3)} at {rows[-1]['ny']} rows) | "
           f"{fmt_reach(c2T, 'rows')} (w_T), {fmt_reach(c2i, 'rows')} (limit; "
           f"{pct(rows[-1]['e_inf'], 3)} at {rows[-1]['ny']} rows"
           + (f", about {ny01:.0f} rows by extrapolation" if ny01 else "") + ") | any stable dt "
           f"({BEAM['frac']:g} x entry 6 here); rows decide | 6 rows: w / w_EB "
           f"{r6['ratio']:.4f}, against w_T {pct(r6['e_T'], 3)}, {r6['loop']:.3g} s |")
    return row


def figures(data):
    """After section(): the errors it adds to the rows."""
    br, bd = data["beam_ny"], data["beam_dt"]
    plot(os.path.join(FIGS, "beam.png"), "Elastic beam (normal springs only): resolution",
         [(name, [r["ny"] for r in br], [r["loop"] for r in br], [r[k] for r in br])
          for name, k in (("against Euler-Bernoulli", "e_EB"), ("against Timoshenko", "e_T"),
                          ("against the extrapolated limit", "e_inf"))],
         f"rows ny (nx = 100 ny / 6, dt = {BEAM['frac']:g} x entry 6)", [])
    plot(os.path.join(FIGS, "beam_dt.png"), "Elastic beam, 6 rows: timestep (against the "
         "finest run)",
         [(name, [r["per"] for r in bd], [r["loop"] for r in bd], [r[k] for r in bd])
          for name, k in (("static deflection", "e_stat"),
                          ("deflection at a quarter of the hold", "e_q"))],
         "entry 6 / dt", [])
