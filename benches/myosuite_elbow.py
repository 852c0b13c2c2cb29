"""Times MyoSuite's fatigable elbow (`myoFatiElbowPose1D6MRandom-v0`: the 6-muscle MyoElbow in
MuJoCo with MyoSuite's CumulativeFatigue) for the elbow bench (`benches/elbow.rs`).

MyoSuite is not in the test venv (its ~25 dependencies, onnxruntime, scikit-learn, pandas and
matplotlib among them, would go into the venv the OpenSim and FMI tests share). The bench runs
this script with the interpreter of a separate venv, made once by

    python3 -m venv target/myosuite-venv
    target/myosuite-venv/bin/pip install myosuite==3.0.0

(its models come with the `myo-sim` package; nothing is downloaded at run time).

Usage: `target/myosuite-venv/bin/python benches/myosuite_elbow.py [--steps N] [--repeats R]`

Prints one JSON line on stdout: environment steps per second (the best of R runs of N random
actions), the simulated seconds per step, and the muscle count.
"""

import argparse
import json
import math
import os
import sys
import time
import warnings


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    # MyoSuite and MuJoCo print to stdout while building the model: keep stdout for the result.
    sys.stdout.flush()
    stdout_fd = os.dup(1)
    os.dup2(2, 1)
    warnings.simplefilter("ignore")
    import myosuite  # noqa: F401  (registers the environments)
    from myosuite.utils import gym

    name = "myoFatiElbowPose1D6MRandom-v0"
    env = gym.make(name)
    env.reset(seed=1)
    u = env.unwrapped
    best = math.inf
    for _ in range(args.repeats):
        start = time.perf_counter()
        for _ in range(args.steps):
            env.step(env.action_space.sample())
        best = min(best, (time.perf_counter() - start) / args.steps)
    sys.stdout.flush()
    os.dup2(stdout_fd, 1)
    print(
        json.dumps(
            {
                "bench": "myosuite_elbow",
                "env": name,
                "steps_per_s": round(1.0 / best, 1),
                "sim_s_per_step": u.dt,
                "muscles": int(u.mj_model.na),
                "fatigue": type(u.muscle_fatigue).__name__,
            }
        )
    )


if __name__ == "__main__":
    main()
