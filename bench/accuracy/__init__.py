"""planedem accuracy: error against run time for problems with an independent closed form
(docs/accuracy.md). bench/accuracy.py is its command line; the decks (*.lmp) sit beside the
modules.

Start with cli.py (the options), then one problem module and its report module.
  cli.py          the command line: the full page, --sections or --check
  common.py       paths, the recommended timestep, the discs
  runner.py       running a deck and reading what it prints
  provenance.py   the machine, the commit and the plugin build the page names
  numerics.py     crossings, peaks, observed orders, costs of an error level, Richardson
  collision.py, oscillator.py, pulloff.py, lattice.py, beam.py, brazil.py, crack.py
                  one problem each: its closed form (where it has one), its run, its sweeps
  runs.py         the runs behind the page and the recommended timestep
  report/         the page: one module per section, page.py assembles them
  sections.py     --sections: sections 5, 6 and 6b spliced into an existing page
  checks.py       --check: the subsets CTest runs
"""
