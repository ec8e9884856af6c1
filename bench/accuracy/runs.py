"""The runs behind the page: the sweeps of sections 1 to 4, those of sections 5, 6 and 6b,
and the problems at the recommended timestep (the summary and --check)."""
import datetime

from . import beam, brazil, collision, crack, lattice, oscillator, pulloff
from .beam import BEAM
from .brazil import BZ
from .common import LAT_FRAC, REC_FRACTION, REC_PULLOFF


def recommended(opts, tmp, probe_col=None, probe_osc=None):
    """The three problems at the recommended timestep: dt = REC_FRACTION x entry 6 as LAMMPS
    reports it (the collision: its smallest value, at the largest overlap, from a probe run),
    and REC_PULLOFF (even: the peak sampled) and REC_PULLOFF + 1 (odd: the peak halfway
    between samples, the worst case) steps per T/kn."""
    ccf, ocf = collision.closed_form(), oscillator.closed_form()
    probe_col = probe_col or collision.run(40, opts, tmp)
    probe_osc = probe_osc or oscillator.run(40, opts, tmp)
    c = collision.run(ccf["tc"] / (REC_FRACTION * probe_col["dt_stable"]), opts, tmp)
    o = oscillator.run(ocf["P"] / (REC_FRACTION * probe_osc["dt_stable"]), opts, tmp)
    p = [pulloff.run(n, opts, tmp) for n in (REC_PULLOFF, REC_PULLOFF + 1)]
    lat = lattice.run(6, REC_FRACTION, opts, tmp)
    return dict(col=c, osc=o, po=p, lat=lat, e6_col=probe_col["dt_stable"],
                e6_osc=probe_osc["dt_stable"])


def closed_form_runs(opts, tmp):
    """Sections 1 to 4: each problem with a closed form over its sweeps."""
    col = [collision.run(p, opts, tmp) for p in collision.SWEEP]
    osc = [oscillator.run(p, opts, tmp) for p in oscillator.SWEEP]
    pof = [pulloff.run(p, opts, tmp) for p in pulloff.SWEEP]
    pspeed = [pulloff.run(7, opts, tmp, u=u) for u in pulloff.SPEEDS]
    # the sweeps' runs at 40 steps are the probes of entry 6
    rec = recommended(opts, tmp, col[collision.SWEEP.index(40)],
                      osc[oscillator.SWEEP.index(40)])
    lat_dt = [lattice.run(6, f, opts, tmp) for f in lattice.FRACS]
    lat_ny = [lattice.run(n, LAT_FRAC, opts, tmp) for n in lattice.ROWS]
    lat_dt0 = [lattice.run(6, f, opts, tmp, gamma=0, thold=1e-4) for f in lattice.HALVINGS]
    lat_load = [lattice.run(6, LAT_FRAC, opts, tmp, gamma=g, tload=tl, thold=th)
                for g, tl, th in lattice.LOADINGS]
    return dict(col=col, osc=osc, pof=pof, pspeed=pspeed, rec=rec, lat_dt=lat_dt,
                lat_ny=lat_ny, lat_dt0=lat_dt0, lat_load=lat_load)


def later_runs(opts, tmp, which):
    """The runs of sections 5 (beam), 6 (brazil) and 6b (crack), those in which, with the
    seconds each took (elapsed_beam, ...)."""
    data = {}
    t0 = datetime.datetime.now()
    if "beam" in which:
        data["beam_ny"] = [beam.run(n, BEAM["frac"], opts, tmp) for n in beam.ROWS]
        data["beam_dt"] = [data["beam_ny"][beam.ROWS.index(6)] if f == BEAM["frac"] else
                           beam.run(6, f, opts, tmp) for f in beam.FRACS]
        data["elapsed_beam"] = (datetime.datetime.now() - t0).total_seconds()
        t0 = datetime.datetime.now()
    if "brazil" in which:
        base = brazil.run(opts, tmp)
        data["bz_dt"] = [base if f == BZ["dtfrac"] else brazil.run(opts, tmp, dtfrac=f)
                         for f in brazil.DTFRACS]
        data["bz_tr"] = [base if t == BZ["transits"] else brazil.run(opts, tmp, transits=t)
                         for t in brazil.TRANSITS]
        data["bz_D"] = [base if D == BZ["D"] else brazil.run(opts, tmp, D=D)
                        for D in brazil.DIAMETERS]
        data["bz_seeds"] = [brazil.run(opts, tmp, D=D, seed=sd)
                            for D in brazil.DIAMETERS[:3] for sd in brazil.SEEDS]
        data["elapsed_brazil"] = (datetime.datetime.now() - t0).total_seconds()
        t0 = datetime.datetime.now()
    if "crack" in which:
        data["crack_ny"] = [crack.run(n, opts, tmp) for n in crack.ROWS]
        # the span (ks -+ 1) and the loading rate (periods 14) at 10 rows, and the deck's own
        # supports (friction, rolling moments) at the three spans
        k0 = crack.geometry(crack.BASE)["ks"]
        data["crack_ks"] = [crack.run(crack.BASE, opts, tmp, ks=k) for k in (k0 - 1, k0 + 1)]
        data["crack_rate"] = [crack.run(crack.BASE, opts, tmp, periods=14)]
        data["crack_rough"] = [crack.run(crack.BASE, opts, tmp, ks=k, smooth=False)
                               for k in (k0 - 1, k0, k0 + 1)]
        data["elapsed_crack"] = (datetime.datetime.now() - t0).total_seconds()
    return data
