"""planedem: error against run time for problems with an independent closed form.

  /usr/bin/python3 bench/accuracy.py              # writes docs/accuracy.md and docs/accuracy/*.png
  /usr/bin/python3 bench/accuracy.py --check      # short subset, exit status 1 if a check fails
  /usr/bin/python3 bench/accuracy.py --check order        # or: recommended, beam (CTest)
  /usr/bin/python3 bench/accuracy.py --sections beam,brazil,crack [--data FILE]
                                                  # only sections 5, 6 and/or 6b, spliced in
  /usr/bin/python3 bench/accuracy.py --lmp PATH   # another lmp wrapper (default tools/lmp)

Problems (decks in bench/accuracy/), each against a closed form derived from docs/model.md,
never from the code's own output:
  collision   head-on collision, normal springs only: contact duration, peak overlap and
              rebound speed of the 3/2-power law F = K delta^(3/2)
  oscillator  a bonded pair oscillating along the line of centres with a fixed region: a
              linear spring k = kn b, period 2 pi sqrt(m_red / (kn b))
  pulloff     quasi-static pull-off (positions prescribed): the peak tensile force
              4/3 T sqrt(T / (kn kappa))
  lattice     examples/tension's bonded strip with normal springs only, pulled quasi-statically:
              the modulus of a triangular lattice of central springs K = kn b, E = 2 K / sqrt(3),
              against dt and against the resolution (rows across the height, at a fixed aspect
              ratio); in dt also the dynamic stress during the pull (Richardson reference)
  beam        examples/beam/in.elastic's beam with normal springs only (bench/accuracy/beam.lmp):
              the midspan deflection under a small static load against Euler-Bernoulli and
              Timoshenko with the lattice's E, against dt and the rows (at a fixed aspect
              ratio), and against its Richardson extrapolation in 1/ny
  brazil      examples/brazilian/in.quasistatic (its deck, unchanged): the strength 2P/(pi D)
              against dt, the jaw speed and D/d, each against its Richardson extrapolation
  crack       examples/beam/in.quasistatic with equal discs at a fixed physical height and
              span, 4 to 20 rows, frictionless supports: the first-crack strength 3PS/(2h^2)
              against its Richardson extrapolation in d/h (section 6b)
For each: the error against the timestep (steps per contact / per period / per pull-off
stretch) and against LAMMPS's Loop time, the observed order in dt, the cost of 1% and 0.1%.

The runs are one LAMMPS process at a time. Each point is run once with per-step output (the
error) and then `--repeat` times without output (the Loop time: the best of them); the
per-step output of fix print costs several times the simulation itself for two discs.
--check runs the oscillator at four timesteps (`order`: observed order within 1.8-2.2, region
fixed) and each problem at the recommended timestep (`recommended`: error below 1%; for the
lattice at 6 rows also the gauge modulus within 0.1% of E times the closed-form height factor
and the Poisson ratio within 1% of 1/3), without timing runs: a few seconds. The lattice runs
take their Loop time from the run itself (it has no per-step output), and so do the beam and
the Brazilian runs. --check beam: the beam at 4 rows (about 20 s). --check crack: the
first-crack sequence at 4, 6 and 8 rows (about 40 s). --sections runs only sections 5, 6
and/or 6b (404, 514 and about 900 s here) and replaces them, and their summary rows, in
docs/accuracy.md; the full report runs them as well.
"""
import argparse
import os
import sys

from .checks import check
from .common import LMP, REPO
from .report.page import full
from .sections import sections


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", nargs="?", const="all",
                    choices=("all", "order", "recommended", "beam", "crack"),
                    help="short subset for CTest (default all): exit status 1 if a check fails")
    ap.add_argument("--sections", help="only the sections 'beam', 'brazil' and/or 'crack' "
                    "(comma separated), spliced into docs/accuracy.md, the other sections kept")
    ap.add_argument("--data", help="with --sections: a JSON file of their runs; read if it "
                    "exists (no runs), written otherwise")
    ap.add_argument("--lmp", default=LMP, help="lmp wrapper (default tools/lmp)")
    ap.add_argument("--repeat", type=int, default=3, help="timing runs per point (best kept)")
    opts = ap.parse_args()
    if opts.lmp == LMP and not os.path.exists(os.path.join(REPO, "build", "planedem.env")) \
            and not os.environ.get("PLANEDEM_BUILD"):
        sys.exit("run tools/setup.sh first (tools/lmp needs build/planedem.env)")
    if opts.check:
        sys.exit(check(opts, opts.check))
    if opts.sections:
        sections(opts, opts.sections.split(","))
    else:
        full(opts)
