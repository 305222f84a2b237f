"""adrc.robust and adrc.worst_case (docs/robustness.md).

Independent references: the report's statistics against numpy.percentile,
numpy.mean and scipy.stats.spearmanr on the table's own columns; the table
and the report against the CLI's (`adrc robust --table`, `--json`); the
chunked runs (a process pool, a dask LocalCluster of two workers) against
the in-process table byte for byte.
"""
import concurrent.futures as cf
import json
import math
import os
import subprocess

import numpy as np
import pytest

import adrc
from conftest import short_robust_case_study

OPTIONS = {"case": "diag(1,10)", "disturbance": "sin"}

pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")


@pytest.fixture(scope="module")
def text(scenarios):
    """The robust case study, shorter: T = 2 s, 24 samples."""
    t = short_robust_case_study(scenarios, 2.0, 24)
    return t


@pytest.fixture(scope="module")
def whole(text):
    r = adrc.robust(text, jobs=1, source="robust.toml", **OPTIONS)
    assert len(r) == 24 and r.meta["points"] == 24 and r.meta["method"] == "lhs"
    return r


def test_statistics_match_numpy_and_scipy(whole):
    from scipy import stats
    g = whole.group("diag(1,10)", "sin")
    b = whole["simulation.plant.b"]
    for col in ("iae", "max_abs_u", "disk_margin", "Ms"):
        v = whole[col]
        s = g["columns"][col]
        assert s["n"] == len(v)
        # a sum of 24 numbers, and one interpolation: a few ulps
        assert s["mean"] == pytest.approx(np.mean(v), rel=1e-14)
        for key, q in (("p5", 5), ("p50", 50), ("p95", 95)):
            assert s[key] == pytest.approx(np.percentile(v, q), rel=1e-14), key
        rho = stats.spearmanr(b, v).correlation
        assert s["rank_correlation"]["simulation.plant.b"] == pytest.approx(rho, abs=1e-12)
    assert g["columns"]["iae"]["worst"] == np.max(whole["iae"])
    assert g["columns"]["disk_margin"]["worst"] == np.min(whole["disk_margin"])
    k = int(g["columns"]["iae"]["worst_sample"])
    assert whole["iae"][k] == np.max(whole["iae"]) and whole["simulation.plant.b"][k] == np.min(b)
    assert g["p_unstable"] == 0 and g["p_diverged"] == 0


def test_equals_the_cli(text, whole, tmp_path):
    f = tmp_path / "robust.toml"
    f.write_text(text)
    table = tmp_path / "t.json"
    p = subprocess.run([os.environ["ADRC_CLI"], "robust", str(f), "--case", "diag(1,10)", "--disturbance", "sin",
                        "-q", "--json", "--table", str(table)], capture_output=True, text=True, check=True)
    mine = adrc.robust(str(f), jobs=2, **OPTIONS)
    assert mine._table.to_json() == table.read_text()
    cli = json.loads(p.stdout)
    assert json.dumps(cli, sort_keys=True) == json.dumps(json.loads(adrc._adrc.study_report("robust", mine._table, "{}")[1]),
                                                          sort_keys=True)


def test_process_pool_equals_in_process(text, whole):
    with cf.ProcessPoolExecutor(2) as ex:
        r = adrc.robust(text, executor=ex, chunk_size=5, source="robust.toml", **OPTIONS)
    assert isinstance(r, adrc.RobustResult)
    assert r._table.to_json() == whole._table.to_json()


def test_dask_local_cluster_equals_in_process(text, whole):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with distributed.Client(c) as client:
            r = adrc.robust(text, executor=client, chunk_size=6, source="robust.toml", **OPTIONS)
    assert r._table.to_json() == whole._table.to_json()


def test_shards_and_cache(text, whole, tmp_path):
    parts = [adrc.robust(text, first=a, last=b, source="robust.toml", **OPTIONS) for a, b in ((0, 10), (10, 24))]
    merged = adrc._adrc.merge_tables([p._table for p in parts], ["a", "b"], 0)
    assert merged.to_json() == whole._table.to_json()
    cached = adrc.robust(text, cache=tmp_path / "cache", source="robust.toml", **OPTIONS)
    again = adrc.robust(text, cache=tmp_path / "cache", source="robust.toml", **OPTIONS)
    assert cached._table.to_json() == whole._table.to_json() == again._table.to_json()
    assert len(list((tmp_path / "cache").rglob("*.json"))) == 24


def test_worst_case_at_the_edge(text, whole):
    w = adrc.worst_case(text, "iae", monte_carlo=whole, source="robust.toml", **OPTIONS)
    # IAE falls as b rises (rank correlation -1 above): the worst plant is b = 8
    assert w["parameters"]["simulation.plant.b"] == pytest.approx(8.0, abs=5e-3)
    assert w["value"] >= whole.group("diag(1,10)", "sin")["columns"]["iae"]["worst"]
    assert w["monte_carlo"]["worse_by"] >= 0
    assert w["status"] == "ok"


def test_bad_input(text):
    with pytest.raises(adrc.ScenarioError, match="no \\[uncertainty\\] table"):
        adrc.robust(text.split("[uncertainty]")[0])
    with pytest.raises(adrc.ScenarioError, match='--method "halton"'):
        adrc.robust(text, method="halton")
    with pytest.raises(adrc.ScenarioError, match="4 Gamma cases"):
        adrc.worst_case(text, "iae")
    with pytest.raises(adrc.TableError, match='"bogus" is not a numeric column'):
        adrc.worst_case(text, "bogus", **OPTIONS)
    with pytest.raises(TypeError, match="chunk_size= needs executor="):
        adrc.robust(text, chunk_size=3)
    with pytest.raises(ValueError, match="jobs = -1"):
        adrc.robust(text, jobs=-1)
