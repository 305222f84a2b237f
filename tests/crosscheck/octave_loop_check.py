#!/usr/bin/env python3
"""`adrc analyze` against GNU Octave's control package, on the paper's
scenarios and on seeded random designs (SISO and two-input, continuous and
sampled with forward-Euler ESOs in predictor and current form).

Octave builds the loop itself from the design's matrices (F, L, G from
`adrc design --json`): K(s) = ss(A~ - B~u F - L C~, [L, -B~u G], F, [0, G]) and
the plant ss(A, B_u, [C; I]); in the sampled case the ZOH plant (c2d) and the
ESO of core/gains.hpp written out from the forward-Euler rule (Phi = I + A~ Ts,
Gam = B~u Ts, Ld = L Ts; predictor: Lp = Ld, M = 0; current: M = Phi^-1 Ld,
Lp = 0). Then:
  - L by Octave's freqresp at our crossover frequencies: |L| = 1 (1e-9) with
    our phase margin, L real negative (1e-9) with our gain margin;
  - every crossing that a 3001-point grid of Octave's brackets is one of ours;
  - margin(L) (Octave's polynomial-root method), where it finds a crossing,
    is among ours to 1e-6 (its roots() of a degree-2N polynomial lose digits
    and, for sampled loops, can miss crossings altogether);
  - the peaks of |S|, |T|, |noise -> u| and |d -> y| on a 3001-point log grid
    refined near its maximum: ours must be >= the grid's (1e-7) and <= it
    (1e-4, the refinement's resolution; 3001 + 301 points). Octave's own norm(sys, inf) is not
    used: on the case study's S it returns 1.29115 at 368 rad/s, below the
    grid's 1.2935382 at 345.06 rad/s (Octave 7.3, control 3.4.0);
  - norm(sys, 2) of noise -> u: 1e-8 relative (Octave: AB13BD; ours: the gramian by SB03MD; different
    realizations).
Exit 0 if every check passes, 77 (CTest's skip) if octave-cli or the control
package is missing.
"""
import json
import math
import os
import random
import shutil
import subprocess
import sys

ADRC, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAILED:", what)


def adrc(*args):
    p = subprocess.run([ADRC, *args], capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        raise SystemExit(f"adrc {' '.join(args)} failed: {p.stderr}")
    return json.loads(p.stdout)


def mat(M):
    if M is None or len(M) == 0:
        return "[]"
    return "[" + "; ".join(" ".join(repr(float(v)) for v in row) for row in M) + "]"


def vec(loop, key):
    return "[" + " ".join(repr(float(v)) for v in loop["input_margins"][0]["all"][key]) + "]"


def toml_matrix(M):
    return "[" + ", ".join("[" + ", ".join(repr(float(v)) for v in row) + "]" for row in M) + "]"


def random_scenario(rng, k):
    """A random plant (possibly unstable), LQ weights and observer bandwidth."""
    n = rng.randint(1, 4)
    m = 1 if k % 3 else min(2, n)
    A = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(n)]
    Bu = [[rng.gauss(0, 1) for _ in range(m)] for _ in range(n)]
    C = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(m)]
    q = [rng.uniform(0.5, 5) for _ in range(n)]
    Q = [[q[i] if i == j else 0.0 for j in range(n)] for i in range(n)]
    R = [[rng.uniform(0.1, 3) if i == j else 0.0 for j in range(m)] for i in range(m)]
    wo = rng.uniform(10, 60)
    text = f"""name = "random_{k}"
[plant]
A = {toml_matrix(A)}
B_u = {toml_matrix(Bu)}
B_f = {toml_matrix(Bu)}
C = {toml_matrix(C)}
[lq]
Q = {toml_matrix(Q)}
R = {toml_matrix(R)}
[observer]
bandwidth = {wo!r}
[compensator]
acts_on = "{'measured' if k % 4 == 1 else 'estimate'}"
[[compensator.Gamma]]
name = "conventional"
value = {toml_matrix([[0.0] * n for _ in range(n)])}
[[compensator.Gamma]]
name = "gamma"
value = {toml_matrix([[rng.uniform(0, 3) if i == j else 0.0 for j in range(n)] for i in range(n)])}
"""
    if k % 2:
        text += f"""[sampling]
Ts = {0.02 / wo!r}
discretization = "euler"
form = "{'current' if k % 5 == 0 else 'predictor'}"
"""
    path = os.path.join(WORK, f"random_{k}.toml")
    with open(path, "w") as f:
        f.write(text)
    return path, {"form": "current" if k % 5 == 0 else "predictor"}


