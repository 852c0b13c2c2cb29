"""The JSBSim coupling example, short: JSBSim's F-16 flies a wind-up turn to 9 G (13 s) and a
wings-level pull (5 s) while the packaged FMU rides along in lockstep through fmpy, in both
postures (examples/jsbsim_f16.py)."""

import csv
import subprocess
import sys

from conftest import REPO


def fly(fmu, out, manoeuvre, duration):
    done = subprocess.run(
        [sys.executable, str(REPO / "examples" / "jsbsim_f16.py"), "--fmu", fmu,
         "--manoeuvre", manoeuvre, "--duration", str(duration), "--out", str(out)],
        cwd=REPO, capture_output=True, text=True, check=True)
    rows = {}
    for name in ("look-ahead", "check-6"):
        with open(out / f"{name}.csv") as f:
            rows[name] = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
        assert len(rows[name]) == round(duration * 120)  # JSBSim's 120 Hz
    return done.stdout, rows["look-ahead"], rows["check-6"]


def test_a_wind_up_turn_to_9_g_drives_the_fmu_in_both_postures(fmu, tmp_path):
    said, la, c6 = fly(fmu, tmp_path / "turn", "wind-up", 13)
    assert "look-ahead: peak" in said, said
    # The bank is held near 83 deg once rolled in, and the pull winds the G up past 8.5.
    assert all(80 < r["bank_deg"] < 87 for r in la if r["time_s"] > 4)
    peak = max(la, key=lambda r: r["gz_pilot_g"])
    assert peak["gz_pilot_g"] > 8.5 and peak["time_s"] > 11
    # Compression rises with the G (about 100 N/g in look-ahead) and look-ahead is held.
    at = {round(r["time_s"], 3): r for r in la}
    assert at[12.0]["c7_t1_compression_N"] > at[6.0]["c7_t1_compression_N"] + 200
    assert all(r["posture_held"] == 1 for r in la)
    assert [r["gz_pilot_g"] for r in la] == [r["gz_pilot_g"] for r in c6]
    assert max(r["c7_t1_compression_N"] for r in c6) > peak["c7_t1_compression_N"]


def test_a_short_f16_pull_drives_the_fmu_in_both_postures(fmu, tmp_path):
    out = tmp_path / "jsbsim"
    said, la, c6 = fly(fmu, out, "pull", 5)
    assert "look-ahead: peak" in said, said
    assert (out / "jsbsim_f16.png").stat().st_size > 10_000
    # Level flight first: about 1 G at the pilot, the look-ahead C7-T1 compression of 1 G.
    assert abs(la[100]["gz_pilot_g"] - 1.0) < 0.05
    assert 200 < la[100]["c7_t1_compression_N"] < 300
    # The pull: above 8 G at the pilot; compression grows with it; look-ahead still held.
    peak = max(la, key=lambda r: r["gz_pilot_g"])
    assert peak["gz_pilot_g"] > 8.0
    assert peak["c7_t1_compression_N"] > 900
    assert all(r["posture_held"] == 1 for r in la)
    # Both postures saw the same flight.
    assert [r["gz_pilot_g"] for r in la] == [r["gz_pilot_g"] for r in c6]
    # Look-ahead needs extension at C7-T1, check-6 flexion, throughout.
    assert all(r["c7_t1_net_moment_Nm"] > 0 for r in la)
    assert all(r["c7_t1_net_moment_Nm"] < 0 for r in c6)
