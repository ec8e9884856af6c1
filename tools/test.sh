#!/usr/bin/env bash
# Test: set up everything on a fresh machine (tools/setup.sh), then build and run the whole
# suite with CTest: core unit tests, LAMMPS integration tests, MPI runs on 1, 2 and 4 ranks,
# the example decks, and one deck through the in-tree LAMMPS build (built here, cached).
#   tools/test.sh [extra ctest arguments, e.g. -L unit]
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PLANEDEM_WITH_INTREE=${PLANEDEM_WITH_INTREE:-1} bash "$repo/tools/setup.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "${PLANEDEM_BUILD:-$repo/build}"
ctest --output-on-failure -j "$(nproc)" --timeout 600 "$@"
