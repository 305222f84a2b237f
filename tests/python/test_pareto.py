"""adrc.pareto: the front of a result table, as ``adrc pareto``.

Independent values: the candidates and the non-dominated set recomputed by
brute force in numpy (O(n^2) over the candidates), the 2-objective knee from
its definition (least sum of the objectives normalized over the front), and
the CLI's own ``--json`` of the same table (equal after parsing).
"""
import collections
import json
import subprocess

import numpy as np
import pytest

import adrc

GAMMA22 = "compensator.Gamma[diag(1,10)].value[1][1]"


@pytest.fixture(scope="module")
def table(scenarios, tmp_path_factory):
    """The case study (h = 1e-3, T = 2) over Gamma_22 and R, every case; R = -1 fails to design."""
    text = (scenarios / "paper_case_study.toml").read_text().replace("h = 1e-4", "h = 1e-3")
    t = adrc.sweep(text.replace("T = 10.0", "T = 2.0"), {GAMMA22: "0..100:6", "lq.R[0][0]": [-1, 1, 10, 100, 1000]})
    csv = tmp_path_factory.mktemp("pareto") / "t.csv"
    t.to_csv(csv)
    return adrc.read_table(csv)  # .source: the file, for the CLI


def brute_front(F):
    """Indices of the rows of F (n, k), minimized, that no other row dominates."""
    no_worse = (F[:, None, :] <= F[None, :, :]).all(axis=2)  # [a, b]: a no worse than b everywhere
    better = (F[:, None, :] < F[None, :, :]).any(axis=2)
    dominated = (no_worse & better).any(axis=0)
    return np.flatnonzero(~dominated)


def candidates(t, columns, ok_where):
    F = np.column_stack([t[c] for c in columns])
    mask = (t["status"] == "ok") & ok_where & ~np.isnan(F).any(axis=1)
    return np.flatnonzero(mask)


def test_front_is_the_non_dominated_set(table):
    r = adrc.pareto(table, ["iae", "int_u2"], subject_to="disk_margin >= 1.1", where="disturbance == sin")
    where = table["disturbance"] == "sin"
    cand = candidates(table, ["iae", "int_u2"], where & (table["disk_margin"] >= 1.1))
    np.testing.assert_array_equal(r.candidates, cand)
    F = np.column_stack([table["iae"][cand], table["int_u2"][cand]])
    front = cand[brute_front(F)]
    assert sorted(r.front) == sorted(front)
    # sorted lexicographically by the objectives
    assert [tuple(v) for v in r.values()] == sorted(tuple(v) for v in r.values())
    np.testing.assert_array_equal(r.dominated, np.setdiff1d(cand, front))
    # the knee: least sum of the objectives normalized to [0, 1] over the front
    V = r.values()
    N = (V - V.min(axis=0)) / np.where(np.ptp(V, axis=0) > 0, np.ptp(V, axis=0), 1)
    assert len(V) > 2 and r.knee == r.front[int(np.argmin(N.sum(axis=1)))] == r.front[r.knee_index]
    # rejected, by reason: the first that applies
    not_ok = table["status"] != "ok"
    assert r.rejected["not_ok"] == not_ok.sum() > 0
    assert r.rejected["where"] == (~not_ok & ~where).sum()
    assert r.rejected["subject_to"] == (~not_ok & where & ~(table["disk_margin"] >= 1.1)).sum() > 0
    assert r.rejected["total"] == len(table) - len(cand) == len(r.rejected_rows)
    assert r.objectives == [("iae", "minimize"), ("int_u2", "minimize")]
    reasons = collections.Counter(x[1] for x in r.rejected_rows)
    assert reasons == collections.Counter({"not ok": r.rejected["not_ok"], "--where": r.rejected["where"],
                                           "--subject-to": r.rejected["subject_to"]})


def test_three_objectives_and_max(table):
    r = adrc.pareto(table, "IAE, max:disk_margin, int_u2")  # case-insensitive when unique
    assert r.objectives == [("iae", "minimize"), ("disk_margin", "maximize"), ("int_u2", "minimize")]
    cand = candidates(table, ["iae", "disk_margin", "int_u2"], True)
    np.testing.assert_array_equal(r.candidates, cand)
    F = np.column_stack([table["iae"][cand], -table["disk_margin"][cand], table["int_u2"][cand]])
    assert sorted(r.front) == sorted(cand[brute_front(F)])
    # the knee: nearest the utopia point in the normalized objectives
    V = r.values() * [1, -1, 1]
    N = (V - V.min(axis=0)) / np.where(np.ptp(V, axis=0) > 0, np.ptp(V, axis=0), 1)
    assert r.knee_index == int(np.argmin((N ** 2).sum(axis=1)))


