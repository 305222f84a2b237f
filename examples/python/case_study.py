#!/usr/bin/env python3
"""The paper's case study in a few lines: design the ADRC controller of
Kang, Paek & Rim (2022), section 2.2, for conventional ADRC (Gamma = 0) and
the proposed compensator with growing Gamma, simulate the pulse disturbance
d(t) = 1 for 0.1 < t < 0.5, and save a figure like the paper's Fig. 1.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/case_study.py [out.png]
"""

import sys

import numpy as np

import adrc
import adrc.plot

out = sys.argv[1] if len(sys.argv) > 1 else "case_study_gamma.png"

Q = np.diag([20.0, 1.0])   # LQ weights of the paper
R = 100.0
poles = [-400.0] * 3       # GESO poles
pulse = adrc.Signal.pulse(0.1, 0.5, 1.0)

results = []
for name, Gamma in [("conventional", np.zeros((2, 2))), ("diag(1,1)", np.diag([1.0, 1.0])),
                    ("diag(1,10)", np.diag([1.0, 10.0])), ("diag(1,100)", np.diag([1.0, 100.0]))]:
    d = adrc.design("case_study", Q, R, observer=poles, Gamma=Gamma, u_min=[-10], u_max=[10])
    r = adrc.simulate("case_study", d, T=3.0, h=1e-4, disturbance=pulse, record_every=10)
    r.gamma = name
    results.append(r)
    print(f"Gamma = {name:12s} K_LQ = {d.K.ravel().round(4)}  F = {d.F.ravel().round(4)}  "
          f"IAE = {r.iae[0]:.3e}  peak |e1| = {r.peak_abs_e[0]:.3e}  "
          f"slowest closed-loop pole {d.slowest_rate:.3f} 1/s")

fig = adrc.plot.compare(results, title="Case study, d(t) = 1 for 0.1 < t < 0.5 (cf. the paper's Fig. 1)")
fig.axes[0].set_xlim(0, 3)
fig.savefig(out, dpi=120)
print(f"figure written to {out}")
