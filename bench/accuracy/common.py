"""Paths, the recommended timestep and the discs shared by the problems."""
import math
import os

DECKS = os.path.dirname(os.path.abspath(__file__))    # the package folder holds the decks
BENCH = os.path.dirname(DECKS)
REPO = os.path.dirname(BENCH)
LMP = os.path.join(REPO, "tools", "lmp")
DOC = os.path.join(REPO, "docs", "accuracy.md")
FIGS = os.path.join(REPO, "docs", "accuracy")

# The recommended timestep (docs/accuracy.md states and justifies it; --check tests it):
# dt = REC_FRACTION x compute pair entry 6 (for a collision: entry 6 at the largest overlap),
# and a prescribed displacement per step of at most T/kn / REC_PULLOFF
REC_FRACTION = 0.1
REC_PULLOFF = 20
# the lattice's resolution sweep runs at this fraction of entry 6 (its quasi-static modulus
# does not depend on dt: docs/accuracy.md, section 4)
LAT_FRAC = 0.3

R, RHO = 0.01, 2600.0           # disc radius (m), density per unit thickness (kg/m^3)
M = RHO * math.pi * R * R       # disc mass per unit thickness (kg/m)
KAPPA = 2 / R                   # (r_i + r_j) / (r_i r_j), equal discs