def test_to_dict_is_the_cli_json(table, cli):
    for args, kw in ((["--minimize", "iae,int_u2", "--subject-to", "disk_margin >= 0.5, Ms <= 3",
                       "--where", "disturbance == sin"],
                      dict(minimize="iae,int_u2", subject_to="disk_margin >= 0.5, Ms <= 3", where="disturbance == sin")),
                     (["--minimize", "iae,max:disk_margin,noise_to_u"],
                      dict(minimize=("iae", "max:disk_margin", "noise_to_u")))):
        out = subprocess.run([cli, "pareto", table.source, "--json"] + args, check=True, capture_output=True,
                             text=True).stdout
        for r in (adrc.pareto(table, **kw), adrc.pareto(table.source, **kw)):
            assert r.to_dict() == json.loads(out)


def test_rows_frame_and_values(table):
    r = adrc.pareto(table, "iae,noise_to_u", where="case == \"diag(1,10)\"")
    front = r.rows()
    assert isinstance(front, adrc.SweepResult) and front.names == table.names and len(front) == len(r.front)
    np.testing.assert_array_equal(front["iae"], table["iae"][r.front])
    assert len(r.rows("dominated")) == len(r.dominated) and len(r.rows("rejected")) == r.rejected["total"]
    np.testing.assert_array_equal(r.values("candidates")[:, 1], table["noise_to_u"][r.candidates])
    pytest.importorskip("pandas")
    df = r.front_frame()
    assert list(df.index) == list(r.front) and list(df.columns) == table.names
    assert (df["case"] == "diag(1,10)").all()
    with pytest.raises(ValueError, match="which = 'best'"):
        r.rows("best")


def test_plot(table):
    import adrc.plot
    r = adrc.pareto(table, "iae,int_u2", subject_to="disk_margin >= 0.5")
    ax = adrc.plot.pareto(r)
    sizes = [len(c.get_offsets()) for c in ax.collections]
    assert sizes == [len(r.candidates), len(r.front), 1]
    np.testing.assert_array_equal(ax.collections[2].get_offsets()[0], r.values()[r.knee_index])
    assert len(ax.lines) == 1 and len(ax.lines[0].get_xdata()) == len(r.front)
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("iae", "int_u2")
    r3 = adrc.pareto(table, "iae,max:disk_margin,int_u2")
    ax3 = adrc.plot.pareto(r3)
    assert ax3.name == "3d" and ax3.get_zlabel() == "int_u2" and ax3.get_ylabel() == "disk_margin, maximized"
    with pytest.raises(ValueError, match="3-D Axes"):
        adrc.plot.pareto(r3, ax=ax)


def test_bad_input(table):
    with pytest.raises(adrc.TableError, match='objective "nope": no such column; the numeric columns are: point'):
        adrc.pareto(table, "iae,nope")
    with pytest.raises(adrc.TableError, match='objective "case": a text column'):
        adrc.pareto(table, ["iae", "case"])
    with pytest.raises(adrc.TableError, match='minimize "iae": 1 objective; expected 2 or 3'):
        adrc.pareto(table, "iae")
    with pytest.raises(adrc.TableError, match='subject_to "Ms <== 2": unexpected "=" at 6'):
        adrc.pareto(table, "iae,int_u2", subject_to="Ms <== 2")
    with pytest.raises(adrc.TableError, match='where "nope == 2": unknown column "nope" at 1'):
        adrc.pareto(table, "iae,int_u2", where="nope == 2")
    with pytest.raises(adrc.TableError, match=r'no candidate row: of \d+ rows, \d+ are not ok.*"Ms <= 0" removed'):
        adrc.pareto(table, "iae,int_u2", subject_to="Ms <= 0")
    with pytest.raises(TypeError, match="minimize\\[1\\]"):
        adrc.pareto(table, ["iae", 3])
    with pytest.raises(TypeError, match="results"):
        adrc.pareto(42, "iae,int_u2")
