"""ElbowFatigue.fmu (the fatigable elbow of Michaud et al. 2023) through fmpy and libcosimpy: it
validates, a held dumbbell at 50 deg fatigues the muscles until task_failed, and the two hosts
agree to the last bit.

Package it first: `cargo run --release -p fmu-build -- --model elbow` (scripts/test.sh does).
"""

import os
import pathlib

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

REPO = pathlib.Path(__file__).resolve().parents[2]
MUSCLES = ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA", "BRD"]


@pytest.fixture(scope="module")
def elbow_fmu() -> str:
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    path = target / "fmu" / "ElbowFatigue.fmu"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: build it with "
                    "`cargo run --release -p fmu-build -- --model elbow`")
    return str(path)


def test_validates_and_has_the_interface(elbow_fmu):
    assert validate_fmu(elbow_fmu) == []
    md = read_model_description(elbow_fmu, validate=True, validate_variable_names=True,
                                validate_model_structure=True)
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["hand_load.mass"].causality == "input"
    assert by_name["elbow.angle_target"].causality == "input"
    assert by_name["task_failed"].type == "Boolean"
    for m in MUSCLES:
        for q in ("force", "activation", "MA", "MR", "MF"):
            assert by_name[f"{m}.{q}"].causality == "output"


def test_a_held_dumbbell_fatigues_until_the_task_fails(elbow_fmu):
    # 15.378 kg: 65 % of the calibrated 7M's MVC at 50 deg less the arm's weight (docs/elbow.md).
    mf = [f"{m}.MF" for m in MUSCLES]
    r = simulate_fmu(elbow_fmu, stop_time=60.0, step_size=0.01, output_interval=0.01,
                     start_values={"hand_load.mass": 15.378},
                     output=["elbow.moment_required", "elbow.moment_available", "task_failed"] + mf)
    fatigue = sum(r[n] for n in mf)
    assert np.all(np.diff(fatigue) >= -1e-12) and fatigue[-1] > fatigue[0] + 0.5
    assert np.all(np.diff(r["elbow.moment_available"]) <= 1e-12)
    failed = r["task_failed"].astype(bool)
    t_fail = r["time"][np.argmax(failed)]
    assert failed.any() and not failed[0]
    # tests/fmi_elbow.rs: static_hold fails at 43.29 s with this dumbbell.
    assert abs(t_fail - 43.29) < 0.05, t_fail
    k = np.argmax(failed)
    assert r["elbow.moment_available"][k] < r["elbow.moment_required"][k]


def test_libcosim_and_fmpy_agree_on_the_held_dumbbell(elbow_fmu):
    """libcosimpy (FMI Library, a second importer): the same numbers as fmpy at 30 s and 60 s."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    md = read_model_description(elbow_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    execution = CosimExecution.from_step_size(step_size=int(round(0.01 * 1e9)))
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=elbow_fmu,
                                                                  instance_name="elbow"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    execution.real_initial_value(slave_index=index, variable_reference=vr["hand_load.mass"],
                                 value=15.378)
    samples = {}
    for t in (30.0, 60.0):
        assert execution.simulate_until(target_time=int(round(t * 1e9)))
        samples[t] = observer.last_real_values(slave_index=index,
                                               variable_references=[vr[n] for n in names])
    failed = observer.last_boolean_values(slave_index=index,
                                          variable_references=[vr["task_failed"]])[0]
    r = simulate_fmu(elbow_fmu, stop_time=60.0, step_size=0.01, output_interval=0.01,
                     start_values={"hand_load.mass": 15.378}, output=names + ["task_failed"])
    for t in (30.0, 60.0):
        row = int(np.argmin(np.abs(r["time"] - t)))
        np.testing.assert_array_equal(np.array(samples[t]), np.array([r[n][row] for n in names]),
                                      err_msg=f"t = {t} s")
    assert bool(failed) and bool(r["task_failed"][-1])
