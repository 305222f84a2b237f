"""``python3 -m adrc reproduce``: the same as the CLI's ``adrc reproduce``.

Both call the C++ ``adrc::report::reproduce``; this file only parses the
arguments and prints what the CLI prints (apps/adrc/main.cpp): the tables
(or ``--json``) on stdout, progress on stderr, ``adrc: error: ...`` and exit
code 2 on bad input.
"""

import argparse
import sys

import adrc


def _reproduce(args):
    out = "" if args.no_write else args.out
    r = adrc.reproduce(out=out or None, figures=not args.no_figures, scenario_dir=args.scenarios,
                       progress=True)
    text = r.json_text + "\n" if args.json else r.text
    if not args.json and out:
        text += f"Report written to {out}/ (README.md, tables.json, traces/, " + (
            "fig1.png, fig2.png, fig5.png)\n" if not args.no_figures else "no figures)\n")
    sys.stdout.write(text)
    sys.stdout.flush()
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="python3 -m adrc",
        description="adrc: Active Disturbance Rejection Control design, after Kang, Paek & Rim (2022).")
    p.add_argument("--version", action="version", version=f"adrc {adrc.__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    rp = sub.add_parser("reproduce", help="Reproduce the paper's Tables 1 and 3 and Figs. 1, 2 and 5")
    rp.add_argument("--json", action="store_true",
                    help='print {"table1": {"sin": ..., "pulse": ...}, "table3": ...} instead of the tables')
    rp.add_argument("--out", default="adrc-report", help="the report folder (written atomically)")
    rp.add_argument("--no-figures", action="store_true", help="do not render the PNGs (no gnuplot needed)")
    rp.add_argument("--no-write", action="store_true", help="print only; write no report folder")
    rp.add_argument("--scenarios", default=None,
                    help="read paper_case_study.toml and paper_iwp.toml from DIR instead of the built-in copies")
    args = p.parse_args(argv)
    try:
        return _reproduce(args)
    except adrc.Error as e:
        sys.stdout.flush()
        sys.stderr.write(f"adrc: error: {e}\n")
        return 2


if __name__ == "__main__":
    sys.exit(main())
