"""A finished `odin-sim` run folder as one Rerun recording: `python -m odin_region.rerun OUT`
writes OUT/run.rrd (needs the extra: pip install 'odin_region[rerun]').

One file for the folder, every run of summary.json in it under its own name on one timeline `t`
(the run's time in s), so the viewer plays the region and the conventional run side by side:

    world                       ViewCoordinates FRD (x forward = north, y right = east, z down)
    world/<run>/path            the true path η[:3], a line strip (static)
    world/<run>/desired         the desired path η_d[:3], a line strip (static)
    world/<run>/region          sphere of radius κ_r (summary.json) about η_d[:3], per sample
    world/<run>/vehicle         Transform3D: η[:3] and the attitude R(φ, θ, ψ) as a quaternion
    world/<run>/vehicle/hull    the hull sphere (static, body frame)
    world/<run>/vehicle/thrust  an arrow per thruster at its mount (body frame), per sample
    plots/<run>/F_th_<i>        thruster force i (N), i = 1..8
    plots/<run>/error           ‖η − η_d‖ over all six components (m and rad, as summary.json's)
    plots/<run>/region_f        the region function f (≤ 0 inside)

Everything is sent with `send_columns`, one call per entity, so a 30 001-sample run costs a
few arrays, not 30 001 log calls. Rerun stores 3D positions as 32-bit floats (the scalars stay
64-bit). An .rrd opens in the Rerun viewer of its version or about the next one: regenerate it
from the run folder, do not archive it.
"""
import math
import pathlib
import sys
import time

import numpy as np

from . import _extra, _records, _run_file

RRD_NAME = "run.rrd"
TIMELINE = "t"
# The paper's ODIN (vehicle::OdinParams::paper): hull radius, vertical and horizontal thruster radii.
HULL_RADIUS = 0.31
THRUSTER_R = 0.381
THRUSTER_RZ = 0.508
# The mounts of render::frame::thruster_mounts, derived there from E (A.4) and written out here:
# per thruster (position signs, force direction signs) with s = sin 45°. Thrusters 1-4 sit at
# radius R_z in the body's horizontal plane and push horizontally, 5-8 at radius R and push up
# (-z); tests/test_rerun.py checks these against the ones `odin-sim report` embeds.
_MOUNT_SIGNS = (((1, -1), (1, 1)), ((-1, -1), (-1, 1)), ((-1, 1), (-1, -1)), ((1, 1), (1, -1)),
                ((1, -1), None), ((-1, -1), None), ((-1, 1), None), ((1, 1), None))
# The scene's arrow length: the largest |F| of the run is drawn 0.6 m long; a failed thruster
# has no force to scale by and is a fixed 0.25 m red arrow along its positive direction.
ARROW_M_AT_MAX = 0.6
FAILED_ARROW_M = 0.25
HORIZONTAL_RGBA = (0, 200, 255, 255)
VERTICAL_RGBA = (40, 80, 255, 255)
FAILED_RGBA = (255, 0, 0, 255)
_NEEDED = ("t", *(f"eta_{i}" for i in range(1, 7)), *(f"eta_d_{i}" for i in range(1, 7)),
           *(f"F_th_{i}" for i in range(1, 9)), "region_f", *(f"health_{i}" for i in range(1, 9)))


def thruster_mounts():
    """(positions, directions): two (8, 3) arrays in the body frame (m, unit vectors)."""
    s = math.sin(math.pi / 4)
    pos, dirs = [], []
    for i, (p, d) in enumerate(_MOUNT_SIGNS):
        radius = THRUSTER_RZ if i < 4 else THRUSTER_R
        pos.append((p[0] * radius * s, p[1] * radius * s, 0.0))
        dirs.append((d[0] * s, d[1] * s, 0.0) if d else (0.0, 0.0, -1.0))
    return np.array(pos), np.array(dirs)


def quaternions(eta):
    """Unit quaternions (x, y, z, w) of R(φ, θ, ψ) = R_z(ψ) R_y(θ) R_x(φ) (Fossen's zyx
    convention), one per row of eta (N, 6): q = q_z(ψ) q_y(θ) q_x(φ)."""
    cr, sr = np.cos(eta[:, 3] / 2), np.sin(eta[:, 3] / 2)
    cp, sp = np.cos(eta[:, 4] / 2), np.sin(eta[:, 4] / 2)
    cy, sy = np.cos(eta[:, 5] / 2), np.sin(eta[:, 5] / 2)
    return np.column_stack([sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy])


def _read_table(path):
    """The run file as a pyarrow Table (pyarrow comes with rerun-sdk)."""
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq
        return pq.read_table(path)
    import pyarrow.csv as pcsv
    return pcsv.read_csv(path)


def read_run(path):
    """The columns of one run file (CSV or Parquet) this export draws, by name, as float64
    arrays; a missing column is an error naming it and the file."""
    table = _read_table(path)
    missing = [c for c in _NEEDED if c not in table.column_names]
    if missing:
        raise ValueError(f"{path}: no column {', '.join(missing)} (an odin-sim run file has them)")
    if table.num_rows == 0:
        raise ValueError(f"{path}: no rows")
    return {c: table.column(c).to_numpy().astype(np.float64) for c in _NEEDED}


def _stack(cols, prefix, n):
    return np.column_stack([cols[f"{prefix}_{i}"] for i in range(1, n + 1)])


def _times(rr, t):
    # Nanoseconds rounded, not truncated: TimeColumn's own float path truncates t·1e9, which
    # puts 0.57 s at 569 999 999 ns.
    return [rr.TimeColumn(TIMELINE, duration=np.rint(t * 1e9).astype(np.int64).astype("timedelta64[ns]"))]


