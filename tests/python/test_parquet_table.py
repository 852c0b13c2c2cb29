"""The main study's compact columnar table (examples/acm_study.rs --format): pyarrow, a reader
of its own, reads outputs.parquet as the same columns and the same numbers, bit for bit, as
outputs.csv, over more than one row group; `--format parquet` writes no CSV; `--variables` and
`--output-interval` shape both tables alike.

`cargo test --release` builds the example; the FMU is packaged first (`cargo run --release -p
fmu-build`; scripts/test.sh does both).
"""

import csv
import os
import pathlib
import subprocess

import numpy as np
import pyarrow.parquet as pq
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
# examples/common/parquet_log.rs ROWS_PER_GROUP
ROWS_PER_GROUP = 2000


def acm_study(out: pathlib.Path, *extra: str) -> subprocess.CompletedProcess:
    exe = TARGET / "release" / "examples" / "acm_study"
    fmu = TARGET / "fmu" / "AviatorNeck.fmu"
    for path, how in [(exe, "cargo build --release --example acm_study"),
                      (fmu, "cargo run --release -p fmu-build")]:
        if not path.is_file():
            pytest.fail(f"{path} does not exist: build it with `{how}`")
    return subprocess.run([str(exe), "--fmu", str(fmu), "--out", str(out), *extra],
                          capture_output=True, text=True, timeout=600)


def read_csv(path: pathlib.Path):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        return header, np.array([[float(x) for x in row] for row in rows])


def read_parquet(path: pathlib.Path):
    table = pq.read_table(path)
    return table.column_names, np.column_stack(
        [table.column(i).to_numpy() for i in range(table.num_columns)])


def test_parquet_holds_the_csvs_numbers_bit_for_bit(tmp_path):
    # 2101 rows: a full row group and a partial one.
    run = acm_study(tmp_path, "--duration", "21", "--postures", "check-6", "--format", "both")
    assert run.returncode == 0, run.stderr
    folder = tmp_path / "check-6"
    csv_header, csv_rows = read_csv(folder / "outputs.csv")
    pq_header, pq_rows = read_parquet(folder / "outputs.parquet")
    assert pq_header == csv_header
    assert pq_rows.shape == csv_rows.shape == (2101, len(csv_header))
    assert np.array_equal(pq_rows.view(np.uint64), csv_rows.view(np.uint64))
    meta = pq.ParquetFile(folder / "outputs.parquet").metadata
    assert meta.num_row_groups == 2
    assert meta.row_group(0).num_rows == ROWS_PER_GROUP
    assert meta.row_group(0).column(0).compression == "ZSTD"
    assert meta.created_by.startswith("aviator-neck")
    # Columnar and compressed: well under the CSV's size.
    size = (folder / "outputs.parquet").stat().st_size
    assert size < 0.5 * (folder / "outputs.csv").stat().st_size


def test_parquet_alone_and_with_a_selection(tmp_path):
    run = acm_study(tmp_path, "--duration", "1", "--postures", "look-ahead", "--format", "parquet",
                    "--variables", "level.C7_T1.*", "--output-interval", "0.05")
    assert run.returncode == 0, run.stderr
    folder = tmp_path / "look-ahead"
    assert not (folder / "outputs.csv").exists()
    header, rows = read_parquet(folder / "outputs.parquet")
    assert header[:2] == ["time_s", "gz_g"]
    assert len(header) == 2 + 12 and all(h.startswith("level.C7_T1.") for h in header[2:])
    assert np.allclose(rows[:, 0], np.arange(21) * 0.05, rtol=0, atol=1e-12)
    assert (folder / "compression.png").is_file()


def test_an_unknown_format_is_refused_by_name(tmp_path):
    run = acm_study(tmp_path, "--duration", "0.1", "--format", "hdf5")
    assert run.returncode != 0
    assert "--format" in run.stderr and "parquet" in run.stderr, run.stderr
