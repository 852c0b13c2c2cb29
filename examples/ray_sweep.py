"""A parameter sweep of the aviator study on Ray: posture x helmet mass x peak G (x any FMU
parameter), one Ray task per configuration. Each task runs `aviator-neck study ... --json`, the
command line's face of `aviator_neck::study::run_study` (the function behind the findings tests
and the sensitivity table), so the sweep measures the same metrics. Writes

    OUT/sweep.csv     one row per run, appended as each run finishes (an interrupted sweep
                      keeps what it has; --resume skips the configurations already there)
    OUT/sweep.md      the main metrics as a Markdown table, in sweep order
    OUT/sweep.png     C7-T1 compression per G and time to posture loss against helmet mass

    .venv/bin/python examples/ray_sweep.py [--posture look-ahead,check-6]
        [--helmet-mass 0,1.47,2.5,3.5] [--peak-g 6,7.5,9] [--duration 300]
        [--param NAME=V1,V2 ...] [--address ADDR] [--num-cpus N] [--binary PATH] [--out DIR]

Without --address a local Ray cluster is started (bound to 127.0.0.1, no dashboard, usage
statistics off); with --address the tasks go to that cluster (`ray start --head` prints it),
whose nodes must all find the program at the same --binary path with the data/ folder of the
source tree it was built from beside it (or be given --model, a path valid on every node). A
cluster started by Ray 2.60's `ray start` uses token authentication: run the sweep with
RAY_AUTH_MODE=token (docs/hosts.md section 6).
The program is found, in order, at --binary, $AVIATOR_NECK_BIN, target/release/aviator-neck
(under $CARGO_TARGET_DIR if set) and `aviator-neck` on PATH; build it with
`cargo build --release --bin aviator-neck`.
"""

import argparse
import csv
import itertools
import json
import math
import os
import pathlib
import shutil
import socket
import subprocess
import sys
import time

REPO = pathlib.Path(__file__).resolve().parents[1]
# Columns of a configuration, before the metrics; --param axes follow them, named as in the FMU.
CASE_COLUMNS = ["posture", "helmet_mass_kg", "peak_g"]
# The metrics the Markdown table shows (all of them are in the CSV).
TABLE_METRICS = [
    ("compression_per_g", "C7-T1 comp./G (N/g)", "{:.1f}"),
    ("compression_peak", "peak C7-T1 comp. (N)", "{:.0f}"),
    ("net_moment_per_g", "net M/G (N·m/g)", "{:+.2f}"),
    ("posterior_force_share", "posterior share", "{:.2f}"),
    ("mean_fatigue_end", "mean MF end", "{:.3f}"),
    ("posture_first_lost", "posture lost (s)", "{:.2f}"),
    ("posture_held_at_end", "held at end", "{}"),
]


def find_binary(given):
    """The aviator-neck program: the given path, $AVIATOR_NECK_BIN, the cargo target dir, PATH."""
    if given:
        candidates = [pathlib.Path(given)]
    else:
        target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
        candidates = [pathlib.Path(p) for p in [os.environ.get("AVIATOR_NECK_BIN")] if p]
        candidates.append(target / "release" / "aviator-neck")
        on_path = shutil.which("aviator-neck")
        if on_path:
            candidates.append(pathlib.Path(on_path))
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return str(c.resolve())
    sys.exit("ray_sweep: no aviator-neck program at " + ", ".join(map(str, candidates))
             + "; build it with `cargo build --release --bin aviator-neck` or give --binary")


