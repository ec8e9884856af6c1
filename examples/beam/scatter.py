#!/usr/bin/python3
"""Quasi-static three-point bending (in.quasistatic): rank agreement and seed scatter.

Runs the deck for each seed on one rank and the first seed again on more ranks, checks that
the packings are the same, and prints a table of the first-crack load P, the flexural strength
3 P S / (2 h^2), the ratio of the kinetic to the strain energy at the first crack, and the wall
time of each run; then the mean and standard deviation over the seeds and the relative
difference between the rank counts.

  examples/beam/scatter.py [--seeds 1 2 3 4 5] [--ranks 4] [--slower 2] [--faster 20]
                           [--out DIR] [--var nx 100 ...] [--plot PNG]
  examples/beam/scatter.py --check --var nx 40 --var ny 8 --var travelcrack 5e-5 \\
      --seeds 1 --ranks 2 --faster 20                                     (the test's)

--check exits 1 unless the kinetic energy at every first crack is below 1% of the strain
energy, the packings agree, and the first-crack loads and strengths agree between the rank
counts within 5%, and (with --slower F) the first-crack load with the indenter F times
slower agrees within 5%; with --faster F it also runs the first seed with the indenter F times
faster and exits 1 unless that run breaks the 1% bound or moves the first-crack load by more
than 5% (the check can tell a dynamic loading from a quasi-static one).
--plot PNG draws the first seed's load and energy ratio against the indenter travel.
Without options it runs 5 seeds and one 4-rank run (about 17 minutes on 2 cores). Runs one
at a time, under nice; MPI runs oversubscribe (as root they need the OMPI_ALLOW_* variables,
which this script sets).
"""
import argparse
import os
import re
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(here), "common"))
from deck_runs import add_scatter_arguments, packing, rel, run_deck  # noqa: E402

deck = os.path.join(here, "in.quasistatic")

num = r"([-+0-9.eE]+)"
crack_re = re.compile(
    r"RESULT beam quasistatic: seed \S+, discs (\d+), span " + num + r" m, height " + num +
    r" m, first crack at load " + num + r" N/m \(mean over \d+ steps; that step " + num +
    r"\), flexural strength 3PS/\(2h\^2\) = " + num + r" Pa, at travel " + num + r" m \(" + num +
    r" bending periods\), kinetic energy " + num + r" J/m, strain energy " + num +
    r" J/m, ratio " + num + r" \(at 0.4 to 0.6 of the load " + num + r"\), timestep " + num +
    r" of the estimate, broken bonds " + num + r" at x " + num + r" m, lowest y " + num + r" m")
after_re = re.compile(r"RESULT beam quasistatic after: seed \S+, largest load " + num +
                      r" N/m \(3PS/\(2h\^2\) = " + num + r" Pa\) at travel " + num +
                      r" m, kinetic/strain energy there " + num)
setup_re = re.compile(r"QUASISTATIC beam setup: .* lowest bending period " + num +
                      r" s, indenter speed " + num + r" m/s, timestep " + num)


def run(seed, ranks, out, extra, mpiexec):
    status, log, wall = run_deck(deck, ranks, out, ["-var", "seed", str(seed)] + extra, mpiexec)
    c, a, s = crack_re.search(log), after_re.search(log), setup_re.search(log)
    if status != 0 or not (c and a and s):
        sys.exit("scatter.py: the run in %s failed (exit %d); see its log.lammps"
                 % (out, status))
    g = [float(x) for x in c.groups()]
    return dict(seed=seed, ranks=ranks, discs=int(g[0]), S=g[1], h=g[2], P=g[3], Pstep=g[4],
                sigma=g[5], travel=g[6], periods=g[7], ek=g[8], es=g[9], ratio=g[10],
                ratio_half=g[11], dtfrac=g[12], broken=g[13], x=g[14], y=g[15],
                Pall=float(a.group(1)), ratio_all=float(a.group(4)), T1=float(s.group(1)), speed=float(s.group(2)),
                dt=float(s.group(3)), wall=wall,
                packing=packing(out))


