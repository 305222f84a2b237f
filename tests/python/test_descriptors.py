"""One name per quantity (docs/architecture.md): the loop analysis's
descriptor table (C++ design::kLoopOutputs, through _adrc.loop_output_table)
names the attributes of adrc.analyze's results, the keys of its to_dict(),
and the loop columns of adrc.sweep's table; the study kinds of the C++
registry are the Python executor's."""

import adrc
from adrc import _adrc


def test_the_loop_outputs_name_the_analysis_attributes_keys_and_sweep_columns(scenarios):
    table = _adrc.loop_output_table()
    names = [d["name"] for d in table]
    assert len(names) == len(set(names)) >= 15
    assert {d["of"] for d in table} == {"loop", "input"}
    assert {d["better"] for d in table} <= {"lower", "higher", "magnitude", "none"}
    metric_names = {m["name"] for m in _adrc.metric_table()}
    assert not metric_names & set(names)

    [case] = adrc.analyze(scenarios / "paper_case_study_sampled.toml", case="diag(1,10)")
    for loop in (case.continuous, case.sampled):
        d = loop.to_dict()
        for entry in table:
            name = entry["name"]
            if entry["of"] == "input":
                assert hasattr(loop.input[0], name), name
                assert name in d["input_margins"][0], name
            else:
                assert hasattr(loop, name), name
                assert name in d or (entry["sampled_only"] and not loop.sampled), name

    result = adrc.sweep(scenarios / "paper_case_study.toml", vary={"lq.R[0][0]": [100.0]}, case="diag(1,10)",
                        simulation=False)
    loop_columns = [c for c in result.columns if c in names or c == "stable_continuous"]
    assert loop_columns == names  # one input: plain names, in the table's order
