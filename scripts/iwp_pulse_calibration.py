#!/usr/bin/python3
"""Calibrate the IWP's torque pulse on both of the paper's conventional figures.

Kang, Paek & Rim (2022) give, for the inertia wheel pendulum, the conventional
row's IAE (Table 3: 0.02755) and its peak tilt (Fig. 5: about 0.055 rad), but
neither the pulse's amplitude and width nor the IAE's horizon. This script
scans the horizon T (the IAE runs over 0..T; the pulse starts at t0 = 1 s, so
the error is zero before it) and, for each T, fits the pulse's width and
amplitude so that the conventional row reproduces both figures:

  * the amplitude by rescaling (the loop is linear but for sin(theta), so two
    or three rescales bring the IAE to 1e-6 of 0.02755);
  * the width by a root find on the conventional peak (with the amplitude
    refitted at every width): first a grid over the width, then brentq on each
    bracket. Where no width reaches 0.055, the width whose peak comes closest
    is reported instead (least squares), marked "not reachable".

Each fitted width is then rounded to 1 ms (the controller's Ts, so that the
pulse edges are sample instants), the amplitude refitted and rounded to 5
digits, and the three rows run once more; the table shows that final run. The
[1,20] and [1,50] rows are predictions, compared with the paper's figures
(IAE ratios 0.452, 0.279; Fig. 5 peak ratios 0.03/0.055 = 0.545 and
0.015/0.055 = 0.273). Among the readings that fit both figures, the one with
the smallest worst |diff| of those four ratios (then the smallest rms) is
marked best; scenarios/paper_iwp.toml ships it (T = 2 s, [1, 1.527) s,
7.3092e-3 N m).

--table1 also measures the case study's pulse column (Table 1) for the
readings of docs/reproduction.md on temporary copies of
scenarios/paper_case_study.toml.

Every simulation is `adrc run FILE --json` on a modified copy of the shipped
scenario, written to a temporary folder; one adrc process at a time.

Usage:
  scripts/iwp_pulse_calibration.py [--adrc build/release/adrc]
      [--horizons 1.5,1.75,2,2.25,2.5,3,4,5,10] [--t0 1.0] [--dw 0.01] [--wmax 2.0] [--table1]
Output: Markdown tables on stdout (docs/reproduction.md quotes them).
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

from scipy.optimize import brentq, minimize_scalar

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IAE_CONV = 0.02755                       # Table 3, conventional
PEAK_CONV = 0.055                        # Fig. 5, conventional, "about 0.055"
PAPER_IAE = {"[1,20]": 0.01244, "[1,50]": 0.007699}
PAPER_PEAK = {"[1,20]": 0.03, "[1,50]": 0.015}
ROWS = ("[1,20]", "[1,50]")
PULSE = re.compile(r'terms = \[\{kind = "pulse"[^\]]*\]')
HORIZON = re.compile(r"(?m)^T = [0-9.eE+-]+")


class Runner:
    def __init__(self, adrc, folder):
        self.adrc, self.folder, self.count = adrc, folder, 0

    def run(self, text):
        """Runs a scenario text; returns {Gamma: {disturbance: (iae, peak)}}."""
        self.count += 1
        path = os.path.join(self.folder, "scenario.toml")
        with open(path, "w") as f:
            f.write(text)
        p = subprocess.run([self.adrc, "run", path, "--json"], capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"adrc run failed ({p.returncode}):\n{p.stderr}")
        out = {}
        for c in json.loads(p.stdout)["cases"]:
            out.setdefault(c["Gamma"], {})[c["disturbance"]] = (c["iae"][0], c["peak_abs_e"][0])
        return out


def substitute(text, pattern, replacement, what):
    new, n = pattern.subn(replacement, text)
    if n != 1:
        sys.exit(f"expected one {what} in the scenario, found {n}")
    return new


def pulse_terms(amp, t0, t1):
    return f'terms = [{{kind = "pulse", amp = {amp!r}, t0 = {t0!r}, t1 = {t1!r}}}]'


class Iwp:
    def __init__(self, runner, base, t0):
        self.runner, self.base, self.t0 = runner, base, t0

    def rows(self, T, w, amp):
        text = substitute(self.base, HORIZON, f"T = {float(T)!r}", "'T = ' line")
        t1 = round(self.t0 + w, 9)
        text = substitute(text, PULSE, pulse_terms(amp, self.t0, t1), "pulse")
        return {g: d["pulse"] for g, d in self.runner.run(text).items()}

    def fit_amplitude(self, T, w, amp=1e-2, rtol=1e-6):
        """The amplitude whose conventional IAE is 0.02755 (rescaled until rtol)."""
        for _ in range(8):
            r = self.rows(T, w, amp)
            iae = r["conventional"][0]
            if abs(iae / IAE_CONV - 1) < rtol:
                break
            amp *= IAE_CONV / iae
        return amp, r

    def peak_at_fitted_iae(self, T, w):
        return self.fit_amplitude(T, w)[1]["conventional"][1]


def fit_horizon(iwp, T, dw, wmax):
    """Widths at which the conventional peak is 0.055 with the IAE fitted, or,
    if no width reaches 0.055, the width whose peak comes closest (least squares)."""
    top = min(wmax, T - iwp.t0)
    n = int(round(top / dw))
    grid = [dw * k for k in range(1, n + 1)]
    peaks = []
    for w in grid:  # one run each: the peak at the IAE-fitted amplitude, linearly
        iae, peak = iwp.rows(T, w, 1e-3)["conventional"]
        peaks.append(peak * IAE_CONV / iae)
    roots = []
    for k in range(len(grid) - 1):
        a, b = peaks[k] - PEAK_CONV, peaks[k + 1] - PEAK_CONV
        if a == 0 or a * b < 0:
            # The grid's peaks are linear rescales; the root find refits the
            # amplitude at every width. Near a tangency sin(theta) can close
            # the bracket: then there is no root there.
            f = lambda w: iwp.peak_at_fitted_iae(T, w) - PEAK_CONV
            fa, fb = f(grid[k]), f(grid[k + 1])
            if fa * fb <= 0:
                roots.append(brentq(f, grid[k], grid[k + 1], xtol=1e-6))
    if roots:
        return roots, True
    k = min(range(len(grid)), key=lambda i: abs(peaks[i] - PEAK_CONV))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    best = minimize_scalar(lambda w: (iwp.peak_at_fitted_iae(T, w) - PEAK_CONV) ** 2, bounds=(lo, hi),
                           method="bounded", options={"xatol": 1e-5})
    return [best.x], False


def sig(x, digits=5):
    return float(f"{x:.{digits - 1}e}")


def reading(iwp, T, w):
    """The shipped form of a reading: width to 1 ms, amplitude fitted, to 5 digits."""
    w = round(w, 3)
    amp = sig(iwp.fit_amplitude(T, w)[0])
    r = iwp.rows(T, w, amp)
    conv_iae, conv_peak = r["conventional"]
    pred = {}
    for g in ROWS:
        iae, peak = r[g]
        pred[g] = dict(iae=iae, peak=peak, iae_ratio=iae / conv_iae, peak_ratio=peak / conv_peak,
                       iae_diff=100 * (iae / conv_iae / (PAPER_IAE[g] / IAE_CONV) - 1),
                       peak_diff=100 * (peak / conv_peak / (PAPER_PEAK[g] / PEAK_CONV) - 1))
    diffs = [pred[g][k] for g in ROWS for k in ("iae_diff", "peak_diff")]
    return dict(T=T, w=w, amp=amp, iae=conv_iae, peak=conv_peak, pred=pred,
                worst=max(abs(d) for d in diffs), rms=math.sqrt(sum(d * d for d in diffs) / len(diffs)))


def iwp_tables(iwp, horizons, dw, wmax, iae_only):
    found = []
    for T in horizons:
        widths, reachable = fit_horizon(iwp, T, dw, wmax)
        for w in widths:
            r = reading(iwp, T, w)
            r["fit"] = "IAE and peak" if reachable else "IAE; peak 0.055 not reachable (closest)"
            found.append(r)
        print(f"T = {T:g} s: {len(widths)} reading(s), {iwp.runner.count} runs so far", file=sys.stderr)
    for T, w in iae_only:
        r = reading(iwp, T, w)
        r["fit"] = "IAE only, width fixed"
        found.append(r)
    fitted = [r for r in found if r["fit"] == "IAE and peak"]
    best = min(fitted, key=lambda r: (r["worst"], r["rms"])) if fitted else None

    print("Conventional row: the fit (pulse on [t0, t0 + width), t0 = %g s; IAE over 0..T)\n" % iwp.t0)
    print("| T [s] | width [s] | amplitude [N m] | fitted to | IAE | peak tilt [rad] |")
    print("| ---: | ---: | ---: | :--- | ---: | ---: |")
    for r in found:
        mark = " **(best)**" if r is best else ""
        print(f"| {r['T']:g} | {r['w']:.3f} | {r['amp']:.5g} | {r['fit']}{mark} | {r['iae']:.5g} | {r['peak']:.4f} |")
    print("\nThe [1,20] and [1,50] rows along that family: predictions, value (ratio to the conventional row)\n")
    print("| T [s] | width [s] | IAE [1,20] | IAE [1,50] | peak [1,20] | peak [1,50] "
          "| diff of the ratios: IAE [1,20], [1,50]; peak [1,20], [1,50] | worst | rms |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | :--- | ---: | ---: |")
    print(f"| paper | | {PAPER_IAE['[1,20]']:.4g} (0.452) | {PAPER_IAE['[1,50]']:.4g} (0.279) "
          f"| ~{PAPER_PEAK['[1,20]']:g} (0.545) | ~{PAPER_PEAK['[1,50]']:g} (0.273) | | | |")
    for r in found:
        p = r["pred"]
        cells = [f"{p[g]['iae']:.4g} ({p[g]['iae_ratio']:.3f})" for g in ROWS] + \
                [f"{p[g]['peak']:.4f} ({p[g]['peak_ratio']:.3f})" for g in ROWS]
        diffs = ", ".join(f"{p[g][k]:+.0f}%" for k in ("iae_diff", "peak_diff") for g in ROWS)
        print(f"| {r['T']:g} | {r['w']:.3f} | " + " | ".join(cells) +
              f" | {diffs} | {r['worst']:.0f}% | {r['rms']:.0f}% |")
    if best:
        print(f"\nBest overall agreement (smallest worst |diff| of the four Gamma-row ratios): T = {best['T']:g} s, "
              f"pulse on [{iwp.t0:g}, {iwp.t0 + best['w']:.3f}), amplitude {best['amp']:.5g} N m.")


def table1(runner, base):
    rows = ("conventional", "diag(1,1)", "diag(1,10)", "diag(1,100)")
    paper = {"conventional": 1.567e-03, "diag(1,1)": 1.285e-03, "diag(1,10)": 4.342e-04, "diag(1,100)": 4.468e-05}
    print("\nTable 1, pulse column: diff from the paper for each pulse reading (case study, T = 10 s)\n")
    print("| pulse | " + " | ".join(rows) + " |")
    print("| --- |" + " ---: |" * len(rows))
    for t0, t1, what in ((0.1, 0.5, "d = 1 on [0.1, 0.5) (shipped)"), (0.0, 0.5, "d = 1 on [0, 0.5)"),
                         (0.1, 0.6, "d = 1 on [0.1, 0.6), 0.5 s wide")):
        r = runner.run(substitute(base, PULSE, pulse_terms(1.0, t0, t1), "pulse"))
        cells = [f"{100 * (r[g]['pulse'][0] / paper[g] - 1):+.1f}% ({r[g]['pulse'][0]:.4e})" for g in rows]
        print(f"| {what} | " + " | ".join(cells) + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--adrc", default=os.path.join(ROOT, "build", "release", "adrc"), help="the adrc binary")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "paper_iwp.toml"),
                    help="the IWP scenario to modify (default: the shipped one)")
    ap.add_argument("--horizons", default="1.5,1.75,2,2.25,2.5,3,4,5,10", help="the horizons T [s], comma-separated")
    ap.add_argument("--t0", type=float, default=1.0, help="the pulse's start [s]")
    ap.add_argument("--dw", type=float, default=0.01, help="the width grid's step [s]")
    ap.add_argument("--wmax", type=float, default=2.0, help="the largest width tried [s]")
    ap.add_argument("--iae-only", default="10:0.1",
                    help="T:width readings fitted to the IAE only, for comparison (comma-separated; '' for none)")
    ap.add_argument("--table1", action="store_true", help="also measure Table 1's pulse readings")
    a = ap.parse_args()
    if not os.access(a.adrc, os.X_OK):
        sys.exit(f"no adrc binary at {a.adrc} (build it, or pass --adrc)")
    with open(a.scenario) as f:
        base = f.read()
    iae_only = [tuple(float(x) for x in s.split(":")) for s in a.iae_only.split(",") if s]
    with tempfile.TemporaryDirectory(prefix="iwp_pulse_") as folder:
        runner = Runner(a.adrc, folder)
        iwp_tables(Iwp(runner, base, a.t0), [float(t) for t in a.horizons.split(",")], a.dw, a.wmax, iae_only)
        if a.table1:
            with open(os.path.join(ROOT, "scenarios", "paper_case_study.toml")) as f:
                table1(runner, f.read())
        print(f"\n({runner.count} runs of {a.adrc} run --json)", file=sys.stderr)


if __name__ == "__main__":
    main()