OCTAVE_LOOP = r"""
function check_loop(A, Bu, Bf, C, F, L, G, Ts, form, pm_w, gm_w)
  n = rows(A); m = columns(Bu); q = columns(Bf); r = rows(C);
  At = [A Bf; zeros(q, n + q)]; Btu = [Bu; zeros(q, m)]; Ct = [C zeros(r, q)];
  measured = ! isempty(G);
  if (! measured) G = zeros(m, n); endif
  if (measured) Cz = [C; eye(n)]; else Cz = C; endif
  nz = rows(Cz); ne = n + q;
  if (Ts == 0)
    K = ss(At - Btu*F - L*Ct, [L, -Btu*G](:, 1:nz), F, [zeros(m, r), G](:, 1:nz));
    P = ss(A, [Bu Bf], Cz, 0);
  else
    Phi = eye(ne) + At*Ts; Gam = Btu*Ts; Ld = L*Ts;
    if (strcmp(form, "current")) M = Phi \ Ld; Lp = zeros(ne, r); else M = zeros(ne, r); Lp = Ld; endif
    Ec = eye(ne) - M*Ct; PhiF = Phi - Gam*F;
    K = ss(PhiF*Ec - Lp*Ct, [PhiF*M + Lp, -Gam*G](:, 1:nz), F*Ec, [F*M, G](:, 1:nz), Ts);
    P = c2d(ss(A, [Bu Bf], Cz, 0), Ts, "zoh");
  endif
  Pu = P(:, 1:m);
  Li = K*Pu;
  % closed loop with inputs [w_u d n], outputs [u y z+n]: u = w_u - K (z + n)
  cl = feedback(P, K, 1:m, 1:nz);   % inputs [u_ext d], outputs z, with u = u_ext - K z
  printf("stable %d\n", isstable(cl));
  if (m == 1)
    [gm, pm, wgm, wpm] = margin(Li);
    printf("margin %.17g %.17g %.17g %.17g\n", gm, pm, wgm, wpm);
    % L at our crossover frequencies: |L| and 180 + angle at the gain
    % crossovers, L at the phase crossovers.
    for k = 1:numel(pm_w)
      H = freqresp(Li, pm_w(k)); printf("at_pm %.17g %.17g %.17g\n", pm_w(k), abs(H), 180 + arg(H)*180/pi);
    endfor
    for k = 1:numel(gm_w)
      H = freqresp(Li, gm_w(k)); printf("at_gm %.17g %.17g %.17g\n", gm_w(k), real(H), imag(H));
    endfor
    % The crossings Octave sees on a 3001-point grid: the brackets.
    if (Ts == 0) wmax = 1e5; else wmax = pi/Ts; endif
    w = logspace(-3, log10(wmax), 3001);
    H = squeeze(freqresp(Li, w)).';
    g = log(abs(H)); ph = imag(H);
    for k = 1:numel(w) - 1
      if (sign(g(k)) != sign(g(k+1))) printf("bracket_pm %.17g %.17g\n", w(k), w(k+1)); endif
      if (sign(ph(k)) != sign(ph(k+1)) && real(H(k)) < 0 && real(H(k+1)) < 0)
        printf("bracket_gm %.17g %.17g\n", w(k), w(k+1));
      endif
    endfor
  endif
  S = feedback(ss(eye(m)), Li);
  T = feedback(Li, ss(eye(m)));
  Tun = -feedback(K, Pu);
  Tun = Tun(:, 1:r);
  Tdy = cl(1:r, m+1:m+q);
  if (Ts == 0) wmax = 1e5; else wmax = pi/Ts; endif
  names = {"Ms", "Mt", "noise", "dist"}; systems = {S, T, Tun, Tdy};
  for k = 1:4
    w = logspace(-3, log10(wmax), 3001);
    sv = peakgain(systems{k}, w);
    [best, i] = max(sv);
    lo = w(max(i - 1, 1)); hi = w(min(i + 1, numel(w)));
    w2 = linspace(lo, hi, 301);
    best = max(best, max(peakgain(systems{k}, w2)));
    printf("%s %.17g\n", names{k}, best);
  endfor
  printf("h2 %.17g\n", norm(Tun, 2));
endfunction
function sv = peakgain(sys, w)
  H = freqresp(sys, w);
  sv = zeros(1, numel(w));
  for i = 1:numel(w) sv(i) = max(svd(H(:, :, i))); endfor
endfunction
"""


