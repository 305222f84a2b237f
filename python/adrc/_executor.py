"""Studies run in chunks on a ``concurrent.futures.Executor`` or a Dask cluster.

A study whose points are pure functions of (scenario text, options, point
index), as ``adrc sweep``'s are (include/adrc/studies/sweep.hpp), is split into
chunks of points [first, last). A task carries only text and numbers: the
study's kind (a key of :data:`KINDS`, the C++ registry's), the scenario's TOML text, its source
name, the options (plain str, float, bool, int, lists and tuples of them:
adrc._keywords.plain) and the chunk's range. The worker imports adrc, runs the chunk with the same C++
code as the in-process run and returns its table as JSON text
(``ResultTable.to_json``); native objects never cross a process boundary.
The driver reads the chunks back (bit for bit) and merges them with the C++
``studies::merge_tables`` (include/adrc/studies/shard.hpp), so the table is
byte for byte that of the run in one process.

A chunk that fails (its worker died: ``BrokenProcessPool``, Dask's
``KilledWorker``; or any exception) loses only itself: the others are kept and
:class:`IncompleteRun` names the missing points; passing it back as
``resume=`` runs only those.
"""
import concurrent.futures as _cf
import json as _json
import math as _math
import operator as _operator
import sys as _sys
import uuid as _uuid

from . import _adrc
from . import _keywords
from ._table import SweepResult

#: kind -> its description in the C++ registry (include/adrc/report/study_kinds.hpp):
#: name, index, unit, table, what, description, failing and parameters (each
#: a dict: name, type, help, default, report_only). Every kind runs through
#: :func:`table`, in this process as in a worker, which finds it by name.
KINDS = {k["name"]: k for k in _adrc.study_kinds()}

#: The names of the options every study shares (adrc._keywords.STUDY); the others are the kind's parameters.
_SHARED = frozenset(k.name for k in _keywords.STUDY)


def study(kind):
    """The registry's description of a study kind (a key of :data:`KINDS`)."""
    try:
        return KINDS[kind]
    except KeyError:
        raise ValueError(f"unknown study kind {kind!r}; known: {', '.join(sorted(KINDS))}") from None


def parameters(options):
    """The kind's parameters among a study's plain options, as the C++ kernel takes them (JSON text)."""
    return _json.dumps({k: v for k, v in options.items() if k not in _SHARED}, sort_keys=True)


def table(kind, text, source, options, jobs, first, last):
    """The native ResultTable of the points [first, last) of a study (last None: to the end).

    ``options``: the study's plain values (the shared options and the kind's
    parameters); ``jobs``: threads, which the table does not depend on.
    """
    study(kind)
    return _adrc.run_study(kind, text, source, parameters(options),
                           _keywords.study_options(options, jobs, first, last))


def run_chunk(kind, text, source, options, jobs, first, last):
    """The task a worker runs: the points [first, last) of a study, as JSON text."""
    return table(kind, text, source, dict(options), int(jobs), int(first), int(last)).to_json()


class IncompleteRun(RuntimeError):
    """A chunked run of which some chunks failed; the finished ones are kept.

    Attributes
    ----------
    kind : str
        The study ("sweep").
    points : int
        The points of the whole study.
    missing : list of (int, int)
        The point ranges [first, last) not computed, in order, adjacent ones joined.
    completed : list of (int, int)
        The point ranges computed (one per finished chunk), in order.
    errors : list of ((int, int), BaseException)
        Each failed chunk's range and its exception (``BrokenProcessPool``,
        ``KilledWorker``, ...).
    chunks : list of SweepResult
        The finished chunks' tables, in point order (each ``meta`` with its
        ``first`` and ``last``).

    Pass the exception as ``resume=`` to the same call (same scenario and
    options; any executor and chunk size) to compute only the missing points.
    """

    def __init__(self, kind, key, points, texts, errors):
        self.kind = kind
        self._key = key
        self.points = points
        self._texts = dict(sorted(texts.items()))
        self.errors = sorted(errors, key=lambda e: e[0])
        self.completed = list(self._texts)
        self.missing = _missing(points, self.completed)
        n = sum(b - a for a, b in self.missing)
        causes = sorted({f"{type(e).__name__}: {e}" if str(e) else type(e).__name__ for _, e in self.errors})
        super().__init__(
            f"adrc.{kind}: {n} of {points} points missing: {_ranges_text(self.missing)} "
            f"({len(self.errors)} chunk{'s' if len(self.errors) != 1 else ''} failed: {'; '.join(causes)}); "
            f"the other {points - n} are kept: call again with resume=<this exception> to compute only the missing")

    @property
    def chunks(self):
        return [SweepResult(_adrc.read_table(t, _chunk_source(r))) for r, t in self._texts.items()]


