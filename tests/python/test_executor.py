"""adrc.sweep(..., executor=...): chunks on a concurrent.futures executor and
on a real dask.distributed LocalCluster of two worker processes.

The reference is the sweep run in this process: the chunked table must be
byte for byte its JSON (and CSV). A worker that dies (os._exit in the task)
loses only what it ran; the IncompleteRun names the missing points and a
call with resume= completes them to the same bytes.
"""
import concurrent.futures as cf
import os
import re

import pytest

import adrc
from adrc import _executor

GAMMA22 = "compensator.Gamma[diag(1,10)].value[1][1]"
VARY = {GAMMA22: "0..100:4", "observer.bandwidth": "100..1000:3:log"}  # 12 points
OPTIONS = {"case": "diag(1,10)", "disturbance": "sin"}

# Debian's distributed 2022.12 on tornado 6.2
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")


@pytest.fixture(scope="module")
def text(scenarios):
    """The case study, shorter: T = 2 s at h = 1 ms (a small sweep, a few ms a point)."""
    t = (scenarios / "paper_case_study.toml").read_text()
    for a, b in (("T = 10.0", "T = 2.0"), ("h = 1e-4", "h = 1e-3"), ("record_every = 10", "record_every = 0"),
                 ("poles = [-400.0, -400.0, -400.0]", "bandwidth = 400.0")):
        t, n = re.subn(rf"^{re.escape(a)}(?=\s|$)", lambda m: b, t, flags=re.M)  # the key, not a comment
        assert n == 1, a
    return t


@pytest.fixture(scope="module")
def whole(text):
    t = adrc.sweep(text, VARY, jobs=1, source="case.toml", **OPTIONS)
    assert len(t) == 12 and t.meta["points"] == 12 and t.ok().all()
    return t


def run(text, **kw):
    return adrc.sweep(text, VARY, source="case.toml", **OPTIONS, **kw)


def assert_same(t, whole):
    assert t.to_json() == whole.to_json()
    assert t.to_csv() == whole.to_csv()


def test_process_pool_equals_the_run_in_process(text, whole, tmp_path):
    path = tmp_path / "case.toml"
    path.write_text(text)
    with cf.ProcessPoolExecutor(2) as ex:
        assert_same(run(text, executor=ex, chunk_size=5), whole)  # [0, 5), [5, 10), [10, 12)
        assert_same(run(text, executor=ex), whole)                 # the default chunks
        assert_same(run(path, executor=ex, chunk_size=100), whole)  # one chunk; a file's text travels
    with cf.ThreadPoolExecutor(2) as ex:
        assert_same(run(text, executor=ex, chunk_size=1, jobs=2), whole)


class KillingPool(cf.ProcessPoolExecutor):
    """A pool whose task for the chunk starting at `kill` kills its worker process."""

    def __init__(self, kill, **kw):
        super().__init__(**kw)
        self.kill = kill

    def submit(self, fn, *args, **kw):
        if fn is _executor.run_chunk and args[-2] == self.kill:
            return super().submit(os._exit, 3)
        return super().submit(fn, *args, **kw)


def test_a_dead_process_loses_only_unfinished_chunks_and_resume_completes(text, whole):
    # One worker, chunks in order: [0, 3), [3, 6), [6, 9) finish, [9, 12) kills it.
    with KillingPool(9, max_workers=1) as ex:
        with pytest.raises(adrc.IncompleteRun, match=r"3 of 12 points missing: \[9, 12\)") as e:
            run(text, executor=ex, chunk_size=3)
    err = e.value
    assert isinstance(err, RuntimeError) and err.points == 12
    assert err.missing == [(9, 12)] and err.completed == [(0, 3), (3, 6), (6, 9)]
    assert [(r, type(x).__name__) for r, x in err.errors] == [((9, 12), "BrokenProcessPool")]
    assert [c.meta["first"] for c in err.chunks] == [0, 3, 6] and sum(len(c) for c in err.chunks) == 9
    # a dead worker in the middle of two: a ProcessPoolExecutor is broken then,
    # every chunk not finished is lost, and named
    with KillingPool(4, max_workers=2) as ex:
        with pytest.raises(adrc.IncompleteRun) as e2:
            run(text, executor=ex, chunk_size=2)
    m = e2.value
    assert (4, 6) in [r for r, _ in m.errors]
    assert sorted(m.completed + [r for r, _ in m.errors]) == [(k, k + 2) for k in range(0, 12, 2)]
    assert _executor._missing(12, m.completed) == m.missing
    # resume: only the missing points run, on any executor and chunk size, or here
    with cf.ProcessPoolExecutor(2) as ex:
        submitted = []
        orig = ex.submit
        ex.submit = lambda fn, *a, **k: submitted.append(a[-2:]) or orig(fn, *a, **k)
        assert_same(run(text, executor=ex, chunk_size=2, resume=err), whole)
    assert submitted == [(9, 11), (11, 12)]
    assert_same(run(text, resume=m), whole)
    # the resumed call must be the same one
    with pytest.raises(ValueError, match="another call"):
        adrc.sweep(text, VARY, source="case.toml", case="diag(1,10)", resume=err)
    with pytest.raises(TypeError, match="resume must be"):
        run(text, resume=[(9, 12)])


