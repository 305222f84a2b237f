"""matplotlib figures of simulation results, in the style of the paper's
Figs. 1, 2 and 5: the output error over time, one line per Gamma case, with
the control input below; a Bode plot of a loop analysis (``bode``); and a
Pareto front (``pareto``).

Every function returns a ``matplotlib.figure.Figure`` (``pareto``: its Axes,
to draw into a given one) and never calls ``plt.show()``; save with
``fig.savefig("out.png")``.
"""

import numpy as np


def _figure(rows, figsize):
    from matplotlib.figure import Figure  # no pyplot: works headless, no global state
    fig = Figure(figsize=figsize, layout="constrained")
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return fig, axes


def _check(result):
    if not hasattr(result, "t") or not hasattr(result, "y"):
        raise TypeError(f"expected an adrc.Result, got {type(result).__name__}")
    if len(result.t) == 0:
        raise ValueError("the result has no trace: simulate with record_every >= 1")


def response(result, *, title=None, output=0, figsize=(7, 6.5)):
    """One simulation: output error, control input, and the ESO's estimate of
    the total disturbance.

    Parameters
    ----------
    result : adrc.Result
        With a trace (``record_every >= 1``).
    title : str, optional
        Default: the result's label.
    output : int
        Which output / extended state to draw.
    figsize : (float, float)

    Returns
    -------
    matplotlib.figure.Figure
        Three axes: y (output error e1), u (with the design's limits dashed),
        and ehat_{n+1} (the extended state) next to the disturbance d.
    """
    _check(result)
    fig, (ay, au, ad) = _figure(3, figsize)
    t = result.t
    ay.plot(t, result.y[:, output], color="C0")
    ay.set_ylabel(f"$e_{{{output + 1}}}$ = y")
    ay.axhline(0, color="0.6", lw=0.6)
    au.plot(t, result.u[:, 0], color="C1")
    d = getattr(result, "design", None)
    if d is not None and len(d.u_max):
        for lim in (d.u_min[0], d.u_max[0]):
            au.axhline(lim, color="0.4", ls="--", lw=0.8)
    au.set_ylabel("u")
    n = d.n if d is not None else result.x.shape[1]
    if result.ehat.shape[1] > n + output:
        ad.plot(t, result.ehat[:, n + output], color="C2", label=r"$\hat e_{%d}$ (ESO)" % (n + output + 1))
    if result.d.shape[1]:
        ad.plot(t, result.d[:, 0], color="0.3", ls=":", label="d")
    ad.set_ylabel("disturbance")
    ad.set_xlabel("t [s]")
    ad.legend(loc="best", fontsize="small")
    for a in (ay, au, ad):
        a.grid(True, alpha=0.3)
    fig.suptitle(title if title is not None else (result.label or "adrc simulation"))
    return fig


def compare(results, *, labels=None, title=None, output=0, metric="iae", figsize=(7, 5.5)):
    """Several simulations on shared axes, as the paper's Figs. 1 and 2
    compare conventional ADRC (Gamma = 0) with growing Gamma.

    Parameters
    ----------
    results : sequence of adrc.Result, or an adrc.ScenarioRun
        With traces.
    labels : sequence of str, optional
        Default: each result's label (its Gamma case).
    title : str, optional
    output : int
    metric : str or None
        Append this metric of each result to its legend entry (``None``: no).
    figsize : (float, float)

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: output error and control input.
    """
    if hasattr(results, "results"):
        results = results.results
    results = list(results)
    if not results:
        raise ValueError("compare: no results")
    for r in results:
        _check(r)
    if labels is None:
        labels = [r.gamma if getattr(r, "gamma", None) is not None else (r.label or f"#{i}")
                  for i, r in enumerate(results)]
    if len(labels) != len(results):
        raise ValueError(f"compare: {len(labels)} labels for {len(results)} results")
    fig, (ay, au) = _figure(2, figsize)
    for i, (r, lab) in enumerate(zip(results, labels)):
        if metric:
            lab = f"{lab} ({metric.upper()} {np.asarray(getattr(r, metric))[output]:.3e})"
        ay.plot(r.t, r.y[:, output], color=f"C{i}", label=lab)
        au.plot(r.t, r.u[:, 0], color=f"C{i}")
    ay.axhline(0, color="0.6", lw=0.6)
    ay.set_ylabel(f"$e_{{{output + 1}}}$ = y")
    ay.legend(loc="best", fontsize="small")
    au.set_ylabel("u")
    au.set_xlabel("t [s]")
    for a in (ay, au):
        a.grid(True, alpha=0.3)
    if title is None:
        cases = {getattr(r, "case", None) for r in results}
        title = f"d: {cases.pop()}" if len(cases) == 1 and None not in cases else "adrc: comparison"
    fig.suptitle(title)
    return fig