def _chunk_source(r):
    return f"points [{r[0]}, {r[1]})"


def _ranges_text(ranges):
    return ", ".join(f"point {a}" if b == a + 1 else f"[{a}, {b})" for a, b in ranges)


def _missing(points, done):
    """The ranges of [0, points) outside the (non-overlapping) ranges done, adjacent ones joined."""
    out, at = [], 0
    for a, b in sorted(done):
        if a > at:
            out.append((at, a))
        at = max(at, b)
    if at < points:
        out.append((at, points))
    return out


def _is_dask_client(x):
    """A dask.distributed.Client, without importing distributed (a Client exists only once it is imported)."""
    d = _sys.modules.get("distributed")
    return d is not None and isinstance(x, d.Client)


def check_executor(executor):
    """TypeError unless executor is None, a concurrent.futures.Executor or a dask.distributed.Client."""
    if executor is None or isinstance(executor, _cf.Executor) or _is_dask_client(executor):
        return
    raise TypeError("executor must be a concurrent.futures.Executor (ProcessPoolExecutor, ...) or a "
                    f"dask.distributed.Client, got {type(executor).__name__}")


def check_chunk_size(chunk_size):
    if chunk_size is None:
        return None
    if isinstance(chunk_size, bool):
        raise TypeError("chunk_size must be an int (points per task), got bool")
    try:
        c = _operator.index(chunk_size)
    except TypeError:
        raise TypeError(f"chunk_size must be an int (points per task), got {type(chunk_size).__name__}") from None
    if c < 1:
        raise ValueError(f"chunk_size = {c}: expected >= 1 (points per task)")
    return c


def _workers(executor):
    if executor is None:
        return 1
    if _is_dask_client(executor):
        try:
            return max(1, sum(executor.nthreads().values()))
        except Exception:  # noqa: BLE001 - a cluster that does not answer yet: a guess is enough
            return 1
    n = getattr(executor, "_max_workers", None)  # ProcessPoolExecutor, ThreadPoolExecutor
    return n if isinstance(n, int) and n > 0 else 1


def _chunks(ranges, size):
    for a, b in ranges:
        for k in range(a, b, size):
            yield k, min(k + size, b)


def run_study(kind, text, source, options, *, jobs, first, last, executor, chunk_size, resume):
    """A study's table: in this process (the points [first, last)), or in chunks on ``executor``.

    The native run of a range is :func:`table`, in this process as in a worker.
    """
    whole = study(kind)["what"]
    if int(jobs) < 0:
        raise ValueError(f"jobs = {jobs}: expected >= 0 (0: all cores)")
    check_executor(executor)
    chunk_size = check_chunk_size(chunk_size)
    if executor is None and resume is None:
        if chunk_size is not None:
            raise TypeError(f"{kind}: chunk_size= needs executor= (or resume=)")
        return table(kind, text, source, options, jobs, first, last)
    if first != 0 or last is not None:
        raise ValueError(f"{kind}: first= and last= choose a shard of one process; executor= and resume= run the "
                         f"whole {whole} in chunks")
    # the points (and every ScenarioError) from an empty range, before anything is submitted
    points = _json.loads(table(kind, text, source, options, 1, 0, 0).meta)["points"]
    jobs = int(jobs) if executor is None or int(jobs) > 0 else 1
    return run_chunked(kind, text, source, options, points, executor, jobs, chunk_size, resume)


