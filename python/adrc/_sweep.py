"""Parameter sweeps (``adrc sweep``): :func:`sweep`.

The study kind "sweep" (C++ ``adrc::studies::run_sweep``,
include/adrc/studies/sweep.hpp) run as :func:`adrc.study` runs any kind,
with its axes given as a dict of specs or numpy sequences; the table is a
:class:`adrc.SweepResult` (_table.py); docs/sweeps.md.
"""
import numpy as _np

from . import _adrc
from . import _study
from ._table import SweepResult


def _axes(vary):
    """The kernel's vary parameter: "KEY=SPEC" per axis (numbers written so that they read back exactly)."""
    axes = []
    for key, spec in vary.items():
        if isinstance(spec, str):
            k, values, s = _adrc.parse_vary(f"{key}={spec}")
        else:
            values = [float(v) for v in _np.atleast_1d(_np.asarray(spec, dtype=float))]
            if not values:
                raise ValueError(f"vary[{key!r}]: no values")
            if any(v != v for v in values):
                raise ValueError(f"vary[{key!r}]: NaN is not a value")
            k, s = key, ",".join(repr(v) for v in values)
            _adrc.parse_vary(f"{key}=0")  # the path's syntax
        axes.append(f"{k}={s}")
    return axes


def sweep(scenario, vary=None, *, combine="product", case=None, disturbance=None, analysis=True,
          simulation=True, jobs=0, first=0, last=None, cache=None, source=None, executor=None, chunk_size=None,
          resume=None):
    """Run a scenario at every point of a sweep, as ``adrc sweep FILE --vary KEY=SPEC ...``.

    Parameters
    ----------
    scenario : path or str
        A scenario file, or its TOML text (a str holding a newline).
    vary : dict, optional
        ``{path: spec}``: a numeric path of the file (``"lq.R[0][0]"``,
        ``"compensator.Gamma[diag(1,10)].value[1][1]"``) and its values, either
        the CLI's spec (``"1..1000:4:log"``, ``"0..100:11"``, ``"1,2,5"``) or a
        sequence of numbers. Default: the file's ``[sweep]`` table.
    combine : {"product", "zip"}
    case, disturbance : str, optional
        Only this Gamma case, only this disturbance case.
    analysis, simulation : bool
        The loop columns (margins, peaks, noise gains) and the metric columns.
    jobs : int
        Threads; 0: all cores. The table does not depend on it. With an
        ``executor``, the threads of each task, and 0 means 1 (the
        executor's workers are the parallelism).
    first, last : int, optional
        Only the points [first, last) (a shard). Not with ``executor`` or
        ``resume``, which run the whole sweep.
    cache : path, optional
        A folder of finished points (``adrc sweep --cache``): a re-run reads
        them instead of computing them; the table is the same.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Run the points in chunks on it (a ``ProcessPoolExecutor``, a Dask
        cluster's ``Client``, ...). A task carries the scenario's text, the
        options and a point range, and returns the chunk's table as JSON text
        (no native object is pickled; workers must be able to
        ``import adrc``). The chunks are merged as ``adrc merge`` does: the
        table is byte for byte that of the run in this process.
    chunk_size : int, optional
        Points per task (>= 1); default about 8 tasks per worker.
    resume : IncompleteRun, optional
        The exception of an earlier call with the same scenario and options
        whose chunks did not all finish: only its missing points run (on
        ``executor``, or here without one).

    Returns
    -------
    SweepResult

    Raises
    ------
    ScenarioError
        An unknown path (the message lists the paths that exist), a bad spec, an
        unknown case or disturbance: before anything runs. A point that fails
        is a row with its ``status`` and ``reason``, not an exception.
    IncompleteRun
        With ``executor``: some chunks failed (a worker died, ...). It lists
        the missing points and keeps the finished chunks; pass it as
        ``resume=`` to compute only the missing points. A dead process
        breaks a ``ProcessPoolExecutor`` (every chunk not finished is lost,
        resume on a new one); Dask reschedules the chunks of a dead worker
        and gives up on a chunk only after it killed
        ``distributed.scheduler.allowed-failures`` + 1 workers.
    KeyboardInterrupt
        Ctrl-C stops the sweep (and cancels an executor's pending tasks).

    Examples
    --------
    >>> from concurrent.futures import ProcessPoolExecutor
    >>> with ProcessPoolExecutor(2) as ex:                      # doctest: +SKIP
    ...     t = adrc.sweep("case.toml", {"observer.bandwidth": "100..1000:40:log"}, executor=ex)
    >>> from dask.distributed import Client                     # doctest: +SKIP
    >>> t = adrc.sweep("case.toml", executor=Client("tcp://scheduler:8786"), chunk_size=20)
    """
    params = _study.kind_parameters("sweep", {"combine": combine, "vary": _axes(vary) if vary else None})
    return _study.run("sweep", scenario, params, case=case, disturbance=disturbance, analysis=analysis,
                      simulation=simulation, jobs=jobs, first=first, last=last, cache=cache, source=source,
                      executor=executor, chunk_size=chunk_size, resume=resume,
                      result=lambda t, **_: SweepResult(t))
