#!/usr/bin/env python3
"""planedem: error against run time for problems with an independent closed form.

  /usr/bin/python3 bench/accuracy.py              # writes docs/accuracy.md and docs/accuracy/*.png
  /usr/bin/python3 bench/accuracy.py --check      # short subset, exit status 1 if a check fails
  /usr/bin/python3 bench/accuracy.py --sections beam,brazil,crack [--data FILE]
  /usr/bin/python3 bench/accuracy.py --help       # all options

The code is the package bench/accuracy/ (its __init__.py lists the modules); this file keeps
the command line that CTest, the docs and the examples name.
"""
import os
import sys

# run as a script, bench/ is already first on the path; imported from elsewhere it is not
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from accuracy.cli import main  # noqa: E402  (the package beside this file, not this file)

if __name__ == "__main__":
    main()
