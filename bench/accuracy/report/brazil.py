"""Section 6 of the page, the Brazilian strength against its Richardson extrapolations in
dt, the jaw speed and D/d, its figure and its row of the summary."""
import math
import os

from .. import brazil
from ..brazil import BZ
from ..common import FIGS
from ..lattice import LAT
from ..numerics import cost_to_reach, no_order, richardson
from .plot import plot
from .shared import pct, reach_prefix


def sequences():
    """(name, key, variable, h of a row, h's heading, the three finest values of the
    variable): each sequence varies one variable from the deck's defaults."""
    return (("timestep", "bz_dt", "dtfrac", lambda r: r["dt"], "dt (s)",
             brazil.DTFRACS[1:2] + brazil.DTFRACS[3:]),
            ("jaw speed", "bz_tr", "transits", lambda r: r["speed"], "jaw speed (m/s)",
             brazil.TRANSITS[1:]),
            ("resolution", "bz_D", "D", lambda r: LAT["d"] / r["D"], "d / D",
             brazil.DIAMETERS[1:]))


def section(data):
    """The lines of section 6, its summary row and the fits (by sequence key, and bz_seeds
    for the means over the packings), which the figure reads."""
    for key in ("bz_dt", "bz_tr", "bz_D"):   # the base run is in all three: one copy each
        data[key] = [dict(r) for r in data[key]]
    out = intro()
    fits = {}
    for seq in sequences():
        lines, fits[seq[1]] = sequence(data, seq)
        out += lines
    if data.get("bz_seeds"):
        lines, fits["bz_seeds"] = packings(data)
        out += lines
    out.append("![Brazilian strength](accuracy/brazil.png)\n")
    out += timestep_and_speed(data, fits["bz_tr"]) + resolution(fits)
    return out, summary_row(data, fits), fits


def intro():
    out = []
    w = out.append
    w("## 6. A failure observable: the Brazilian strength, Richardson-extrapolated\n")
    w("`examples/brazilian/in.quasistatic` (README, section \"Quasi-static test: a material "
      "constant\"): 10 mm bonded sandstone discs (sizes d +- 1 um from seed "
      f"{BZ['seed']}), rows along the loaded diameter, curved jaws closing in `transits` wave "
      "transit times D / c to the expected peak, dt = `dtfrac` x entry 6 with the jaws in "
      "place; the observable is the indirect tensile strength 2 P / (pi D) at the peak load "
      "P (the largest of the loads averaged over `sample` steps whose kinetic energy is "
      "below 1% of the strain energy). Its defaults (dtfrac 0.5, transits 200, sample 50) "
      f"at D = {BZ['D']:g} m are the base point of three sequences, each varying one of: the "
      "timestep (dtfrac), the jaw speed (transits; the speed is proportional to "
      "1/transits) and the resolution (D / d at fixed d: D = "
      f"{', '.join(f'{D:g}' for D in brazil.DIAMETERS)} m). `sample` scales with 1/dtfrac, with "
      "transits and with D, so that a sample is always the same stretch of the loading (the "
      "same closing 2 travel / D); nothing else differs from the deck's defaults. There is "
      "no closed form; the reference of each sequence is its Richardson extrapolation "
      "through its three finest points, q(h) = q_inf + C h^p, h the varied quantity (dt, "
      "jaw speed, d / D), with p solved from the differences (the sequences' ratios of h are "
      "2, 2 and 4/3, 5/4), or, where the three admit no positive order, the finest point. "
      "The relaxation (6000 steps at 0.3 x entry 6 of the packing) is "
      "the same in every run and is included in the Loop time.\n")
    return out


