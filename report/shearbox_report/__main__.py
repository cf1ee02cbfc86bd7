"""python3 -m shearbox_report RESULTS_DIR [--compare OTHER_DIR ...] [--out DIR]"""

import argparse
import sys

from . import report


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="shearbox_report",
        description="Turn a shearbox results folder (a run, or seed_N/ runs of an ensemble) into "
                    "the paper's figures, claims.json and a self-contained report.html.")
    parser.add_argument("results_dir", help="results/<config>/ as written by shearbox")
    parser.add_argument("--compare", nargs="+", default=[], metavar="OTHER_DIR",
                        help="runs drawn beside it (e.g. the converged-step run)")
    parser.add_argument("--out", default=None, help="output folder (default RESULTS_DIR/report)")
    args = parser.parse_args(argv)
    out_dir, combined, figures = report.build(args.results_dir, args.compare, args.out)
    for entry in combined:
        seeds = (" (%d of %d seeds)" % (entry["holds_in_seeds"], entry["seeds"])
                 if "seeds" in entry else "")
        print("claim %d: %s%s" % (entry["id"], "holds" if entry["holds"] else "does not hold", seeds))
    failed = [name for name, _, _, _, error in figures if error]
    if failed:
        print("figures not drawn: %s" % ", ".join(failed), file=sys.stderr)
    print("report: %s/report.html" % out_dir)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