def octave(script):
    p = subprocess.run(["octave-cli", "-q", "--no-gui", "--eval", script], capture_output=True, text=True,
                       timeout=600)
    if p.returncode != 0 and not p.stdout:
        raise SystemExit("octave failed: " + p.stderr)
    return p.stdout


def compare(label, d, model, loop, Ts, form, out):
    vals, rows = {}, {}
    for line in out.splitlines():
        parts = line.split()
        if parts:
            vals[parts[0]] = [float(x) for x in parts[1:]]
            rows.setdefault(parts[0], []).append([float(x) for x in parts[1:]])
    ours = loop
    expect(bool(vals["stable"][0]) == ours["stable"], f"{label}: stable {ours['stable']} vs Octave {vals['stable']}")
    if not ours["stable"]:
        return 0
    checks = 0
    im = ours["input_margins"][0]
    al = im["all"]
    # Our crossings are crossings: |L| = 1 and the same phase margin at ours
    # (1e-9: the refinement's tolerance, relative); L real negative at ours.
    for (w, mag, pm), our_pm in zip(rows.get("at_pm", []), al["phase_margins"]):
        expect(abs(mag - 1) <= 1e-9, f"{label}: |L| = {mag} at our gain crossover {w}")
        expect(abs((pm - our_pm + 180) % 360 - 180) <= 1e-7, f"{label}: PM {our_pm} vs Octave's {pm} at {w}")
        checks += 1
    for (w, re, imag), gm in zip(rows.get("at_gm", []), al["gain_margins"]):
        expect(re < 0 and abs(imag) <= 1e-9 * abs(re), f"{label}: L = {re}+{imag}j at our phase crossover {w}")
        # 1e-6: at these crossings L is either large (~1e2 at 2 rad/s for the
        # case study, where the resolvent's condition number is ~1e7) or tiny
        # (~1e-7 at Nyquist, a sum of terms 1e7 larger): both codes lose ~7 digits.
        expect(abs(-1 / re - gm) <= 1e-6 * gm, f"{label}: GM {gm} vs Octave's -1/L = {-1 / re} at {w}")
        checks += 1
    # Every crossing Octave's grid brackets is one of ours.
    for kind, ours_w in (("bracket_pm", al["pm_frequencies"]), ("bracket_gm", al["gm_frequencies"])):
        for lo, hi in rows.get(kind, []):
            expect(any(lo * (1 - 1e-12) <= w <= hi * (1 + 1e-12) for w in ours_w),
                   f"{label}: Octave brackets a {kind[8:]} crossing in [{lo}, {hi}], ours {ours_w}")
            checks += 1
    # Octave's margin(), where it finds one, is among ours (it can miss
    # crossings: it takes roots of a polynomial of degree 2N).
    if "margin" in vals:
        gm, pm, wgm, wpm = vals["margin"]
        if math.isfinite(gm) and math.isfinite(wgm):
            expect(any(abs(w - wgm) <= 1e-6 * wgm and abs(g - gm) <= 1e-6 * gm
                       for w, g in zip(al["gm_frequencies"], al["gain_margins"])),
                   f"{label}: Octave's GM {gm} at {wgm} not among ours {al['gain_margins']} at {al['gm_frequencies']}")
            checks += 1
        if math.isfinite(wpm):
            expect(any(abs(w - wpm) <= 1e-6 * wpm for w in al["pm_frequencies"]),
                   f"{label}: Octave's PM {pm} at {wpm} not among ours at {al['pm_frequencies']}")
            checks += 1
    for key, ref in (("Ms", vals["Ms"][0]), ("Mt", vals["Mt"][0]), ("noise_to_u", vals["noise"][0]),
                     ("disturbance_peak", vals["dist"][0])):
        v = ours[key]["value"]
        # Below the grid by at most 1e-7: a peak of a nearly unstable loop
        # (Ms ~ 300) is evaluated with a relative error ~ Ms kappa eps in both codes.
        expect(v >= ref * (1 - 1e-7) and v <= ref * (1 + 1e-4), f"{label}: {key} {v} vs Octave's grid {ref}")
        checks += 1
    h2 = vals["h2"][0]
    v = ours["noise_to_u_h2"]
    if math.isfinite(h2) and v is not None:
        expect(abs(v - h2) <= 1e-8 * h2, f"{label}: noise H2 {v} vs Octave {h2}")
        checks += 1
    return checks