def sequence(data, seq):
    """One sequence against its reference: (lines, its fit: order p, limit q_inf, the costs
    of 1% and 0.1% from cost_to_reach, spread (of the strength, against the reference) and
    reach (a function: such a cost as text))."""
    name, key, var, hfun, hname, finest = seq
    out = []
    w = out.append
    rows = data[key]
    fin = [r for r in rows if any(abs(r[var] - x) < 1e-9 * x for x in finest)]
    fin.sort(key=lambda r: -hfun(r))
    p, q_inf = richardson([hfun(r) for r in fin], [r["sigma"] for r in fin])
    ref = q_inf if q_inf else fin[-1]["sigma"]
    for r in rows:
        r["e_ref"] = r["sigma"] / ref - 1
    w(f"**{name.capitalize()}**" + (f" (D = {BZ['D']:g} m, transits 200)" if key == "bz_dt"
                                    else f" (D = {BZ['D']:g} m, dtfrac 0.5)" if key == "bz_tr"
                                    else " (dtfrac 0.5, transits 200)") + ":\n")
    w(f"| {var} | {hname} | sample | discs | steps | Loop time (s) | peak P (N/m) | "
      "2P/(pi D) (Pa) | against the reference | transit times to the peak | "
      "E_kin/E_strain at the peak | at 0.4-0.6 of it | dt / entry 6 at the peak | centre "
      "crack 2P/(pi D) (Pa) |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
      "--- |")
    for r in rows:
        w(f"| {r[var]:g} | {hfun(r):.4g} | {r['sample']} | {r['n']} | {r['steps']} | "
          f"{r['loop']:.2f} | {r['P']:.8g} | {r['sigma']:.8g} | {pct(r['e_ref'], 3)} | "
          f"{r['tr']:.4g} | {r['ratio']:.3e} | {r['rhalf']:.3e} | {r['dtpk']:.3f} | "
          f"{r['sigc']:.8g} |")
    w("")
    # refinement: larger is finer
    refn = [1.0 / hfun(r) for r in rows]
    c1, c2 = (cost_to_reach(refn, [r["loop"] for r in rows], [r["e_ref"] for r in rows],
                            t) for t in (1e-2, 1e-3))
    # the refinement (1/dt, 1/speed or D/d) as the varied quantity
    refinement_text = {"bz_dt": lambda v: f"dt = {1 / v:.3g} s",
                       "bz_tr": lambda v: f"jaw speed {1 / v:.3g} m/s",
                       "bz_D": lambda v: f"D/d = {v:.3g}"}[key]

    # without a reference (no order) a cost means something only where every point
    # lies within 0.1% of the finest
    undetermined = not p and max(abs(r["e_ref"]) for r in rows) >= 1e-3

    def reach(c):
        if undetermined:
            return "undetermined (no converging sequence)"
        if c is None:
            return "not reached"
        return reach_prefix(c[0]) + f"{refinement_text(c[1])}, {c[2]:.3g} s"
    if p:
        w(f"Richardson through {', '.join(f'{x:g}' for x in finest)}: order p = {p:.3f}, "
          f"2P/(pi D) -> {q_inf:.8g} Pa; the finest point is {pct(fin[-1]['e_ref'], 3)} "
          f"from it; cost of 1%: {reach(c1)}; of 0.1%: {reach(c2)}.\n")
    else:
        w(f"Richardson through {', '.join(f'{x:g}' for x in finest)}: "
          f"{no_order([r['sigma'] for r in fin])}: no order; the errors above are against "
          f"the finest point; cost of 1%: {reach(c1)}; of 0.1%: {reach(c2)}.\n")
    spread = (max(r["sigma"] for r in rows) - min(r["sigma"] for r in rows)) / ref
    return out, dict(p=p, q_inf=q_inf, cost_1pct=c1, cost_01pct=c2, spread=spread,
                     reach=reach)


def packings(data):
    """The resolution over three packings (seeds) at each of the three smaller D: (lines, the
    fit of their means: order p, limit q_inf, standard deviation sd and mean by D, the costs
    of 1% and 0.1% as text, the figure's series)."""
    out = []
    w = out.append
    by = {}
    for r in [r for r in data["bz_D"] if r["D"] in brazil.DIAMETERS[:3]] + data["bz_seeds"]:
        by.setdefault(r["D"], []).append(r)
    Ds = sorted(by)
    mean = {D: sum(r["sigma"] for r in by[D]) / len(by[D]) for D in Ds}
    sd = {D: math.sqrt(sum((r["sigma"] - mean[D]) ** 2 for r in by[D]) / (len(by[D]) - 1))
          for D in Ds}
    cost = {D: sum(r["loop"] for r in by[D]) for D in Ds}
    p, q_inf = richardson([LAT["d"] / D for D in Ds], [mean[D] for D in Ds])
    ref = q_inf if q_inf else mean[Ds[-1]]
    seeds = sorted({r["seed"] for D in Ds for r in by[D]})
    w(f"**Resolution over packings**: seeds {', '.join(map(str, seeds))} at D = "
      f"{', '.join(f'{D:g}' for D in Ds)} m (dtfrac 0.5, transits 200); the mean over the "
      "seeds against its Richardson extrapolation in d / D.\n")
    w("| D (m) | D/d | " + " | ".join(f"seed {x}: 2P/(pi D) (Pa)" for x in seeds) +
      " | mean (Pa) | standard deviation | mean against the reference | Loop time, all "
      "seeds (s) |")
    w("| --- | --- | " + " | ".join("---" for _ in seeds) + " | --- | --- | --- | --- |")
    for D in Ds:
        vals = {r["seed"]: r["sigma"] for r in by[D]}
        w(f"| {D:g} | {D / LAT['d']:.0f} | " + " | ".join(f"{vals[x]:.8g}" for x in seeds) +
          f" | {mean[D]:.8g} | {sd[D] / mean[D] * 100:.3g}% | {pct(mean[D] / ref - 1, 3)} | "
          f"{cost[D]:.1f} |")
    w("")
    errs = [mean[D] / ref - 1 for D in Ds]
    c1, c2 = (cost_to_reach([D / LAT["d"] for D in Ds], [cost[D] for D in Ds], errs, t)
              for t in (1e-2, 1e-3))
    reach = lambda c: "undetermined (no converging sequence)" if not p else \
        "not reached" if c is None else \
        reach_prefix(c[0]) + f"D/d = {c[1]:.3g}, {c[2]:.3g} s"
    if p:
        w(f"Richardson through the means: order p = {p:.3f}, 2P/(pi D) -> {q_inf:.8g} Pa. "
          f"1% reached at {reach(c1)}; 0.1% at {reach(c2)} (the cost of all seeds at that D).\n")
    else:
        w(f"Richardson through the means: {no_order([mean[D] for D in Ds])}: no "
          "order; the errors above are against the finest mean; cost of 1%: "
          f"{reach(c1)}; of 0.1%: {reach(c2)}.\n")
    return out, dict(p=p, q_inf=q_inf, sd=sd, mean=mean, reach_1pct=reach(c1),
                     reach_01pct=reach(c2),
                     series=([D / BZ["D"] for D in Ds], [cost[D] for D in Ds], errs))


