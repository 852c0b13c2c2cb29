"""Memory per AviatorNeck FMU instance in one host process: instantiates N = 1..COUNT instances
of the packaged FMU side by side with fmpy's FMU2Slave, takes each through initialization and a
few communication steps (so every buffer is allocated and touched), and prints the process's
resident set size (VmRSS) after each, with the growth per added instance.

    .venv/bin/python examples/instance_memory.py [--fmu target/fmu/AviatorNeck.fmu]
        [--count 8] [--steps 100]

The first instance also pays for loading the shared library (code, the model file read from
resources/); the ones after it share the library and show what one more instance costs.
docs/hosts.md section 6 has the figures measured with it.
"""

import argparse
import gc
import os
import pathlib
import shutil
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = pathlib.Path(__file__).resolve().parents[1]


def rss_mib():
    """This process's resident set size (MiB), from /proc/self/status."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    sys.exit("instance_memory: no VmRSS in /proc/self/status (Linux only)")


def main():
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--fmu", default=str(target / "fmu" / "AviatorNeck.fmu"))
    p.add_argument("--count", type=int, default=8, help="instances, at least 2")
    p.add_argument("--steps", type=int, default=100,
                   help="communication steps of 0.01 s each instance takes")
    a = p.parse_args()
    if not pathlib.Path(a.fmu).is_file():
        sys.exit(f"instance_memory: {a.fmu} does not exist: build it with "
                 "`cargo run --release -p fmu-build`")
    if a.count < 2 or a.steps < 0:
        sys.exit("instance_memory: --count must be at least 2 and --steps at least 0")
    md = read_model_description(a.fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(a.fmu)
    try:
        gc.collect()
        base = rss_mib()
        print(f"host process before any instance: {base:.1f} MiB (Python, fmpy)")
        print("| instances | RSS (MiB) | growth (MiB) | C7-T1 compression (N) |")
        print("|---|---|---|---|")
        instances, rss = [], [base]
        for n in range(1, a.count + 1):
            fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                            modelIdentifier=md.coSimulation.modelIdentifier,
                            instanceName=f"neck{n}")
            fmu.instantiate()
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            fmu.setReal([vr["load_factor.z"]], [-5.0])
            t = 0.0
            for _ in range(a.steps):
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
                t += 0.01
            # Each instance really runs: its C7-T1 compression at 5 G.
            compression = fmu.getReal([vr["level.C7_T1.reaction.force.y"]])[0]
            instances.append(fmu)
            gc.collect()
            rss.append(rss_mib())
            print(f"| {n} | {rss[-1]:.1f} | {rss[-1] - rss[-2]:+.1f} | {compression:.0f} |")
        per = (rss[-1] - rss[1]) / (a.count - 1)
        print(f"first instance (with the library): {rss[1] - base:.1f} MiB; each further "
              f"instance: {per:.2f} MiB (mean of instances 2..{a.count})")
        for fmu in instances:
            fmu.terminate()
            fmu.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


if __name__ == "__main__":
    main()