def number_list(option, text):
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        sys.exit(f"ray_sweep: {option} \"{text}\": a comma-separated list of numbers")
    if not values or not all(math.isfinite(v) for v in values):
        sys.exit(f"ray_sweep: {option} \"{text}\": a comma-separated list of numbers")
    return values


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--posture", default="look-ahead,check-6",
                   help="comma-separated presets: look-ahead, check-6 (default both)")
    p.add_argument("--helmet-mass", default="0,1.47,2.5,3.5",
                   help="helmet masses (kg), comma-separated, each within [0, 5]")
    p.add_argument("--peak-g", default="6,7.5,9",
                   help="peak +Gz of the scaled ACM profile (g), comma-separated, within [1, 15]")
    p.add_argument("--duration", type=float, default=300.0,
                   help="simulated time per run (s), 1 to 300 (default 300, the whole profile)")
    p.add_argument("--sample-interval", type=float, default=0.01,
                   help="interval between the study's samples (s)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=V1,V2",
                   help="another sweep axis: an FMU parameter and its values (one value fixes "
                        "it for every run); repeatable")
    p.add_argument("--model", help="a .osim model, as `aviator-neck study --model`")
    p.add_argument("--address", help="a running Ray cluster (default: start a local one)")
    p.add_argument("--num-cpus", type=int, default=None,
                   help="CPUs of the local cluster (default: all); not with --address")
    p.add_argument("--binary", help="the aviator-neck program (default: see above)")
    p.add_argument("--out", default="out/ray-sweep", help="output folder")
    p.add_argument("--resume", action="store_true",
                   help="keep OUT/sweep.csv and run only the configurations missing from it")
    a = p.parse_args(argv)
    postures = [s.strip() for s in a.posture.split(",") if s.strip()]
    for s in postures:
        if s not in ("look-ahead", "check-6"):
            sys.exit(f"ray_sweep: --posture \"{s}\": one of look-ahead, check-6")
    a.postures = postures
    a.helmet_masses = number_list("--helmet-mass", a.helmet_mass)
    a.peak_gs = number_list("--peak-g", a.peak_g)
    a.axes = {}
    for item in a.param:
        name, sep, values = item.partition("=")
        if not sep or not name.strip():
            sys.exit(f"ray_sweep: --param \"{item}\": expected NAME=V1,V2,...")
        # Kept as text: the program parses and range-checks them (Real or Integer by the FMU's
        # variable table) and names the parameter in any error.
        a.axes[name.strip()] = [v.strip() for v in values.split(",") if v.strip()]
        if not a.axes[name.strip()]:
            sys.exit(f"ray_sweep: --param \"{item}\": no values")
    if a.address and a.num_cpus is not None:
        sys.exit("ray_sweep: --num-cpus sizes a local cluster; a cluster at --address has its own")
    return a


def cases(a):
    """Every configuration, in sweep order: dicts of CASE_COLUMNS and the --param axes."""
    names = list(a.axes)
    for posture, mass, peak, *extra in itertools.product(
            a.postures, a.helmet_masses, a.peak_gs, *(a.axes[n] for n in names)):
        case = {"posture": posture, "helmet_mass_kg": mass, "peak_g": peak}
        case.update(zip(names, extra))
        yield case


def study_args(case, a):
    """The `aviator-neck study` options of one configuration."""
    args = ["study", "--posture", case["posture"], "--helmet-mass", repr(case["helmet_mass_kg"]),
            "--peak-g", repr(case["peak_g"]), "--duration", repr(a.duration),
            "--sample-interval", repr(a.sample_interval), "--json"]
    for name in a.axes:
        args += ["--param", f"{name}={case[name]}"]
    if a.model:
        args += ["--model", a.model]
    return args


def run_study(binary, args):
    """Runs the program once; returns (metrics, wall time (s), node name)."""
    start = time.perf_counter()
    p = subprocess.run([binary, *args], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"aviator-neck {' '.join(args)}: exit {p.returncode}: "
                           f"{p.stderr.strip()}")
    return json.loads(p.stdout), time.perf_counter() - start, socket.gethostname()


def row_of(case, result, a):
    metrics, wall, node = result
    row = dict(case)
    row.update(duration_s=a.duration, sample_interval_s=a.sample_interval)
    for k, v in metrics.items():
        if k == "gz_compared":
            row["gz_at_1s"], row["gz_at_end"] = v
        else:
            row[k] = v
    row.update(wall_s=wall, node=node)
    return row


def text(v):
    """A CSV cell: numbers in Python's shortest round-trip form, null as empty."""
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


def key_of(case, names):
    """A configuration's identity, from a case dict or a CSV row (numbers compared as floats)."""
    def norm(v):
        try:
            return float(v)
        except (TypeError, ValueError):
            return str(v)
    return tuple(norm(case[n]) for n in names)


