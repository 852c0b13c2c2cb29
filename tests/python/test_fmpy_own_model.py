"""A user's own model as an FMU (docs/own-model.md): Arm26Hold.fmu, packaged from
data/arm26/arm26.osim with examples/own-model/arm26.toml, validates with fmpy, and a short fmpy
simulation of a held dumbbell fatigues the muscles, keeps the required moment, and fails sooner
with a heavier dumbbell.

Package it first: `cargo run --release -p fmu-build -- --osim data/arm26/arm26.osim --config
examples/own-model/arm26.toml` (scripts/test.sh does).
"""

import math
import os
import pathlib

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

REPO = pathlib.Path(__file__).resolve().parents[2]
MUSCLES = ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"]


@pytest.fixture(scope="module")
def task_fmu() -> str:
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    path = target / "fmu" / "Arm26Hold.fmu"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: build it with `cargo run --release -p fmu-build -- "
                    "--osim data/arm26/arm26.osim --config examples/own-model/arm26.toml`")
    return str(path)


def test_validates_and_has_the_configs_interface(task_fmu):
    assert validate_fmu(task_fmu) == []
    md = read_model_description(task_fmu, validate=True, validate_variable_names=True,
                                validate_model_structure=True)
    assert md.coSimulation.modelIdentifier == "Arm26Hold"
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["r_elbow_flex.angle_target"].causality == "input"
    assert by_name["dumbbell.mass"].causality == "input"
    assert float(by_name["dumbbell.mass"].max) == 20.0
    assert by_name["task_failed"].type == "Boolean"
    for m in MUSCLES:
        for q in ("force", "activation", "MA", "MR", "MF"):
            assert by_name[f"{m}.{q}"].causality == "output"


def hold(task_fmu, mass, stop_time):
    mf = [f"{m}.MF" for m in MUSCLES]
    r = simulate_fmu(task_fmu, stop_time=stop_time, step_size=0.1, output_interval=0.1,
                     start_values={"dumbbell.mass": mass,
                                   "r_elbow_flex.angle_target": math.pi / 2},
                     output=["r_elbow_flex.moment_required", "r_elbow_flex.moment_reserve",
                             "task_failed"] + mf)
    return r, sum(r[n] for n in mf)


def test_a_held_dumbbell_fatigues_and_a_heavier_one_fails_sooner(task_fmu):
    light, fatigue = hold(task_fmu, 6.0, 300.0)
    heavy, _ = hold(task_fmu, 9.0, 300.0)
    assert np.all(np.diff(fatigue) >= -1e-12) and fatigue[-1] > fatigue[0] + 0.5
    required = light["r_elbow_flex.moment_required"]
    assert np.ptp(required) == 0.0 and required[0] > 0.0
    t = {}
    for name, r in (("light", light), ("heavy", heavy)):
        failed = r["task_failed"].astype(bool)
        assert failed.any() and not failed[0], name
        k = int(np.argmax(failed))
        t[name] = r["time"][k]
        tau = r["r_elbow_flex.moment_required"][0]
        assert abs(r["r_elbow_flex.moment_reserve"][k]) > 1e-3 * tau
        assert np.all(np.abs(r["r_elbow_flex.moment_reserve"][:k]) < 1e-3 * tau)
    assert t["heavy"] < t["light"], t
