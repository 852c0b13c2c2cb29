"""The SSP system of examples/ssp/SystemStructure.ssd (GProfileSource's load factor into
AviatorNeck, the idealized ACM profile, check-6) in three hosts: fmpy.ssp, libcosimpy and ecospy
agree to the last bit, and equal AviatorNeck run alone on the same profile.

Why bit for bit: each host steps both FMUs from t over h and then passes the outputs on, so the
neck gets the same input sequence in each; the neck cuts a step into a whole number of internal
steps whatever the host's h rounding (10 ms from libcosim's 10 000 000 ns or from a float), its
numbers do not depend on the time, and the profile rounds the host's time to 1 us before it reads
the profile (Ecos and fmpy sum their time, libcosim counts nanoseconds). Nothing is left to make
the hosts differ, so any difference is a defect.
"""

import subprocess
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import REPO

sys.path.insert(0, str(REPO / "examples"))
import ssp_system  # noqa: E402

STOP, STEP = 6.0, 0.01  # through the first onset of the ACM profile (1 G to 5.5 G from 5 s)
N = ssp_system.steps(STOP, STEP)


@pytest.fixture(scope="session")
def ssp(fmu):
    """Packages GProfileSource.fmu from the library scripts/test.sh has just built for the neck
    FMU (--no-build: the same library serves both) and assembles target/ssp/NeckUnderGz.ssp."""
    for args in (["--model", "g-profile", "--no-build"],
                 ["--ssp", "examples/ssp/SystemStructure.ssd"]):
        subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--"] + args,
                       cwd=REPO, check=True)
    path = ssp_system.DEFAULT_SSP
    assert path.is_file()
    return path


@pytest.fixture(scope="session")
def hosts(ssp):
    return {host: run(ssp, STOP, STEP) for host, run in ssp_system.RUNNERS.items()}


def slave(fmu_file, name):
    md = read_model_description(fmu_file)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_file),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return s, {v.name: v.valueReference for v in md.modelVariables}


def direct_neck_run(fmu, load_factors):
    """AviatorNeck alone in fmpy, check-6, holding load_factors[k] over the step from k*STEP;
    the recorded neck outputs after each step."""
    neck, vr = slave(fmu, "neck-alone")
    neck.instantiate()
    neck.setupExperiment(startTime=0.0)
    neck.enterInitializationMode()
    neck.setInteger([vr["posture_preset"]], [1])
    neck.exitInitializationMode()
    names = [v for c, v in ssp_system.RECORDED if c == "neck"]
    lf = [vr[f"load_factor.{a}"] for a in "xyz"]
    rows = []
    for k, n in enumerate(load_factors):
        neck.setReal(lf, list(n))
        neck.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
        rows.append(neck.getReal([vr[v] for v in names]))
    neck.terminate()
    neck.freeInstance()
    return np.array(rows)


def profile_alone(ssp_path):
    """GProfileSource alone (the ACM profile): its load factor at k*STEP, k = 0 .. N-1."""
    fmu = str(REPO / "target" / "fmu" / "GProfileSource.fmu")
    src, vr = slave(fmu, "profile-alone")
    src.instantiate()
    src.setupExperiment(startTime=0.0)
    src.enterInitializationMode()
    src.setInteger([vr["profile"]], [1])
    src.exitInitializationMode()
    lf = [vr[f"load_factor.{a}"] for a in "xyz"]
    out = [src.getReal(lf)]
    for k in range(N - 1):
        src.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
        out.append(src.getReal(lf))
    src.terminate()
    src.freeInstance()
    return np.array(out)


def test_three_hosts_run_the_ssp_and_agree_bit_for_bit(hosts):
    ref = hosts["fmpy"]
    assert ref.shape == (N, len(ssp_system.RECORDED))
    for host in ("libcosim", "ecos"):
        diff = np.max(np.abs(hosts[host] - ref))
        assert np.array_equal(hosts[host], ref), f"{host} differs from fmpy by up to {diff}"
    gz, c7, moment = ref[:, 0], ref[:, 1], ref[:, 2]
    # The bindings took: the ACM profile (1 G until 5 s, 3.25 G at 6 s) ...
    assert gz[0] == 1.0 and gz[-1] == 3.25
    # ... and check-6, whose C7-T1 needs flexion (look-ahead needs extension).
    assert np.all(moment < 0)
    # The onset loads the neck.
    assert c7[-1] > 1.5 * c7[400]


def test_the_system_equals_the_neck_run_alone_on_the_same_profile(fmu, ssp, hosts):
    load_factors = profile_alone(ssp)
    assert load_factors[0][2] == -1.0 and abs(load_factors[-1][2] + 3.2275) < 1e-12
    alone = direct_neck_run(fmu, load_factors)
    neck_columns = [k for k, (c, _) in enumerate(ssp_system.RECORDED) if c == "neck"]
    assert np.array_equal(hosts["libcosim"][:, neck_columns], alone)


def test_fmpy_simulate_ssp_gives_the_neck_0_g_in_its_first_step(fmu, ssp, hosts):
    """fmpy's own simulate_ssp starts every connection at 0.0, so the neck's first step sees no
    load at all; from then on it passes the profile on like the others. Its results are those of
    the neck run alone with a first step at 0 g, to the last bit (docs/hosts.md section 5)."""
    r = ssp_system.run_fmpy_simulate_ssp(ssp, STOP, STEP)
    # It sums its time, so it takes one step more than STOP / STEP.
    assert len(r) in (N, N + 1)
    load_factors = profile_alone(ssp)
    load_factors[0] = (0.0, 0.0, 0.0)
    alone = direct_neck_run(fmu, load_factors)
    names = [v for c, v in ssp_system.RECORDED if c == "neck"]
    got = np.column_stack([r[f"neck.{v}"][:N] for v in names if f"neck.{v}" in r.dtype.names])
    cols = [k for k, v in enumerate(names) if f"neck.{v}" in r.dtype.names]
    assert np.array_equal(got, alone[:, cols])
    # How much that first step matters: the C7-T1 compression after it.
    first = abs(r["neck.level.C7_T1.reaction.force.y"][0] - hosts["fmpy"][0, 1])
    assert first > 100.0


def test_the_ssp_recipe_of_the_documentation_runs(fmu, ssp, hosts):
    import html
    import re
    import zipfile

    page = zipfile.ZipFile(fmu).read("documentation/index.html").decode()
    recipe = next(html.unescape(b) for b in re.findall(r"<pre>(.*?)</pre>", page, re.S)
                  if "EcosSimulation" in b)
    scope = {"ssp": str(ssp)}
    exec(recipe, scope)
    assert scope["compression"] == hosts["ecos"][-1, 1]