def timestep_and_speed(data, speed_fit):
    """What the timestep and the jaw speed do (speed_fit: the jaw speed sequence's)."""
    out = []
    w = out.append
    p_tr, q_tr = speed_fit["p"], speed_fit["q_inf"]
    cost_01pct = speed_fit["reach"](speed_fit["cost_01pct"])
    base = data["bz_dt"][brazil.DTFRACS.index(BZ["dtfrac"])]
    dts = data["bz_dt"]
    dmax = (max(r["sigma"] for r in dts) - min(r["sigma"] for r in dts)) / base["sigma"]
    tr = data["bz_tr"]
    e200 = tr[brazil.TRANSITS.index(200)]["e_ref"]
    w(f"**The timestep** has no measurable share: over dtfrac {min(brazil.DTFRACS):g} to "
      f"{max(brazil.DTFRACS):g} ({min(r['dtpk'] for r in dts):.3f} to "
      f"{max(r['dtpk'] for r in dts):.3f} of the estimate at the peak) the strength moves "
      f"by {dmax:.1e} of it, not monotonically, so that no order can be fitted. With "
      "`sample` fixed at the deck's 50 steps instead, halving dt moved it by 6.6e-4 "
      "(README: 12887.244 and 12895.777 N/m): there the samples of the peak moved with "
      "dt, not the integration. "
      "Recommended: the deck's 0.5 x entry 6.\n")
    w(f"**The jaw speed** is the largest controllable error: order {p_tr:.2f} in the speed "
      f"through transits 200, 400 and 800 (Richardson), the deck's 200 transit times "
      f"{pct(e200, 3)} from the extrapolated quasi-static strength {q_tr:.8g} Pa, 0.1% "
      f"reached at {cost_01pct} (one triple: the order is that of these three "
      f"points); twice as fast ({brazil.TRANSITS[0]} transits) {pct(tr[0]['e_ref'], 3)}" +
      (", outside the asymptotic range (there faster jaws raise the strength; from 200 "
       "transits on it rises as the jaws slow)" if tr[0]["sigma"] > tr[1]["sigma"] <
       tr[2]["sigma"] else "") + ".\n" if p_tr else
      "**The jaw speed**: the differences change sign, no order.\n")
    return out


def seed_scatter(seeds_fit):
    """The largest standard deviation over the seeds at one D, relative to the mean."""
    if not seeds_fit:
        return float("nan")
    sd, mean = seeds_fit["sd"], seeds_fit["mean"]
    return max(sd[D] / mean[D] for D in sd)


