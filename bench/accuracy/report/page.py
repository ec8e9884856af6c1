"""The whole page: every run, every figure, the sections in order; and sections 5, 6 and 6b
alone, which --sections splices into an existing page."""
import datetime
import os
import tempfile

from . import beam as beam_report
from . import brazil as brazil_report
from . import collision as col_report
from . import crack as crack_report
from . import lattice as lat_report
from . import oscillator as osc_report
from . import pulloff as po_report
from ..common import DOC, FIGS
from ..provenance import git, plugin_stamp
from ..runs import closed_form_runs, later_runs
from .header import header
from .summary import law_integration, summary

LATER = ("beam", "brazil", "crack")      # sections 5, 6 and 6b, in the page's order


def full(opts):
    """Runs every problem, writes DOC and the figures under FIGS."""
    start = datetime.datetime.now()
    stamp0 = plugin_stamp()
    os.makedirs(FIGS, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        runs = closed_form_runs(opts, tmp)
        later = later_runs(opts, tmp, LATER)
    elapsed = (datetime.datetime.now() - start).total_seconds()
    prov = dict(start=start, elapsed=elapsed, stamp0=stamp0, stamp1=plugin_stamp(),
                head=git("rev-parse", "--short", "HEAD") or "unknown",
                dirty=git("status", "--porcelain", "--", "src"))
    lat_report.prepare(runs)
    col_report.figure(runs["col"])
    osc_report.figure(runs["osc"])
    po_report.figure(runs["pof"])
    lat_report.figures(runs)
    later_lines, later_rows = later_sections(later)
    doc = header(prov, opts.repeat)
    for report in (col_report, osc_report, po_report, lat_report):
        doc += report.section(runs)
    for key in LATER:
        doc += later_lines[key]
    doc += law_integration() + summary(runs, later_rows)
    open(DOC, "w").write("\n".join(doc) + "\n")
    print(f"wrote {DOC} and {FIGS}/*.png in {elapsed:.0f} s")


def later_sections(data):
    """Sections 5, 6 and 6b from the runs of later_runs (those present) and their figures:
    (lines by section, summary rows by section)."""
    os.makedirs(FIGS, exist_ok=True)
    lines, rows = {}, {}
    if "beam_ny" in data:
        lines["beam"], rows["beam"] = beam_report.section(data)
        beam_report.figures(data)
    if "bz_dt" in data:
        lines["brazil"], rows["brazil"], fits = brazil_report.section(data)
        brazil_report.figure(data, fits)
    if "crack_ny" in data:
        lines["crack"], rows["crack"], series = crack_report.section(data)
        crack_report.figure(series)
    return lines, rows