def main():
    if shutil.which("octave-cli") is None:
        print("octave-cli not found: skipped")
        return 77
    probe = subprocess.run(["octave-cli", "-q", "--eval", "pkg load control; disp(1)"], capture_output=True, text=True)
    if probe.returncode != 0:
        print("Octave's control package not found: skipped")
        return 77
    os.makedirs(WORK, exist_ok=True)
    rng = random.Random(20261217)
    files = [(os.path.join(SOURCE, "scenarios", f), {"form": "predictor"})
             for f in ("paper_case_study.toml", "paper_iwp.toml", "paper_case_study_sampled.toml")]
    files += [random_scenario(rng, k) for k in range(24)]
    script = "pkg load control;\n" + OCTAVE_LOOP.replace("function", "1;\nfunction", 1)
    jobs = []
    for path, extra in files:
        try:
            design = adrc("design", path, "--json")
            analysis = adrc("analyze", path, "--json")
        except SystemExit as e:
            print("design refused (skipped):", path, str(e).splitlines()[0][:200])
            continue
        mdl = design["model"]
        for dsg, case in zip(design["designs"], analysis["cases"]):
            loops = [("continuous", case["continuous"], 0.0)]
            if "sampled" in case:
                loops.append(("sampled", case["sampled"], case["sampled"]["Ts"]))
            for kind, loop, Ts in loops:
                disc = design.get("discretization", "euler") if Ts else ""
                label = f"{os.path.basename(path)} {case['name']} {kind}"
                jobs.append((label, dsg, mdl, loop, Ts, extra["form"]))
                script += (f'printf("== {label}\\n"); check_loop({mat(mdl["A"])}, {mat(mdl["B_u"])}, '
                           f'{mat(mdl["B_f"])}, {mat(mdl["C"])}, {mat(dsg["F"])}, {mat(dsg["L"])}, '
                           f'{mat(dsg["G"])}, {Ts!r}, "{extra["form"]}", {vec(loop, "pm_frequencies")}, '
                           f'{vec(loop, "gm_frequencies")});\n')
    out = octave(script)
    blocks = {}
    for chunk in out.split("== ")[1:]:
        head, _, body = chunk.partition("\n")
        blocks[head.strip()] = body
    total = 0
    for label, dsg, mdl, loop, Ts, form in jobs:
        expect(label in blocks, f"{label}: no Octave output")
        if label in blocks:
            total += compare(label, dsg, mdl, loop, Ts, form, blocks[label])
    print(f"{len(jobs)} loops, {total} comparisons, {len(failures)} failures")
    expect(len(jobs) >= 60 and total >= 300, f"too few loops compared: {len(jobs)} loops, {total} comparisons")
    return 1 if failures else 0


sys.exit(main())
