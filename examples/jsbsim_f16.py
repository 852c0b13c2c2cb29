"""JSBSim's F-16 driving the AviatorNeck FMU in lockstep through fmpy, in both posture presets,
from 5000 ft and Mach 0.9 with full afterburner: by default a wind-up turn (roll into an 83 deg
bank held by the ailerons, then the stick pulled back
progressively to full aft, which the flight control system turns into about 9.3 G); or
`--manoeuvre pull`, a rate-limited wings-level pull to about 9 G. Writes, per posture, a CSV
of the flight and the neck (time, G at the pilot, rates, bank, C7-T1 compression and net moment,
posture state) and a figure of G, compression and posture.

    .venv/bin/python examples/jsbsim_f16.py [--fmu target/fmu/AviatorNeck.fmu]
        [--manoeuvre wind-up|pull] [--duration 20] [--out out/jsbsim]

Coupling (docs/hosts.md sections 1-2):
- JSBSim goes first over each communication step, then the FMU steps over the same interval.
- `accelerations/n-pilot-{x,y,z}-norm` is specific force / g in body axes, read at the
  eyepoint: it maps 1:1 onto `load_factor.*`, and the FMU's `load_factor_point` is set to the
  F-16 eyepoint, 29.5 in (0.749 m) above the pilot point, so the FMU moves it to the seat.
- After `run()`, n-pilot was computed from the rates at the start of that step, so it is paired
  with the previous step's inertial rates and angular accelerations (the one-step lag).
- Stick commands are rate limited (elevator 2 /s): a stick step gives unphysical G onsets.
- `fcs/fbw-override` stays 0: bypassing the flight control system gives unphysical G.
"""

import argparse
import csv
import math
import pathlib
import shutil
import sys

import jsbsim
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FT_PER_M = 3.28084
EYEPOINT_ABOVE_PILOT_M = 29.5 * 0.0254  # F-16 metrics: eyepoint 29.5 in above the pilot point


def limit(value, lo, hi):
    return max(lo, min(hi, value))


def flight(manoeuvre, duration, dt):
    """Yields (t, n_pilot, rates, rate derivatives, bank) of the manoeuvre, one JSBSim step at a
    time."""
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model("f16"):
        sys.exit("jsbsim_f16: JSBSim could not load the f16 model from its package data")
    fdm.set_dt(dt)
    fdm["ic/h-sl-ft"] = 5000.0
    fdm["ic/mach"] = 0.9
    fdm["ic/gamma-deg"] = 0.0
    fdm["propulsion/set-running"] = -1
    fdm["fcs/throttle-cmd-norm"] = 1.0  # maximum afterburner (the f16 doubles it)
    fdm.run_ic()
    fdm["simulation/do_simple_trim"] = 1
    elevator = fdm["fcs/elevator-cmd-norm"]
    aileron = 0.0
    bank = math.radians(83.0)  # a level 8 G turn needs acos(1/8) = 82.8 deg
    prev = None
    t = 0.0
    for _ in range(round(duration / dt)):
        if manoeuvre == "pull":
            # 2 s level, a pull to full aft stick at 2 /s, held until 8 s, then released.
            target = -1.0 if 2.0 <= t < 8.0 else 0.0
        else:
            # Roll in from 1 s (bank held by a PD law on the ailerons, which the F-16's flight
            # control system reads as a roll-rate demand, capped at 30 % of full stick: a full
            # roll rate, near 5 rad/s, gives the eyepoint 0.75 m above the roll axis a p²·r of
            # 2 g); from 3 s the stick comes back at 0.1 /s, reaching full aft at 13 s.
            phi, p = fdm["attitude/phi-rad"], fdm["velocities/p-rad_sec"]
            demand = limit(1.5 * ((bank if t >= 1.0 else 0.0) - phi) - 0.5 * p, -0.3, 0.3)
            aileron += limit(demand - aileron, -3.0 * dt, 3.0 * dt)
            fdm["fcs/aileron-cmd-norm"] = aileron
            target = 0.0 if t < 3.0 else max(-1.0, -0.1 * (t - 3.0))
        step = 2.0 * dt
        elevator += limit(target - elevator, -step, step)
        fdm["fcs/elevator-cmd-norm"] = elevator
        fdm.run()
        t = fdm.get_sim_time()
        n = [fdm[f"accelerations/n-pilot-{a}-norm"] for a in "xyz"]
        rates = [fdm[f"velocities/{a}i-rad_sec"] for a in "pqr"]
        dots = [fdm[f"accelerations/{a}idot-rad_sec2"] for a in "pqr"]
        # n-pilot of this step belongs to the previous step's rates.
        paired = prev if prev is not None else (rates, dots)
        prev = (rates, dots)
        yield t, n, paired[0], paired[1], math.degrees(fdm["attitude/phi-rad"])


