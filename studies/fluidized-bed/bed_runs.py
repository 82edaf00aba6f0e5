"""The command line the bed's plot scripts share: OUT.png LABEL=RUN_DIR ... [--from T] [--until T].

Each script passes its own docstring (the usage printed on a mistake) and the options it takes
beyond those; `runs` comes back as (label, run folder) pairs in the order given.
"""

import argparse
import pathlib
import sys


def run_pair(text):
    label, sep, path = text.partition("=")
    if not sep or not label or not path:
        raise argparse.ArgumentTypeError(f"'{text}' is not LABEL=RUN_DIR")
    return label, pathlib.Path(path)


def parse(argv, doc, window=True, zoom=False):
    parser = argparse.ArgumentParser(usage=argparse.SUPPRESS, description=doc,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.error = lambda message: sys.exit(f"{doc}\nerror: {message}")
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("runs", type=run_pair, nargs="+")
    if window:
        parser.add_argument("--from", dest="start", type=float, default=0.0)
    parser.add_argument("--until", type=float, default=float("inf"))
    if zoom:
        parser.add_argument("--zoom", type=float, nargs=2, metavar=("T0", "T1"))
    return parser.parse_intermixed_args(argv)
