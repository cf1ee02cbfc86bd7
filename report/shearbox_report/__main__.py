"""python3 -m shearbox_report RESULTS_DIR [--compare OTHER_DIR ...] [--out DIR]

RESULTS_DIR holding sweep.json (a series of `shearbox sweep`) gets the series report instead:
coulomb.json, figures/ and sweep.html. A folder it cannot use (missing, empty, not a shear-box
run, an unreadable summary) gives one line `shearbox report: <folder>: <problem>` on stderr and
exit code 2."""

import argparse
import sys

from . import report, sweep, sweep_report
from .results import InputError


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="shearbox_report",
        description="Turn a shearbox results folder (a run, or seed_N/ runs of an ensemble) into "
                    "the paper's figures, claims.json and a self-contained report.html; a "
                    "series folder (sweep.json) into coulomb.json and sweep.html.")
    parser.add_argument("results_dir", help="results/<config>/ as written by shearbox")
    parser.add_argument("--compare", nargs="+", default=[], metavar="OTHER_DIR",
                        help="runs drawn beside it (e.g. the converged-step run)")
    parser.add_argument("--out", default=None, help="output folder (default RESULTS_DIR/report)")
    args = parser.parse_args(argv)
    try:
        if sweep.is_sweep(args.results_dir):
            return main_sweep(args)
        return main_run(args)
    except InputError as error:
        # A wrong folder is the user's to fix: one line, no traceback (a bug still raises).
        print("shearbox report: %s" % error, file=sys.stderr)
        return 2


def main_run(args):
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


def _fit_line(name, fit):
    if fit is None:
        return "%s: no fit" % name
    text = "%s: c = %.4g Pa, tan(phi) = %.4f, phi = %.2f deg, R^2 = %.4f, n = %d" % (
        name, fit["c_Pa"], fit["tan_phi"], fit["phi_deg"], fit["r2"], fit["n"])
    if fit["c_ci95_Pa"] is not None:
        text += "; 95 %% CI c [%.4g, %.4g] Pa, tan(phi) [%.4f, %.4f]" % (
            tuple(fit["c_ci95_Pa"]) + tuple(fit["tan_phi_ci95"]))
    return text


def main_sweep(args):
    if args.compare:
        print("--compare is ignored for a series (sweep.json)", file=sys.stderr)
    out_dir, doc, figures = sweep_report.build(args.results_dir, args.out)
    if doc["fit"]:
        print(_fit_line("peak", doc["peak"]))
        print(_fit_line("residual", doc["residual"]))
        print(_fit_line("peak against the nominal stress", doc["against_nominal"]["peak"]))
    else:
        print(doc["reason"])
    if doc["missing_runs"]:
        print("runs not found: %s" % ", ".join(doc["missing_runs"]), file=sys.stderr)
    failed = [name for name, _, _, _, error in figures if error]
    if failed:
        print("figures not drawn: %s" % ", ".join(failed), file=sys.stderr)
    print("report: %s/sweep.html" % out_dir)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
