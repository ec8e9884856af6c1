"""Running an example deck from a script: one LAMMPS run under nice and a timeout, on one rank or
oversubscribed MPI ranks (as root MPI needs the OMPI_ALLOW_* variables, which this sets)."""
import os
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LMP = os.path.join(ROOT, "tools", "lmp")


def run_deck(deck, ranks, out, variables, mpiexec, timeout=900):
    """Runs `deck` (from its folder) with `-var` pairs `variables` into the folder `out` (made if
    needed, passed as -var out); returns the exit status, the text of its log and the wall time."""
    out = os.path.abspath(out)    # LAMMPS runs in the deck's folder
    os.makedirs(out, exist_ok=True)
    cmd = ["nice", "-n", "10", "timeout", str(timeout)]
    if ranks > 1:
        cmd += [mpiexec, "--oversubscribe", "-np", str(ranks)]
    log = os.path.join(out, "log.lammps")
    cmd += [LMP, "-in", deck, "-log", log, "-screen", "none", "-var", "out", out] + variables
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    t0 = time.time()
    proc = subprocess.run(cmd, env=env, cwd=os.path.dirname(deck))
    wall = time.time() - t0
    if not os.path.exists(log):
        raise SystemExit("%s: LAMMPS wrote no log %s (exit %d): it could not start or open it"
                         % (os.path.basename(deck), log, proc.returncode))
    return proc.returncode, open(log).read(), wall


def packing(out):
    """The atoms of the packing dump a quasi-static deck writes (to compare rank counts)."""
    return open(os.path.join(out, "quasistatic.packing.dump")).read().split("ITEM: ATOMS", 1)[1]


def rel(a, b):
    return abs(a - b) / abs(b)


def add_scatter_arguments(ap):
    """The options the scatter scripts of the quasi-static decks share."""
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5],
                    help="packing seeds, each run on one rank (default 1 2 3 4 5)")
    ap.add_argument("--ranks", type=int, default=4,
                    help="the first seed also on this many ranks, compared with 1 (default 4; "
                    "1: none)")
    ap.add_argument("--out", default="quasistatic_runs",
                    help="folder of the runs, one subfolder each (default quasistatic_runs)")
    ap.add_argument("--check", action="store_true",
                    help="exit with status 1 unless every check passes (CTest)")
    ap.add_argument("--mpiexec", default="mpirun", help="MPI launcher (default mpirun)")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="further deck variables")
