"""Times OpenSim 4.6's StaticOptimization per frame on the HYOID neck, set up exactly as the
cross-check tests/python/test_opensim_so.py sets it up (DeGrooteFregly2016Muscle, rigid tendon,
reserves on the six independent coordinates, a quadratic trajectory at ≈ 1 G), for a Rust bench
binary to compare with our step.

Usage: `.venv/bin/python benches/opensim_so.py [--frames N] [--repeats R] [--model hyoid|arm26]`

With `--model arm26` it times the same AnalyzeTool set-up on the bundled arm26 (6 Thelen2003
muscles, its own muscle model; reserves of 10 N·m on both coordinates) along an elbow flexion from
0.5 to 1.5 rad in 1 s at a fixed shoulder: the peer of the elbow bench (`benches/elbow.rs`).

Prints one machine-readable line (JSON) on stdout; OpenSim's log goes to stderr:
`{"bench": "opensim_so", "ms_per_frame": ..., "setup_ms": ..., "frames": N, ...}`.
The per-frame cost is the slope between an AnalyzeTool run of N frames and one of 6 frames
(its GCV splines need 6)
(the best of R repeats each), so model loading and initSystem are not counted in it; `setup_ms`
is the intercept. Wall-clock time on a shared machine: compare figures from the same machine.
"""

import argparse
import json
import math
import os
import pathlib
import random
import sys
import tempfile
import time

import opensim

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "python"))
import test_opensim_so as so_test  # noqa: E402  (the cross-check's model and SO set-up)


SHORT = 6  # frames of the short run: the fewest AnalyzeTool's GCV splines accept


def frames_of(model, traj, n_frames):
    """Reports-like frames (every coordinate's value) of the trajectory, coupled coordinates by
    OpenSim's assembly (exactness is irrelevant to timing)."""
    state = model.initSystem()
    coords = model.getCoordinateSet()
    out = []
    for i in range(n_frames):
        t = i / (n_frames - 1)
        for name, (q0, v, a) in traj.items():
            coords.get(name).setValue(state, q0 + v * t + 0.5 * a * t * t, False)
        model.assemble(state)
        out.append({"coordinates": [{"name": coords.get(k).getName(), "value": coords.get(k).getValue(state)} for k in range(coords.getSize())]})
    return out


def timed_run(tmp, tag, n, traj, repeats):
    best = math.inf
    for r in range(repeats):
        model, _ = so_test.dgf_model((0.0, -so_test.G0, 0.0))
        frames = frames_of(model, traj, n)
        so_test.FRAMES = n  # opensim_so spaces the frames over [0, 1] s by this count
        start = time.perf_counter()
        times, _, _ = so_test.opensim_so(tmp, f"{tag}_{r}", model, frames)
        best = min(best, time.perf_counter() - start)
        assert len(times) == n, f"{len(times)} frames solved of {n}"
    return best


ARM26 = pathlib.Path(__file__).resolve().parents[1] / "data" / "arm26" / "arm26.osim"


def arm26_model():
    """arm26 with reserve actuators on its two coordinates."""
    model = opensim.Model(str(ARM26))
    for name in ("r_shoulder_elev", "r_elbow_flex"):
        reserve = opensim.CoordinateActuator(name)
        reserve.setName(f"reserve_{name}")
        reserve.setOptimalForce(10.0)
        reserve.setMinControl(-1e3)
        reserve.setMaxControl(1e3)
        model.addForce(reserve)
    model.finalizeConnections()
    return model


def arm26_timed_run(tmp, tag, n, repeats):
    best = math.inf
    for r in range(repeats):
        model = arm26_model()
        state = model.initSystem()
        coords = model.getCoordinateSet()
        frames = []
        for i in range(n):
            t = i / (n - 1)
            values = {"r_shoulder_elev": 0.3, "r_elbow_flex": 0.5 + t}
            frames.append({"coordinates": [{"name": coords.get(k).getName(), "value": values[coords.get(k).getName()]} for k in range(coords.getSize())]})
        so_test.FRAMES = n
        start = time.perf_counter()
        times, _, _ = so_test.opensim_so(tmp, f"{tag}_{r}", model, frames)
        best = min(best, time.perf_counter() - start)
        assert len(times) == n, f"{len(times)} frames solved of {n}"
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=41, help="frames of the long run (default 41)")
    parser.add_argument("--repeats", type=int, default=2, help="runs of each length; the best counts (default 2)")
    parser.add_argument("--model", choices=["hyoid", "arm26"], default="hyoid", help="the model (default hyoid)")
    args = parser.parse_args()
    if args.frames <= SHORT:
        parser.error(f"--frames must be more than {SHORT}")
    opensim.Logger.setLevelString("warn")
    # OpenSim's log goes to the process's stdout: point fd 1 at stderr while it works, so that
    # stdout carries only the result line.
    sys.stdout.flush()
    stdout_fd = os.dup(1)
    os.dup2(2, 1)
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        if args.model == "arm26":
            muscles = arm26_model().getMuscles().getSize()
            short = arm26_timed_run(tmp, "short", SHORT, args.repeats)
            long = arm26_timed_run(tmp, "long", args.frames, args.repeats)
        else:
            base, independent = so_test.dgf_model((0.0, -so_test.G0, 0.0))
            muscles = base.getMuscles().getSize()
            _, traj = next(so_test.runs(random.Random(42), base, independent))
            short = timed_run(tmp, "short", SHORT, traj, args.repeats)
            long = timed_run(tmp, "long", args.frames, traj, args.repeats)
    per_frame = (long - short) / (args.frames - SHORT)
    sys.stdout.flush()
    os.dup2(stdout_fd, 1)
    print(
        json.dumps(
            {
                "bench": "opensim_so",
                "ms_per_frame": round(per_frame * 1e3, 3),
                "setup_ms": round((short - SHORT * per_frame) * 1e3, 1),
                "frames": args.frames,
                "model": args.model,
                "muscles": muscles,
                "opensim": opensim.GetVersion(),
            }
        )
    )


if __name__ == "__main__":
    main()