def run_chunked(kind, text, source, options, points, executor, jobs=1, chunk_size=None, resume=None):
    """The table (native ResultTable) of a study of `points` points, run in chunks.

    options: the study's options (the table depends on them), as plain
    values; jobs: threads per task (the table does not depend on them).
    executor: a concurrent.futures.Executor, a dask.distributed.Client, or
    None (the chunks run here, one after the other). chunk_size: points per
    task; default about 8 tasks per worker. resume: an IncompleteRun of the
    same call (kind, text, source, options, points), whose finished chunks
    are kept. Raises IncompleteRun when chunks fail; KeyboardInterrupt
    cancels the pending tasks.
    """
    check_executor(executor)
    chunk_size = check_chunk_size(chunk_size)
    key = (kind, text, source, repr(sorted(options.items())), points)
    texts = {}
    if resume is not None:
        if not isinstance(resume, IncompleteRun):
            raise TypeError(f"resume must be the adrc.IncompleteRun of an earlier call, got {type(resume).__name__}")
        if resume._key != key:
            raise ValueError("resume: the IncompleteRun is of another call (a different study, scenario, source, "
                             "options or number of points); resume only the same call")
        texts.update(resume._texts)
    todo = _missing(points, list(texts))
    if chunk_size is None:
        chunk_size = max(1, _math.ceil(points / (8 * _workers(executor))))
    tasks = list(_chunks(todo, chunk_size))
    errors = []
    if executor is None:
        for r in tasks:
            texts[r] = run_chunk(kind, text, source, options, jobs, *r)  # an exception here is the caller's
    elif _is_dask_client(executor):
        _run_dask(executor, (kind, text, source, options, jobs), tasks, texts, errors)
    else:
        _run_futures(executor, (kind, text, source, options, jobs), tasks, texts, errors)
    if errors:
        raise IncompleteRun(kind, key, points, texts, errors) from errors[0][1]
    ranges = sorted(texts)
    tables = [_adrc.read_table(texts[r], _chunk_source(r)) for r in ranges]
    return _adrc.merge_tables(tables, [_chunk_source(r) for r in ranges], points)


def _collect(pending, done_iter, texts, errors, cancel):
    try:
        for f in done_iter:
            r = pending.pop(f)
            try:
                texts[r] = f.result()
            except Exception as e:  # noqa: BLE001 - a lost chunk, reported by IncompleteRun
                errors.append((r, e))
    except BaseException:  # KeyboardInterrupt: cancel what has not run
        cancel(list(pending))
        raise


def _run_futures(executor, args, tasks, texts, errors):
    pending = {}
    for r in tasks:
        try:
            pending[executor.submit(run_chunk, *args, r[0], r[1])] = r
        except Exception as e:  # noqa: BLE001 - a broken or shut-down executor: this chunk and the rest are lost
            errors.extend((t, e) for t in tasks[len(pending):])
            break
    _collect(pending, _cf.as_completed(list(pending)), texts, errors, lambda fs: [f.cancel() for f in fs])


def _run_dask(client, args, tasks, texts, errors):
    # The text goes with each task (a few kB), not scattered once: a scattered
    # future cannot be recomputed, so the death of the workers holding it would
    # fail every chunk still to run.
    import distributed
    token = _uuid.uuid4().hex[:12]
    pending = {}
    for r in tasks:
        f = client.submit(run_chunk, *args, r[0], r[1], pure=False, key=f"adrc-{args[0]}-{r[0]}-{r[1]}-{token}")
        pending[f] = r
    _collect(pending, distributed.as_completed(list(pending)), texts, errors, client.cancel)