def _thrust_arrows(forces, health, directions):
    """Per sample and thruster: the arrow vector (N, 8, 3) and its colour (N, 8, 4)."""
    largest = np.abs(forces).max()
    scale = ARROW_M_AT_MAX / largest if largest > 0 else 0.0
    failed = health == 0
    length = np.where(failed, FAILED_ARROW_M, forces * scale)
    colours = np.where(np.arange(8) < 4, 0, 1)[None, :].repeat(len(forces), axis=0)
    palette = np.array([HORIZONTAL_RGBA, VERTICAL_RGBA, FAILED_RGBA], dtype=np.uint8)
    return length[:, :, None] * directions[None, :, :], palette[np.where(failed, 2, colours)]


def _log_world(rr, rec, name, cols, kappa_r):
    n = len(cols["t"])
    times = _times(rr, cols["t"])
    eta, eta_d = _stack(cols, "eta", 6), _stack(cols, "eta_d", 6)
    base = f"world/{name}"
    rec.log(f"{base}/path", rr.LineStrips3D([eta[:, :3]], colors=[(80, 220, 80)]), static=True)
    rec.log(f"{base}/desired", rr.LineStrips3D([eta_d[:, :3]], colors=[(150, 200, 255)]), static=True)
    # κ_r is the run's constant: its half sizes are static, the centres move with η_d.
    rec.log(f"{base}/region", rr.Ellipsoids3D.from_fields(half_sizes=[[kappa_r] * 3], colors=[(60, 110, 255, 70)]),
            static=True)
    rec.send_columns(f"{base}/region", indexes=times, columns=rr.Ellipsoids3D.columns(centers=eta_d[:, :3]))
    rec.send_columns(f"{base}/vehicle", indexes=times, columns=rr.Transform3D.columns(
        translation=eta[:, :3], quaternion=quaternions(eta)))
    rec.log(f"{base}/vehicle/hull", rr.Ellipsoids3D(half_sizes=[[HULL_RADIUS] * 3], colors=[(230, 200, 40)]),
            static=True)
    positions, directions = thruster_mounts()
    vectors, colours = _thrust_arrows(_stack(cols, "F_th", 8), _stack(cols, "health", 8), directions)
    rec.log(f"{base}/vehicle/thrust", rr.Arrows3D.from_fields(origins=positions), static=True)
    rec.send_columns(f"{base}/vehicle/thrust", indexes=times, columns=rr.Arrows3D.columns(
        vectors=vectors.reshape(-1, 3), colors=colours.reshape(-1, 4)).partition(np.full(n, 8)))


def _log_plots(rr, rec, name, cols):
    times = _times(rr, cols["t"])
    eta, eta_d = _stack(cols, "eta", 6), _stack(cols, "eta_d", 6)
    series = {f"F_th_{i}": cols[f"F_th_{i}"] for i in range(1, 9)}
    series["error"] = np.sqrt(((eta - eta_d) ** 2).sum(axis=1))
    series["region_f"] = cols["region_f"]
    for key, values in series.items():
        rec.send_columns(f"plots/{name}/{key}", indexes=times, columns=rr.Scalars.columns(scalars=values))


def export(out, rrd=None):
    """Writes the run folder `out` as one Rerun recording to `rrd` (default OUT/run.rrd) and
    returns its path. Refused, naming the file: a folder without summary.json or with an
    incomplete manifest, a summary entry without κ_r or a run file, a run file without a column
    the export draws. Run files are CSV or Parquet, as odin-sim wrote them."""
    rr = _extra("rerun", "rerun", "rerun-sdk", "rerun")
    out = pathlib.Path(out)
    records = _records(out)
    files = [out / _run_file(out, r, k) for k, r in enumerate(records)]
    runs = [(path.stem, read_run(path), _kappa_r(out, r, k)) for k, (path, r) in enumerate(zip(files, records))]
    rrd = pathlib.Path(rrd) if rrd is not None else out / RRD_NAME
    # Strict: a malformed column raises here instead of becoming a warning and a missing entity.
    strict = rr.strict_mode()
    rr.set_strict_mode(True)
    try:
        _write(rr, rrd, runs)
    except RuntimeError as e:
        # Rerun's file sink reports a failed write (a full disk) only here, at the flush.
        if rrd.is_file():
            rrd.unlink()
        raise OSError(f"{rrd}: could not write the recording: {e}") from e
    finally:
        rr.set_strict_mode(strict)
    return rrd


def _write(rr, rrd, runs):
    # Its own stream, not the global one: a caller's recording is left alone.
    rec = rr.RecordingStream("odin_region", send_properties=False)
    rec.save(rrd)
    rec.log("world", rr.ViewCoordinates.FRD, static=True)
    for name, cols, kappa_r in runs:
        _log_world(rr, rec, name, cols, kappa_r)
        _log_plots(rr, rec, name, cols)
    rec.flush()
    rec.disconnect()


def _kappa_r(out, record, k):
    """κ_r of summary.json's entry `k`: the region's radius."""
    value = record.get("kappa_r")
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not value >= 0:
        raise ValueError(f"{out / 'summary.json'}: entry [{k}].kappa_r must be a number >= 0, got {value!r}")
    return float(value)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or argv[0].startswith("-"):
        print("usage: python -m odin_region.rerun OUT  (writes OUT/run.rrd from the run folder OUT)", file=sys.stderr)
        return 2
    started = time.perf_counter()
    try:
        rrd = export(argv[0])
    except (OSError, ValueError, ImportError) as e:
        print(f"odin_region.rerun: {e}", file=sys.stderr)
        return 1
    print(f"wrote {rrd} ({rrd.stat().st_size / 1e6:.1f} MB, {time.perf_counter() - started:.2f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