def test_bad_input(text):
    with cf.ThreadPoolExecutor(1) as ex:
        with pytest.raises(ValueError, match=r"chunk_size = 0: expected >= 1"):
            run(text, executor=ex, chunk_size=0)
        with pytest.raises(ValueError, match=r"chunk_size = -3"):
            run(text, executor=ex, chunk_size=-3)
        with pytest.raises(TypeError, match="chunk_size must be an int"):
            run(text, executor=ex, chunk_size=2.5)
        with pytest.raises(ValueError, match="first= and last="):
            run(text, executor=ex, first=2)
        # the scenario's errors come before anything is submitted
        with pytest.raises(adrc.ScenarioError, match="unknown path"):
            adrc.sweep(text, {"lq.Q[7][0]": [1, 2]}, executor=ex)
    with pytest.raises(TypeError, match="executor must be a concurrent.futures.Executor .* got object"):
        run(text, executor=object())
    with pytest.raises(TypeError, match="executor must be .* got function"):
        run(text, executor=lambda f: f())
    with pytest.raises(TypeError, match="chunk_size= needs executor="):
        run(text, chunk_size=4)


# ------------------------------------------------------------------ Dask

@pytest.fixture(scope="module")
def cluster():
    """Two single-threaded worker processes (they import adrc through the inherited PYTHONPATH).

    No retries (allowed-failures 0) and one task at a time per worker
    (worker-saturation 1.0), so that a dead worker fails exactly the task it ran.
    """
    distributed = pytest.importorskip("distributed")
    import dask
    with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                          "distributed.scheduler.worker-saturation": 1.0}):
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      dashboard_address=":0") as c:
            yield c


def test_dask_local_cluster_equals_the_run_in_process(cluster, text, whole):
    import distributed
    with distributed.Client(cluster) as client:
        pids = set(client.run(os.getpid).values())
        assert len(pids) == 2 and os.getpid() not in pids
        assert_same(run(text, executor=client, chunk_size=3), whole)
        assert_same(run(text, executor=client), whole)


def test_dask_dead_worker_loses_only_its_chunk(cluster, text, whole):
    import distributed

    class KillingClient(distributed.Client):
        def submit(self, fn, *args, **kw):
            if fn is _executor.run_chunk and args[-2] == 6:
                return super().submit(os._exit, 3, **kw)
            return super().submit(fn, *args, **kw)

    with KillingClient(cluster) as client:
        with pytest.raises(adrc.IncompleteRun, match=r"of 12 points missing") as e:
            run(text, executor=client, chunk_size=3)
    err = e.value
    # The killed chunk is lost, and so is any chunk the dying worker held at
    # that moment (allowed-failures 0; which ones depends on the scheduling);
    # the others are kept.
    lost = {r for r, _ in err.errors}
    assert (6, 9) in lost and all(type(x).__name__ == "KilledWorker" for _, x in err.errors)
    assert sorted(list(lost) + list(err.completed)) == [(0, 3), (3, 6), (6, 9), (9, 12)]
    with distributed.Client(cluster) as client:
        client.wait_for_workers(2, timeout=60)  # the nanny restarted the dead one
        assert_same(run(text, executor=client, resume=err), whole)