def resolution(fits):
    """Why the resolution sequence does not converge at these sizes (with the packings)."""
    s_D = fits["bz_D"]["spread"]
    out = []
    w = out.append
    seeds_fit = fits.get("bz_seeds")
    if seeds_fit:
        p_s, q_s, mean = seeds_fit["p"], seeds_fit["q_inf"], seeds_fit["mean"]
        sdm = seed_scatter(seeds_fit)
        w(f"**The resolution** is not a converging sequence at this size: for one seed the "
          f"strength moves by {s_D:.2e} of its reference over D/d = 20 to 50, not "
          "monotonically, because each D cuts another specimen from the lattice with other "
          f"disc sizes at its sites; over seeds the standard deviation at one D is up to "
          f"{sdm * 100:.3g}% of the mean (1.99% at D = 0.5 m over 5 seeds, README). "
          + (f"The seed means give an order {p_s:.2f} and a limit {q_s:.8g} Pa, but with "
             f"three seeds each mean is uncertain by {sdm / math.sqrt(3) * 100:.2g}% (the "
             "standard deviation over sqrt(3)), larger than or comparable to the "
             "differences the extrapolation uses: the limit is not better than that."
             if p_s else
             "The seed means fall with D ("
             + ", ".join(f"{mean[D]:.6g}" for D in sorted(mean)) + " Pa) with differences "
             "that do not shrink, and their standard errors (the standard deviation over "
             f"sqrt(3), up to {sdm / math.sqrt(3) * 100:.2g}%) are comparable to those "
             "differences" + ("; at D = 0.5 m the mean over 5 seeds, 40005.7 Pa (README), "
                              "lies above the mean at 0.4 m" if mean[max(mean)] < 40005.7
                              else "") +
             ": the sequence is not in an asymptotic range, and no reference can be "
             "extrapolated from it.") +
          " A strength to 1% needs the mean over packings, at a size where their scatter "
          "falls below it; the timestep and the jaw speed vary on one packing.\n")
    return out


def figure(data, fits):
    seq = [("dt", "bz_dt", "dtfrac", lambda r: BZ["dtfrac"] / r["dtfrac"]),
           ("jaw speed", "bz_tr", "transits", lambda r: r["transits"] / BZ["transits"]),
           ("resolution D/d, seed 1", "bz_D", "D", lambda r: r["D"] / BZ["D"])]
    plot(os.path.join(FIGS, "brazil.png"), "Brazilian strength against its Richardson "
         "extrapolations",
         [(name + (" (Richardson reference)" if fits[k]["p"] else " (against the finest)"),
           [f(r) for r in data[k]], [r["loop"] for r in data[k]],
           [r["e_ref"] for r in data[k]]) for name, k, _, f in seq] +
         ([("resolution D/d, mean of 3 seeds, Loop time of all 3 " +
            ("(Richardson reference)" if fits["bz_seeds"]["p"] else "(against the finest)"),) +
           fits["bz_seeds"]["series"]]
          if fits.get("bz_seeds") else []),
         "refinement against the default (dt, jaw speed: 1/x; D: x)", [])


def summary_row(data, fits):
    fit_dt, fit_tr, fit_D = fits["bz_dt"], fits["bz_tr"], fits["bz_D"]
    p_dt, p_tr = fit_dt["p"], fit_tr["p"]
    cost = lambda fit, level: fit["reach"](fit[level])
    base = data["bz_dt"][brazil.DTFRACS.index(BZ["dtfrac"])]
    seeds_fit = fits.get("bz_seeds")
    sdm_all = seed_scatter(seeds_fit)
    fmt_order = lambda p: f"{p:.2f}" if p else "none"
    D1, D2 = cost(fit_D, "cost_1pct") + " (seed 1)", cost(fit_D, "cost_01pct") + " (seed 1)"
    dD = f"d/D {fmt_order(fit_D['p'])} (seed 1)"
    if seeds_fit:
        D1 = seeds_fit["reach_1pct"] + " (mean of 3 seeds)"
        D2 = seeds_fit["reach_01pct"] + " (mean of 3 seeds)"
        dD += f", {fmt_order(seeds_fit['p'])} (mean of 3 seeds)"
    reference = lambda p: "the extrapolation" if p else "the finest point"
    e_dt = data["bz_dt"][brazil.DTFRACS.index(BZ["dtfrac"])]["e_ref"]
    e_tr = data["bz_tr"][brazil.TRANSITS.index(BZ["transits"])]["e_ref"]
    return (
        f"| Brazilian strength 2P/(pi D) (in.quasistatic, D = {BZ['D']:g} m) | Richardson: "
        f"dt {fmt_order(p_dt)}, jaw speed {fmt_order(p_tr)}, {dD} | "
        f"{cost(fit_dt, 'cost_1pct')}; {cost(fit_tr, 'cost_1pct')}; {D1} | "
        f"{cost(fit_dt, 'cost_01pct')}; {cost(fit_tr, 'cost_01pct')}; {D2} | the deck's 0.5 x "
        f"entry 6 and 200 transits | {base['sigma']:.8g} Pa: {pct(e_dt, 3)} from "
        f"{reference(p_dt)} in dt, {pct(e_tr, 3)} from {reference(p_tr)} in the jaw speed; "
        "in D/d no reference "
        f"(the seed scatter: {sdm_all * 100:.3g}% at one D), {base['loop']:.3g} s |")
