"""Section 7 of the page (a pointer to the core's own quadrature study) and the summary with
the recommended timestep."""
import math

from . import collision as col_report
from . import lattice as lat_report
from . import oscillator as osc_report
from . import pulloff as po_report
from ..common import LAT_FRAC, REC_FRACTION, REC_PULLOFF
from .shared import costs, fmt_cost, frac, pct


def law_integration():
    doc = []
    w = doc.append
    w("## 7. The law's integration: exact against N-point quadrature\n")
    w("Core only, without LAMMPS: [quadrature.md](quadrature.md) (`bench/quadrature.py`, "
      "`build/quadrature_bench`) drives the kernel and the same law on N midpoint elements with "
      "their own state (as PFC's flat joint does; N = 2 to 4096) along a compressed, a partly "
      "broken and a sliding contact, and plots the error in F_n, F_s and M against ns per step. "
      "The kernel is exact to round-off in F_n and M at the cost of a few tens of elements; "
      "the elements converge at second order on a compressed contact and at first order on a "
      "breaking bond (a staircase).\n")
    return doc


def summary(runs, later_rows):
    """The summary table (later_rows: the rows of sections 5, 6 and 6b) and what the
    recommended timestep resolves."""
    rec, col, osc, pof, lat_dt = runs["rec"], runs["col"], runs["osc"], runs["pof"], \
        runs["lat_dt"]
    o_dur = col_report.orders(col)[0]
    o_osc, o_po = osc_report.period_order(osc), po_report.peak_order(pof)
    col_e6, osc_e6 = col_report.per_entry6(rec), osc_report.per_entry6(rec)
    o_gauge = lat_report.resolution_orders(runs["lat_ny"])[1]
    g1 = lat_report.resolution_costs(runs["lat_ny"], "e_grip")[0]
    h1, h2 = lat_report.resolution_costs(runs["lat_ny"], "e_gauge")
    doc = []
    w = doc.append
    rc, ro, rp = rec["col"], rec["osc"], rec["po"]
    w("## Summary and recommended timestep\n")
    w("Until now the docs recommended no timestep (examples/brazilian and "
      "examples/common/bonded_strip.lmp, shared by the beam and tension decks, use 0.3 x "
      "entry 6; examples/collapse and examples/repose a fixed 5e-6 s; "
      "examples/collision/in.threshold 1/400 of the contact duration). The recommendation "
      f"here: **dt = {REC_FRACTION:g} x entry 6** (for a collision, entry 6 at the largest "
      f"overlap: about t_c / {col_e6 / REC_FRACTION:.0f}), and under prescribed quasi-static "
      f"loading a displacement per step of at most **T/kn / {REC_PULLOFF}**. Measured there "
      "(`--check` and CTest test these runs):\n")
    w("| problem | observed order | 1% at | 0.1% at | recommended dt | error there |")
    w("| --- | --- | --- | --- | --- | --- |")
    cd1, cd2 = costs(col, "e_dur")
    co1, co2 = costs(osc, "e_P")
    cp1, cp2 = costs(pof, "e_F")
    w(f"| collision: contact duration | {o_dur:.2f} | {frac(cd1, col_e6)}, "
      f"{fmt_cost(cd1, 'steps per contact')} | {frac(cd2, col_e6)}, "
      f"{fmt_cost(cd2, 'steps per contact')} | {REC_FRACTION:g} x entry 6 = "
      f"{rc['per']:.1f} steps per contact, {rc['loop'] * 1e3:.3g} ms | duration "
      f"{pct(rc['e_dur'])}, peak overlap {pct(rc['e_peak'])}, rebound {pct(rc['e_reb'])} |")
    w(f"| bonded oscillator: period | {o_osc:.2f} | {frac(co1, osc_e6)}, "
      f"{fmt_cost(co1, 'steps per period')} | {frac(co2, osc_e6)}, "
      f"{fmt_cost(co2, 'steps per period')} | {REC_FRACTION:g} x entry 6 = "
      f"{ro['per']:.1f} steps per period, {ro['loop'] * 1e3:.3g} ms | {pct(ro['e_P'])} |")
    w(f"| pull-off: peak force | {o_po:.2f} | {fmt_cost(cp1, 'steps per D')} | "
      f"{fmt_cost(cp2, 'steps per D')} | T/kn / {REC_PULLOFF} per step | "
      f"{pct(rp[1]['e_F'])} at N = {rp[1]['per']} (odd, worst case), {rp[0]['e_F']:+.0e} at "
      f"N = {rp[0]['per']} |")
    rl = rec["lat"]
    w(f"| elastic strip: lattice modulus | in dt none (quasi-static; dynamic stress: local "
      f"orders {lat_report.fmt_orders(lat_dt, 'e_pull')}); in 1/ny {o_gauge:.2f} (gauge) | "
      f"{fmt_cost(h1, 'rows')} (gauge), "
      f"{fmt_cost(g1, 'rows')} (grips) | {fmt_cost(h2, 'rows')} (gauge) | "
      f"{REC_FRACTION:g} x entry 6 ({LAT_FRAC:g} as good), 6 rows: {rl['loop']:.3g} s | grip "
      f"modulus {pct(rl['e_grip'])}, gauge {pct(rl['e_gauge'])}, gauge / f_h "
      f"{pct(rl['e_corr'])} |")
    w(later_rows["beam"])
    w(later_rows["brazil"])
    w(later_rows["crack"])
    w("")
    e03 = -math.pi ** 2 / (6 * (osc_e6 / 0.3) ** 2)
    w(f"The collision and the bonded oscillator are second order in dt, as velocity Verlet "
      "should be; the pull-off's order 2 is that of sampling a smooth maximum (with "
      "prescribed positions nothing is integrated). At "
      f"{REC_FRACTION:g} x entry 6 the collision and the bonded oscillator are resolved to "
      "about 0.1-0.2%, at least 5 times below 1%; 0.1% needs about "
      f"{float(frac(cd2, col_e6).split()[0]):.2g} "
      f"(collision) and {float(frac(co2, osc_e6).split()[0]):.2g} (bond) x entry 6. The "
      f"examples' 0.3 x entry 6 gives {osc_e6 / 0.3:.1f} steps per period of an isolated bond: "
      f"a period error of {pct(e03, 2)} (Verlet's closed form above), more than 1%: a "
      "stability margin rather than an accuracy target. In a packing, entry 6 is a Gershgorin "
      "bound over each disc's contacts (docs/model.md), below 2/omega of any single "
      "contact, so the same fraction resolves each contact's own oscillation at least as well "
      "as here.\n")
    return doc