def bode(analysis, *, w=None, channel=0, title=None, figsize=(7, 6)):
    """Bode plot of a loop analysis at the plant input: |l|, |S| and |T| in dB
    above, the phase of l below, with the summary gain and phase crossovers
    marked.

    Parameters
    ----------
    analysis : adrc.LoopAnalysis or adrc.CaseAnalysis
        A case draws its continuous loop and, if there is one, its sampled loop.
    w : array_like, optional
        Frequencies [rad/s]; default each loop's own grid.
    channel : int
        The plant input: l is the loop-at-a-time gain 1/[S]_ii - 1 (L itself
        for one input), as in ``analysis.input[channel]``.
    title : str, optional
    figsize : (float, float)

    Returns
    -------
    matplotlib.figure.Figure
    """
    if hasattr(analysis, "continuous"):
        loops = [analysis.continuous] + ([analysis.sampled] if analysis.sampled is not None else [])
        title = analysis.name if title is None else title
    elif hasattr(analysis, "sensitivity"):
        loops = [analysis]
    else:
        raise TypeError(f"bode: expected an adrc.LoopAnalysis or CaseAnalysis, got {type(analysis).__name__}")
    fig, (am, ap) = _figure(2, figsize)
    for i, a in enumerate(loops):
        ww = np.asarray(a.grid if w is None else w, dtype=float)
        S = a.sensitivity(ww)[:, channel, channel]
        l = a.loop(ww)[:, 0, 0] if a.systems.m == 1 else 1 / S - 1
        tag = f"sampled, Ts = {a.Ts:g} s" if a.sampled else "continuous"
        for y, style, name in ((l, "-", "l"), (S, "--", "S"), (1 - S, ":", "T")):
            am.semilogx(ww, 20 * np.log10(np.abs(y)), color=f"C{i}", ls=style, label=f"|{name}| ({tag})")
        ap.semilogx(ww, np.degrees(np.unwrap(np.angle(l))), color=f"C{i}", label=tag)
        m = a.input[channel]
        if np.isfinite(m.pm_frequency):
            am.axvline(m.pm_frequency, color=f"C{i}", lw=0.6, alpha=0.6)
        if np.isfinite(m.gm_frequency):
            ap.axvline(m.gm_frequency, color=f"C{i}", lw=0.6, alpha=0.6)
    am.axhline(0, color="0.6", lw=0.6)
    ap.axhline(-180, color="0.6", lw=0.6)
    am.set_ylabel("magnitude [dB]")
    ap.set_ylabel("phase of l [deg]")
    ap.set_xlabel("w [rad/s]")
    am.legend(loc="best", fontsize="small")
    for ax in (am, ap):
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(title if title is not None else "adrc: loop at the plant input")
    return fig


def pareto(result, ax=None, *, title=None, figsize=(6.5, 5)):
    """A Pareto front (:func:`adrc.pareto`): every candidate in grey, the front
    as a line through its points, the knee marked.

    Parameters
    ----------
    result : adrc.ParetoResult
    ax : matplotlib.axes.Axes, optional
        Draw here (a 3-D Axes for 3 objectives); default a new Figure's.
    title : str, optional
        Default: the scenario, and how many candidates are on the front.
    figsize : (float, float)
        Of the new Figure.

    Returns
    -------
    matplotlib.axes.Axes
        Its collections, in order: the candidates, the front's points, the
        knee. Axis labels: the objectives' columns (", maximized" appended
        to a maximized one). 3 objectives: a 3-D scatter, the front without
        a line.
    """
    if not hasattr(result, "front") or not hasattr(result, "objectives"):
        raise TypeError(f"pareto: expected an adrc.ParetoResult, got {type(result).__name__}")
    k = len(result.columns)
    if ax is None:
        from matplotlib.figure import Figure
        fig = Figure(figsize=figsize, layout="constrained")
        ax = fig.add_subplot(projection="3d" if k == 3 else None)
    elif k == 3 and getattr(ax, "name", "") != "3d":
        raise ValueError("pareto: 3 objectives need a 3-D Axes (projection='3d')")
    cand, front = result.values("candidates"), result.values("front")
    knee = front[result.knee_index]
    ax.scatter(*cand.T, s=12, color="0.7", label=f"candidates ({len(cand)})")
    if k == 2:
        ax.plot(front[:, 0], front[:, 1], color="C0", lw=1.2, zorder=2)
    ax.scatter(*front.T, s=24, color="C0", zorder=3, label=f"front ({len(front)})")
    ax.scatter(*([v] for v in knee), s=160, marker="*", color="C3", zorder=4, label=f"knee (row {result.knee})")
    labels = [c + (", maximized" if s == "maximize" else "") for c, s in result.objectives]
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    if k == 3:
        ax.set_zlabel(labels[2])
    else:
        ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    if title is None:
        name = result.table.meta.get("scenario", "")
        title = f"{name + ': ' if name else ''}Pareto front, {len(front)} of {len(cand)} candidates"
    ax.set_title(title)
    return ax
