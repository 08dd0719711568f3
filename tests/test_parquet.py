"""`odin-sim run --format parquet`: each run's samples as an Apache Parquet file, read here with
pyarrow (an importer independent of the Rust writer).

The file holds what the CSV holds: the same column names in the same order, every value the same
double (the CSV's shortest round-trip text parses back to the run's doubles, so the two must agree
bit for bit), `inside_region` as a Boolean; with --record-every N the same rows as the thinned
CSV; summary.json's metrics are the same, and it names the .parquet file instead of a .csv. A
folder of Parquet runs is refused by `odin-sim render` with a message saying so, and an unknown
format is refused naming the flag before anything is written."""
import csv
import json
import pathlib
import subprocess

import numpy as np
import pyarrow.parquet as pq
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONTROLLER = ROOT / "target" / "fmu" / "OdinRegionController.fmu"
RUNS = ["no_fault_region", "no_fault_conventional", "fault_region", "fault_conventional"]


def run(bins, out, *extra):
    # 30.05 s: 3006 samples, the last (k = 3005) on no multiple of 10.
    args = [str(bins.odin_sim), "run", "--no-images", "--quiet", "--duration", "30.05", "--fault", "1@10",
            "--fault", "5@10", "--fmu", str(CONTROLLER), "--out", str(out), *extra]
    r = subprocess.run(args, capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode == 0, r.stderr
    return r


def read_csv(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], np.array(rows[1:], dtype=np.float64)


def summaries(out):
    runs = json.loads((out / "summary.json").read_text())
    for r in runs:
        del r["wall_time_s"]
        r.pop("record_every", None)
    return runs


@pytest.fixture(scope="module")
def folders(debug_bins, tmp_path_factory):
    base = tmp_path_factory.mktemp("parquet")
    out = {name: base / name for name in ("csv", "parquet", "parquet10")}
    run(debug_bins, out["csv"])
    printed = run(debug_bins, out["parquet"], "--format", "parquet").stdout
    assert "(Parquet per run, summary.json)" in printed, printed
    run(debug_bins, out["parquet10"], "--format", "parquet", "--record-every", "10")
    return out


def test_the_parquet_file_holds_the_csvs_columns_and_doubles(folders):
    for name in RUNS:
        header, values = read_csv(folders["csv"] / f"{name}.csv")
        table = pq.read_table(folders["parquet"] / f"{name}.parquet")
        assert table.column_names == header, name
        assert table.num_rows == values.shape[0] == 3006, name
        for k, column in enumerate(header):
            field = table.schema.field(column)
            assert not field.nullable, column
            got = table.column(column).to_numpy()
            if column == "inside_region":
                assert str(field.type) == "bool", field
                assert np.array_equal(got.astype(np.float64), values[:, k]), f"{name}: {column}"
            else:
                assert str(field.type) == "double", field
                # Bit for bit: the same doubles, compared as integers.
                assert np.array_equal(got.view(np.int64), values[:, k].view(np.int64)), f"{name}: {column}"
        meta = table.schema.metadata
        assert meta[b"odin-region.record"] == b"1" and meta[b"odin-region.writer"].startswith(b"run-record ")
        # Smaller than the text: 8 bytes a value, compressed.
        assert (folders["parquet"] / f"{name}.parquet").stat().st_size < 0.7 * (folders["csv"] / f"{name}.csv").stat().st_size


def test_record_every_thins_the_parquet_file_as_it_thins_the_csv(folders):
    for name in RUNS:
        _, values = read_csv(folders["csv"] / f"{name}.csv")
        rows = list(range(0, values.shape[0], 10)) + [values.shape[0] - 1]
        table = pq.read_table(folders["parquet10"] / f"{name}.parquet")
        t = table.column("t").to_numpy()
        assert np.array_equal(t, values[rows, 0]), name
        assert np.array_equal(table.column("eta_1").to_numpy(), values[rows, 1]), name


def test_summary_json_has_the_same_metrics_and_names_the_parquet_file(folders):
    by_csv, by_parquet = summaries(folders["csv"]), summaries(folders["parquet"])
    assert [r.pop("csv") for r in by_csv] == [f"{n}.csv" for n in RUNS]
    assert [r.pop("parquet") for r in by_parquet] == [f"{n}.parquet" for n in RUNS]
    assert by_parquet == by_csv
    assert summaries(folders["parquet10"])[0]["parquet"] == "no_fault_region.parquet"
    manifest = json.loads((folders["parquet"] / "manifest.json").read_text())
    assert manifest["complete"] is True
    assert sorted(f["name"] for f in manifest["files"]) == sorted([f"{n}.parquet" for n in RUNS] + ["summary.json"])
    for f in manifest["files"]:
        assert (folders["parquet"] / f["name"]).stat().st_size == f["bytes"]


def test_render_refuses_a_parquet_folder_and_a_bad_format_is_refused_naming_the_flag(debug_bins, folders, tmp_path):
    r = subprocess.run([str(debug_bins.odin_sim), "render", str(folders["parquet"]), "--out", str(tmp_path / "img")],
                       capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert r.returncode != 0
    assert "only Parquet files" in r.stderr and "--format parquet" in r.stderr, r.stderr
    out = tmp_path / "never"
    r = subprocess.run([str(debug_bins.odin_sim), "run", "--quiet", "--format", "arrow", "--fmu", str(CONTROLLER),
                        "--out", str(out)], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert r.returncode == 2 and "--format" in r.stderr and "parquet" in r.stderr, r.stderr
    assert not out.exists()
