"""Benchmark needlegen against a plain-Python baseline; prints the table of benchmarks/README.md.

    python benchmarks/bench_step.py [--modes 1 2 4 8 12] [--json]

Same as `needlegen bench`. See needlegen/bench.py for what is measured and how.
"""

import sys

from needlegen.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
