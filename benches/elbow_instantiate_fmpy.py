"""ElbowFatigue's fmi2Instantiate and initialisation as a host sees them: fmpy's FMU2Slave on the
extracted FMU, three instances per model (2M, 7M, 14M), wall clock (docs/elbow-bench.md); and
the last instance's 6000 doSteps of 10 ms holding 15.378 kg at 50 deg (the paper's dumbbell).

    .venv/bin/python benches/elbow_instantiate_fmpy.py target/fmu/ElbowFatigue.fmu
    MODELS=1,2 .venv/bin/python benches/elbow_instantiate_fmpy.py OTHER.fmu  # an FMU without 2M
"""

import os
import shutil
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def main(path: str) -> None:
    md = read_model_description(path)
    unzipped = extract(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    models = [int(x) for x in os.environ.get("MODELS", "0,1,2").split(",")]
    try:
        for model in models:
            times = []
            for k in range(3):
                s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                              modelIdentifier=md.coSimulation.modelIdentifier,
                              instanceName=f"instance{k}")
                t0 = time.perf_counter()
                s.instantiate()
                t1 = time.perf_counter()
                s.setupExperiment(startTime=0.0)
                s.enterInitializationMode()
                s.setInteger([vr["model"]], [model])
                s.exitInitializationMode()
                t2 = time.perf_counter()
                times.append((t1 - t0, t2 - t1))
                if k == 2:
                    s.setReal([vr["hand_load.mass"]], [15.378])
                    t3 = time.perf_counter()
                    for j in range(6000):
                        s.doStep(currentCommunicationPoint=0.01 * j, communicationStepSize=0.01)
                    step = (time.perf_counter() - t3) / 6000
                s.terminate()
                s.freeInstance()
            print(f"model {model}: instantiate "
                  + ", ".join(f"{a:.3f}" for a, _ in times) + " s; initialise "
                  + ", ".join(f"{b:.3f}" for _, b in times) + f" s; doStep {step * 1e6:.1f} us")
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


if __name__ == "__main__":
    main(sys.argv[1])
