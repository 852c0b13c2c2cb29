"""A pilot's neck under an aircraft +Gz profile, as a system of two FMUs described once in an SSP
file (examples/ssp/SystemStructure.ssd), run by three co-simulation hosts: fmpy, libcosimpy
(OSP libcosim) and ecospy (Ecos). GProfileSource's load_factor outputs feed AviatorNeck's
load_factor inputs; the SSD's parameter bindings choose the idealized ACM profile and the check-6
posture.

Build the archive first (docs/hosts.md section 5):

    cargo run --release -p fmu-build
    cargo run --release -p fmu-build -- --model g-profile
    cargo run --release -p fmu-build -- --ssp examples/ssp/SystemStructure.ssd
    .venv/bin/python examples/ssp_system.py

It writes out/ssp/<host>.csv (time and the recorded variables after each communication step) and
prints how far the hosts are apart. Every host steps the two FMUs in parallel and then passes the
outputs on (Jacobi), after passing the outputs of initialisation once, so at the step from t the
neck holds the profile's load factor at t.
"""

import argparse
import csv
import pathlib
import shutil

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_SSP = REPO / "target" / "ssp" / "NeckUnderGz.ssp"
# Recorded after each step: (component, variable).
RECORDED = [
    ("profile", "gz"),
    ("neck", "level.C7_T1.reaction.force.y"),
    ("neck", "level.C7_T1.net.moment.z"),
    ("neck", "muscle.splen_cap_sklthx.activation"),
    ("neck", "posture_error"),
]
HOSTS = ("fmpy", "libcosim", "ecos")


def column(component, variable):
    return f"{component}.{variable}"


def steps(stop_time, step_size):
    n = int(round(stop_time / step_size))
    if abs(n * step_size - stop_time) > 1e-9 * stop_time:
        raise ValueError(f"stop time {stop_time} s is not a whole number of {step_size} s steps")
    return n


def bound_parameters(ssd):
    """The SSD's inline parameter bindings as one fmpy ParameterSet named component.variable
    (fmpy reads them but simulate_ssp applies only the parameter_set it is given)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components

    bound = ParameterSet(name="bindings")
    for component in find_components(ssd.system):
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    q = Parameter(name=f"{component.name}.{p.name}")
                    q.type, q.value = p.type, p.value
                    bound.parameters.append(q)
    return bound


def run_fmpy(ssp, stop_time, step_size):
    """fmpy.ssp: its SSD reader, its instantiation (with the SSD's parameter bindings) and its
    per-component step, in a loop that passes the initial outputs on before the first step, as
    libcosim and Ecos do (fmpy's own simulate_ssp starts every connection at 0.0, see
    run_fmpy_simulate_ssp)."""
    from fmpy import extract
    from fmpy.ssp.simulation import add_path, do_step, free_fmu, get_value, instantiate_fmu
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd

    ssd = read_ssd(str(ssp))
    add_path(ssd.system)
    components = find_components(ssd.system)
    by_name = {c.name: c for c in components}
    connections = get_connections(ssd.system)
    unzipdir = extract(str(ssp))
    parameters = bound_parameters(ssd)
    n = steps(stop_time, step_size)
    rows = np.empty((n, len(RECORDED)))
    try:
        for c in components:
            instantiate_fmu(c, unzipdir, 0.0, stop_time, parameters)
        for c in components:
            for connector in c.connectors:
                if connector.kind == "output":
                    connector.value = get_value(c, connector.name)
        for start, end in connections:
            end.value = start.value
        for k in range(n):
            for c in components:
                do_step(c, k * step_size, step_size)
            for start, end in connections:
                end.value = start.value
            rows[k] = [get_value(by_name[c], v) for c, v in RECORDED]
    finally:
        for c in components:
            free_fmu(c)
        shutil.rmtree(unzipdir, ignore_errors=True)
    return rows


def run_fmpy_simulate_ssp(ssp, stop_time, step_size):
    """fmpy's simulate_ssp as it is, with the SSD's parameter bindings: the rows after each step
    of every SSD connector, named component.connector."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    return simulate_ssp(str(ssp), stop_time=stop_time, step_size=step_size,
                        parameter_set=bound_parameters(read_ssd(str(ssp))))


def run_libcosim(ssp, stop_time, step_size):
    """libcosimpy: CosimExecution.from_ssp_file applies the SSD's parameter bindings itself.
    Time is in nanoseconds."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)

    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(round(step_size * 1e9)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    slaves = {}
    for c, v in RECORDED:
        index = execution.slave_index_from_instance_name(c)
        refs = {x.name.decode(): x.reference for x in execution.slave_variables(index)}
        slaves[(c, v)] = (index, refs[v])
    n = steps(stop_time, step_size)
    rows = np.empty((n, len(RECORDED)))
    for k in range(n):
        execution.step(1)
        rows[k] = [observer.last_real_values(i, [r])[0] for i, r in slaves.values()]
    return rows


def run_ecos(ssp, stop_time, step_size):
    """ecospy: the SSD's parameter sets are applied by name at init (both are "initialValues")."""
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=str(ssp), step_size=step_size)
    n = steps(stop_time, step_size)
    rows = np.empty((n, len(RECORDED)))
    try:
        if not sim.init(parameter_set="initialValues"):
            raise RuntimeError(f"Ecos could not initialise {ssp}")
        for k in range(n):
            sim.step()
            rows[k] = [sim.get_real(f"{c}::{v}") for c, v in RECORDED]
    finally:
        sim.terminate()
        sim.free()
    return rows


RUNNERS = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos}


def write_csv(path, rows, step_size):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + [column(c, v) for c, v in RECORDED])
        for k, row in enumerate(rows):
            w.writerow([repr((k + 1) * step_size)] + [repr(float(x)) for x in row])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ssp", default=str(DEFAULT_SSP), help="the .ssp archive")
    ap.add_argument("--stop", type=float, default=10.0, help="simulated time (s)")
    ap.add_argument("--step", type=float, default=0.01, help="communication step (s)")
    ap.add_argument("--host", choices=HOSTS + ("all",), default="all")
    ap.add_argument("--out", default=str(REPO / "out" / "ssp"), help="folder of the CSV files")
    args = ap.parse_args()
    ssp = pathlib.Path(args.ssp)
    if not ssp.is_file():
        raise SystemExit(f"{ssp} does not exist: build it as this file's docstring says")
    hosts = HOSTS if args.host == "all" else (args.host,)
    results = {}
    for host in hosts:
        results[host] = RUNNERS[host](ssp, args.stop, args.step)
        path = pathlib.Path(args.out) / f"{host}.csv"
        write_csv(path, results[host], args.step)
        c7 = results[host][:, 1]
        print(f"{host}: wrote {path}; C7-T1 compression {c7[0]:.1f} N after the first step, "
              f"peak {c7.max():.1f} N")
    first = hosts[0]
    for host in hosts[1:]:
        diff = np.max(np.abs(results[host] - results[first]))
        print(f"{host} vs {first}: largest difference {diff:g}"
              + (" (bit-identical)" if np.array_equal(results[host], results[first]) else ""))


if __name__ == "__main__":
    main()