class Progress:
    """One line per finished run on stderr: count, the run, throughput and time left."""

    def __init__(self, total, workers):
        self.total, self.done, self.workers = total, 0, workers
        self.start = time.perf_counter()

    def update(self, case, result=None, error=None):
        self.done += 1
        elapsed = time.perf_counter() - self.start
        rate = self.done / elapsed * 60.0
        left = (self.total - self.done) / (self.done / elapsed)
        what = ", ".join(f"{k}={v}" for k, v in case.items())
        if error is not None:
            status = f"FAILED: {error}"
        else:
            m, wall, _ = result
            lost, per_g = m["posture_first_lost"], m["compression_per_g"]
            status = ("comp./G " + ("-" if per_g is None else f"{per_g:.1f}") + " N/g, "
                      + (f"posture lost at {lost:.2f} s" if lost is not None else "posture held")
                      + f", {wall:.1f} s")
        print(f"[{self.done}/{self.total}] {what}: {status} | {rate:.1f} runs/min on "
              f"{self.workers} CPUs, {left:.0f} s left", file=sys.stderr, flush=True)


def read_rows(path):
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(v):
    if v in ("", None):
        return None
    if v in ("true", "false"):
        return v == "true"
    try:
        return float(v)
    except ValueError:
        return v


def write_markdown(path, rows, names, a):
    header = names + [label for _, label, _ in TABLE_METRICS]
    lines = [f"Sweep of `aviator-neck study` (idealized ACM profile scaled to the peak, "
             f"{a.duration:g} s, sampled every {a.sample_interval:g} s): {len(rows)} runs.", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        cells = [str(r[n]) for n in names]
        for key, _, fmt in TABLE_METRICS:
            v = number(r.get(key))
            cells.append("" if v is None else
                         ("yes" if v else "no") if isinstance(v, bool) else fmt.format(v))
        lines.append("| " + " | ".join(cells) + " |")
    path.write_text("\n".join(lines) + "\n")


def write_figure(path, rows, names, a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    groups = {}
    for r in rows:
        key = tuple((n, r[n]) for n in names if n != "helmet_mass_kg")
        groups.setdefault(key, []).append(r)
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.5))
    markers = {"look-ahead": "o", "check-6": "s"}
    for key, members in groups.items():
        members.sort(key=lambda r: float(r["helmet_mass_kg"]))
        mass = [float(r["helmet_mass_kg"]) for r in members]
        label = ", ".join(f"{v}" if n == "posture" else f"{n} {v}" for n, v in key)
        marker = markers.get(dict(key)["posture"], "o")
        per_g = [number(r["compression_per_g"]) for r in members]
        line, = left.plot(mass, [math.nan if v is None else v for v in per_g], marker=marker,
                          label=label)
        lost = [number(r["posture_first_lost"]) for r in members]
        # A posture held throughout is drawn at the run's end, hollow.
        right.plot(mass, [a.duration if v is None else v for v in lost], color=line.get_color())
        for m, v in zip(mass, lost):
            right.plot([m], [a.duration if v is None else v], marker=marker,
                       color=line.get_color(),
                       markerfacecolor="none" if v is None else line.get_color())
    left.set(xlabel="helmet mass (kg)", ylabel="C7-T1 compression per G (N/g)",
             title="C7-T1 compression against +Gz (least-squares slope)")
    right.set(xlabel="helmet mass (kg)", ylabel="time to posture loss (s)", yscale="log",
              title=f"posture first lost (hollow: held to the end, {a.duration:g} s)")
    right.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    left.grid(True, alpha=0.3)
    right.grid(True, alpha=0.3, which="both")
    left.legend(fontsize=8)
    fig.suptitle("aviator-neck study sweep, idealized ACM profile scaled to peak G")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_summaries(out, a):
    """The Markdown table and the figure from whatever the CSV holds, in sweep order."""
    names = CASE_COLUMNS + list(a.axes)
    rows = read_rows(out / "sweep.csv")
    order = {key_of(c, names): i for i, c in enumerate(cases(a))}
    rows = [r for r in rows if key_of(r, names) in order]
    rows.sort(key=lambda r: order[key_of(r, names)])
    if not rows:
        return
    write_markdown(out / "sweep.md", rows, names, a)
    write_figure(out / "sweep.png", rows, names, a)