def run(fmu, preset, name, manoeuvre, duration, out):
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(fmu)
    neck = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                     modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    dt = 1.0 / 120.0  # JSBSim's default step; the FMU's internal steps split it
    rows = []
    try:
        neck.instantiate()
        neck.setupExperiment(startTime=0.0)
        neck.enterInitializationMode()
        neck.setInteger([vr["posture_preset"]], [preset])
        neck.setReal([vr["load_factor_point.z"]], [-EYEPOINT_ABOVE_PILOT_M])
        neck.exitInitializationMode()
        inputs = [vr[f"load_factor.{a}"] for a in "xyz"]
        inputs += [vr[f"angular_velocity.{a}"] for a in "xyz"]
        inputs += [vr[f"angular_acceleration.{a}"] for a in "xyz"]
        outputs = [vr["level.C7_T1.reaction.force.y"], vr["level.C7_T1.net.moment.z"],
                   vr["posture_error"]]
        k = 0
        for t, n, rates, dots, bank in flight(manoeuvre, duration, dt):
            neck.setReal(inputs, n + rates + dots)
            neck.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
            k += 1
            compression, moment, error = neck.getReal(outputs)
            held = neck.getBoolean([vr["posture_held"]])[0]
            rows.append([k * dt, -n[2], n[0], n[1], *rates, compression, moment, error, int(held),
                         bank])
        neck.terminate()
    finally:
        neck.freeInstance()
        shutil.rmtree(unzip, ignore_errors=True)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / f"{name}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "gz_pilot_g", "n_pilot_x_g", "n_pilot_y_g", "p_rad_s", "q_rad_s",
                    "r_rad_s", "c7_t1_compression_N", "c7_t1_net_moment_Nm", "posture_error_rad",
                    "posture_held", "bank_deg"])
        w.writerows(rows)
    return rows


def figure(results, manoeuvre, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(9, 8))
    for name, rows in results.items():
        t = [r[0] for r in rows]
        ax[1].plot(t, [r[7] for r in rows], label=name)
        ax[2].plot(t, [r[10] for r in rows], label=name)
    rows = next(iter(results.values()))
    ax[0].plot([r[0] for r in rows], [r[1] for r in rows], color="k")
    ax[0].set_ylabel("+Gz at the pilot [g]")
    ax[1].set_ylabel("C7-T1 compression [N]")
    ax[2].set_ylabel("posture held [1]")
    ax[2].set_xlabel("time [s]")
    for a in ax[1:]:
        a.legend()
    what = "wind-up turn" if manoeuvre == "wind-up" else "rate-limited pull"
    fig.suptitle(f"JSBSim F-16, 5000 ft, Mach 0.9: {what}, AviatorNeck FMU")
    fig.tight_layout()
    fig.savefig(out / "jsbsim_f16.png", dpi=100)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu", default="target/fmu/AviatorNeck.fmu", type=pathlib.Path)
    p.add_argument("--manoeuvre", default="wind-up", choices=["wind-up", "pull"])
    p.add_argument("--duration", default=20.0, type=float, help="flight time [s], 1 to 60")
    p.add_argument("--out", default="out/jsbsim", type=pathlib.Path)
    a = p.parse_args()
    if not a.fmu.is_file():
        sys.exit(f"jsbsim_f16: {a.fmu} does not exist (build it with `cargo run --release -p fmu-build`)")
    if not 1.0 <= a.duration <= 60.0:
        sys.exit(f"jsbsim_f16: --duration = {a.duration} is outside [1, 60] s")
    results = {}
    for preset, name in [(0, "look-ahead"), (1, "check-6")]:
        rows = run(str(a.fmu), preset, name, a.manoeuvre, a.duration, a.out)
        results[name] = rows
        peak = max(rows, key=lambda r: r[1])
        lost = next((r[0] for r in rows if not r[10]), None)
        print(f"{name}: peak {peak[1]:.2f} G at t = {peak[0]:.2f} s, C7-T1 compression peak "
              f"{max(r[7] for r in rows):.0f} N, posture "
              + (f"first lost at {lost:.2f} s" if lost is not None else "held throughout"))
    figure(results, a.manoeuvre, a.out)
    print(f"wrote {a.out}/look-ahead.csv, check-6.csv, jsbsim_f16.png")


if __name__ == "__main__":
    main()