def plot(out, png):
    """The run's load and kinetic/strain energy ratio against the indenter travel."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [list(map(float, l.split())) for l in open(os.path.join(out, "quasistatic.curve.dat"))
            if not l.startswith("#")]
    travel = [r[1] * 1e6 for r in rows]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(travel, [r[3] for r in rows], "k-", label="load (running mean)")
    ax.set_xlabel("indenter travel (um)")
    ax.set_ylabel("load P (N/m)")
    first = [r for r in rows if r[6] > 0]
    if first:
        ax.axvline(first[0][1] * 1e6, color="b", ls="--", lw=0.8, label="first broken bond")
    ax.legend(loc="upper left")
    ax2 = ax.twinx()
    ax2.semilogy(travel, [r[4] / r[5] if r[5] > 0 else float("nan") for r in rows], "r-",
                 lw=0.8)
    ax2.axhline(0.01, color="r", ls=":")
    ax2.set_ylabel("kinetic / strain energy (dotted: 1%)", color="r")
    ax.set_title("quasi-static three-point bending")
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scatter_arguments(ap)
    ap.add_argument("--plot", metavar="PNG", help="draw the first run's curve")
    ap.add_argument("--faster", type=float, default=0,
                    help="also run the first seed with the indenter this many times faster")
    ap.add_argument("--slower", type=float, default=0,
                    help="also run the first seed with the indenter this many times slower")
    a = ap.parse_args()
    extra = [x for nv in a.var for x in ("-var", nv[0], nv[1])]
    rows = [run(s, 1, os.path.join(a.out, "seed%d_np1" % s), extra, a.mpiexec) for s in a.seeds]
    if a.ranks > 1:
        rows.append(run(a.seeds[0], a.ranks,
                        os.path.join(a.out, "seed%d_np%d" % (a.seeds[0], a.ranks)), extra,
                        a.mpiexec))
    given = [float(v) for n, v in a.var if n == "periods"]
    others = [x for nv in a.var if nv[0] != "periods" for x in ("-var", nv[0], nv[1])]
    periods = given[0] if given else 7    # the deck's default
    if a.faster > 0:
        fast = run(a.seeds[0], 1, os.path.join(a.out, "seed%d_faster" % a.seeds[0]),
                   others + ["-var", "periods", "%g" % (periods / a.faster)], a.mpiexec)
    if a.slower > 0:
        slow = run(a.seeds[0], 1, os.path.join(a.out, "seed%d_slower" % a.seeds[0]),
                   others + ["-var", "periods", "%g" % (periods * a.slower)], a.mpiexec)
    if a.plot:
        plot(os.path.join(a.out, "seed%d_np1" % a.seeds[0]), a.plot)
    r0 = rows[0]
    print("Quasi-static three-point bending: %d discs, span S = %g m, height h = %g m, lowest "
          "bending period %.6g s, indenter speed %.6g m/s, timestep %.6g s"
          % (r0["discs"], r0["S"], r0["h"], r0["T1"], r0["speed"], r0["dt"]))
    print("| seed | ranks | first-crack P (N/m) | 3PS/(2h^2) (Pa) | travel (um) | bending "
          "periods | E_kin/E_strain at crack | at 0.4-0.6 of P | broken bond at x (m), y (m) "
          "| largest load after (N/m) | E_kin/E_strain there | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    table = rows + ([dict(fast, ranks="1, indenter %g times faster" % a.faster)]
                    if a.faster > 0 else []) + (
                        [dict(slow, ranks="1, indenter %g times slower" % a.slower)]
                        if a.slower > 0 else [])
    for r in table:
        print("| %d | %s | %.8g | %.8g | %.4g | %.4g | %.3e | %.3e | %.4g, %.4g | %.8g | %.3e | %.1f |"
              % (r["seed"], r["ranks"], r["P"], r["sigma"], 1e6 * r["travel"], r["periods"],
                 r["ratio"], r["ratio_half"], r["x"], r["y"], r["Pall"], r["ratio_all"], r["wall"]))
    ok = all(0.0 <= r["ratio"] < 0.01 for r in rows)
    one = [r for r in rows if r["ranks"] == 1]
    if len(one) > 1:
        for key, name, unit in (("P", "first-crack load", "N/m"),
                                ("sigma", "flexural strength 3PS/(2h^2)", "Pa")):
            v = [r[key] for r in one]
            m, sd = statistics.mean(v), statistics.stdev(v)
            print("%s over %d seeds: mean %.6g %s, standard deviation %.6g %s (%.3g%%)"
                  % (name, len(v), m, unit, sd, unit, 100 * sd / m))
    if a.ranks > 1:
        r1, rn = rows[0], rows[-1]
        same = r1["packing"] == rn["packing"]
        dP = rel(rn["P"], r1["P"])
        print("seed %d, 1 against %d ranks: packings %s; first-crack load %.8g and %.8g N/m, "
              "relative difference %.3e" % (r1["seed"], a.ranks,
                                            "identical" if same else "DIFFERENT", r1["P"],
                                            rn["P"], dP))
        ok = ok and same and dP < 0.05 and rel(rn["sigma"], r1["sigma"]) < 0.05
    caught = True
    if a.faster > 0:
        dP = rel(fast["P"], rows[0]["P"])
        caught = fast["ratio"] >= 0.01 or dP > 0.05
        print("seed %d, indenter %g times faster: first-crack load %.8g N/m, relative "
              "difference %.3e, kinetic/strain energy %.3e: %s"
              % (rows[0]["seed"], a.faster, fast["P"], dP, fast["ratio"],
                 "caught (the check would fail)" if caught else "NOT caught"))
    ok = ok and caught
    if a.slower > 0:
        dP = rel(slow["P"], rows[0]["P"])
        print("seed %d, indenter %g times slower: first-crack load %.8g N/m, relative "
              "difference %.3e, kinetic/strain energy %.3e; largest load %.8g N/m, relative "
              "difference %.3e" % (rows[0]["seed"], a.slower, slow["P"], dP, slow["ratio"],
                                   slow["Pall"], rel(slow["Pall"], rows[0]["Pall"])))
        ok = ok and dP < 0.05 and slow["ratio"] < 0.01
    print("CHECK %s: kinetic energy below 1%% of the strain energy at every first crack%s%s"
          % ("passed" if ok else "FAILED",
             ", same packing and first-crack load within 5%% on 1 and %d ranks" % a.ranks
             if a.ranks > 1 else "",
             ", an indenter %g times faster breaks the bound or the load" % a.faster
             if a.faster > 0 else "") + (", the load within 5%% with the indenter %g times "
                                         "slower" % a.slower if a.slower > 0 else ""))
    if a.check and not ok:
        sys.exit(1)


if __name__ == "__main__":
    main()
