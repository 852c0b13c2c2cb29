"""The Ray sweep example on a local cluster of 2 workers (examples/ray_sweep.py): a 2 x 2 x 1
sweep of posture x helmet mass x peak G with one more FMU parameter fixed, its table equal to a
direct run of `aviator-neck study` in every number, the figure written, and a resumed sweep
that runs only what is missing and reports a bad configuration by name. Ray talks over the
loopback address only."""

import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import REPO

SWEEP = REPO / "examples" / "ray_sweep.py"


@pytest.fixture(scope="module")
def binary():
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    path = target / "release" / "aviator-neck"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: build it with "
                    "`cargo build --release --bin aviator-neck`")
    return str(path)


def sweep(binary, out, *args):
    return subprocess.run(
        [sys.executable, str(SWEEP), "--binary", binary, "--num-cpus", "2", "--out", str(out),
         "--duration", "8", "--peak-g", "9", "--param", "fatigue.fatigue_rate=0.08", *args],
        cwd=REPO, capture_output=True, text=True, timeout=600)


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_a_tiny_sweep_on_two_workers_matches_a_direct_run(binary, tmp_path):
    out = tmp_path / "sweep"
    done = sweep(binary, out, "--posture", "look-ahead,check-6", "--helmet-mass", "1.47,3")
    assert done.returncode == 0, done.stderr
    assert "on 2 CPUs" in done.stderr and "runs per minute" in done.stderr, done.stderr
    assert "[4/4]" in done.stderr, done.stderr
    rows = rows_of(out / "sweep.csv")
    assert len(rows) == 4
    cases = {(r["posture"], float(r["helmet_mass_kg"])) for r in rows}
    assert cases == {(p, m) for p in ("look-ahead", "check-6") for m in (1.47, 3.0)}
    assert all(float(r["peak_g"]) == 9.0 and float(r["fatigue.fatigue_rate"]) == 0.08
               for r in rows)

    # One configuration run directly: every metric equal to the table's, digit for digit.
    direct = subprocess.run(
        [binary, "study", "--posture", "check-6", "--helmet-mass", "3", "--peak-g", "9",
         "--duration", "8", "--param", "fatigue.fatigue_rate=0.08", "--json"],
        capture_output=True, text=True, check=True)
    metrics = json.loads(direct.stdout)
    row = next(r for r in rows if r["posture"] == "check-6" and float(r["helmet_mass_kg"]) == 3)
    metrics["gz_at_1s"], metrics["gz_at_end"] = metrics.pop("gz_compared")
    for name, value in metrics.items():
        cell = row[name]
        if value is None:
            assert cell == "", name
        elif isinstance(value, bool):
            assert cell == str(value).lower(), name
        else:
            assert float(cell) == value, f"{name}: table {cell}, direct run {value}"
    assert float(row["wall_s"]) > 0.0 and row["node"]

    # What the table shows: a heavier helmet compresses C7-T1 more per G in both postures.
    per_g = {(r["posture"], float(r["helmet_mass_kg"])): float(r["compression_per_g"])
             for r in rows}
    for posture in ("look-ahead", "check-6"):
        assert per_g[(posture, 3.0)] > per_g[(posture, 1.47)], per_g
    table = (out / "sweep.md").read_text().splitlines()
    assert sum(line.startswith("| check-6 |") or line.startswith("| look-ahead |")
               for line in table) == 4, table
    assert (out / "sweep.png").stat().st_size > 10_000

    # Resumed with two more helmet masses for check-6, one of them out of range: the good one
    # runs, the bad one fails by name and range and the sweep exits 1, the old rows kept.
    done = sweep(binary, out, "--posture", "check-6", "--helmet-mass", "1.47,2,3,7", "--resume")
    assert done.returncode == 1, done.stderr
    assert "2 runs (2 already in" in done.stderr, done.stderr
    assert "helmet.mass = 7 is outside the allowed range [0, 5] kg" in done.stderr, done.stderr
    rows = rows_of(out / "sweep.csv")
    assert len(rows) == 5
    new = [r for r in rows if float(r["helmet_mass_kg"]) == 2.0]
    assert len(new) == 1 and new[0]["posture"] == "check-6"
    assert not math.isnan(float(new[0]["compression_per_g"]))
    table = (out / "sweep.md").read_text().splitlines()
    assert [line.split("|")[2].strip() for line in table if line.startswith("| check-6 |")] \
        == ["1.47", "2.0", "3.0"]