def start_ray(a):
    """Connects to the cluster at --address, or starts a local one that talks only over the
    loopback address (set before Ray is imported: Ray reads these variables at import)."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    host = (a.address or "").removeprefix("ray://").rsplit(":", 1)[0].strip("[]")
    if not a.address or host == "localhost" or host == "::1" or host.startswith("127."):
        # On Linux this makes Ray take 127.0.0.1 as this node's address instead of the
        # machine's outward one (ray/_private/services.py, get_node_ip_address); a driver
        # joining a cluster on this machine's loopback address needs it as well.
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    import ray

    if a.address:
        ray.init(address=a.address, log_to_driver=False)
    else:
        # "local": a new cluster of this process's own, never one that `ray start` or another
        # sweep left running on the machine (plain ray.init() would join that).
        ray.init(address="local", num_cpus=a.num_cpus, include_dashboard=False,
                 log_to_driver=False)
    return ray


def main(argv=None):
    a = parse_args(argv)
    binary = find_binary(a.binary)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / "sweep.csv"
    names = CASE_COLUMNS + list(a.axes)
    done = set()
    if a.resume:
        old = read_rows(csv_path)
        missing = [n for n in names if old and n not in old[0]]
        if missing:
            sys.exit(f"ray_sweep: --resume: {csv_path} has no column {', '.join(missing)}; it "
                     "is from a sweep over other parameters (give another --out)")
        other = [r for r in old if (number(r.get("duration_s")), number(r.get("sample_interval_s")))
                 != (a.duration, a.sample_interval)]
        if other:
            sys.exit(f"ray_sweep: --resume: {csv_path} holds runs of another --duration or "
                     f"--sample-interval ({other[0].get('duration_s')} s, "
                     f"{other[0].get('sample_interval_s')} s); give another --out")
        done = {key_of(r, names) for r in old}
    elif csv_path.exists():
        csv_path.unlink()
    wanted = list(cases(a))
    todo = [c for c in wanted if key_of(c, names) not in done]

    t0 = time.perf_counter()
    ray = start_ray(a)
    startup = time.perf_counter() - t0
    workers = int(ray.cluster_resources().get("CPU", 0))
    print(f"ray_sweep: {len(todo)} runs ({len(wanted) - len(todo)} already in {csv_path}) on "
          f"{workers} CPUs, "
          f"Ray up in {startup:.1f} s; program {binary}", file=sys.stderr, flush=True)
    task = ray.remote(num_cpus=1)(run_study)
    pending = {task.remote(binary, study_args(c, a)): c for c in todo}
    progress = Progress(len(todo), workers)
    failures = []
    header = None
    interrupted = False
    if a.resume and csv_path.is_file():
        with open(csv_path, newline="") as f:
            header = next(csv.reader(f), None)
    try:
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            case = pending.pop(ready[0])
            try:
                result = ray.get(ready[0])
            except Exception as e:  # a failed run is reported and the sweep goes on
                message = str(e).strip().splitlines()[-1]
                failures.append((case, message))
                progress.update(case, error=message)
                continue
            row = row_of(case, result, a)
            new_file = header is None
            if new_file:
                header = list(row)
            with open(csv_path, "a", newline="") as f:
                w = csv.writer(f)
                if new_file:
                    w.writerow(header)
                w.writerow([text(row.get(k)) for k in header])
            progress.update(case, result)
    except KeyboardInterrupt:
        interrupted = True
        print(f"ray_sweep: interrupted; {csv_path} keeps the runs finished (--resume goes on)",
              file=sys.stderr)
    finally:
        wall = time.perf_counter() - progress.start
        ray.shutdown()
        write_summaries(out, a)
    ok = progress.done - len(failures)
    if ok:
        print(f"ray_sweep: {ok} runs in {wall:.1f} s on {workers} CPUs: "
              f"{ok / wall * 60.0:.1f} runs per minute (Ray start-up {startup:.1f} s not counted)",
              file=sys.stderr)
    for name in ("sweep.csv", "sweep.md", "sweep.png"):
        if (out / name).exists():
            print(f"wrote {out / name}")
    for case, message in failures:
        print(f"ray_sweep: failed {case}: {message}", file=sys.stderr)
    if interrupted:
        sys.exit(130)
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
