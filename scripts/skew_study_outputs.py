"""The skew study's outputs (scripts/skew_study.py): its results table, its record and
its figure in docs/figures/spatial_skew/, then the validation pages rendered again."""

from __future__ import annotations

import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from validation_pages import new_record, write_pages, write_record  # noqa: E402

COLUMNS = ("pocket_shape", "load_N", "speed_rpm", "misalignment_mrad", "status",
           "roller_skew_deg_mean_abs", "roller_skew_deg_rms", "roller_skew_deg_max_abs",
           "roller_tilt_deg_mean_abs", "roller_tilt_deg_rms", "roller_tilt_deg_max_abs",
           "roller_axial_um_max_abs", "cage_tilt_deg_max_abs", "flange_peak_force_N",
           "pocket_end_peak_force_N", "pocket_peak_force_N", "pocket_loss_W",
           "roller_end_loss_W", "total_loss_W", "cage_slip", "planar_cage_slip",
           "planar_total_loss_W", "planar_pocket_loss_W", "gyroscopic_rate_per_s",
           "early_growth_rate_per_s", "cage_whirl_ratio", "cage_stability_index",
           "cage_orbit_class", "planar_cage_whirl_ratio", "planar_cage_stability_index",
           "planar_cage_orbit_class",
           "diverged_at_s", "planar_wall_s", "spatial_wall_s")
PANELS = (("roller_skew_deg_rms", "roller skew, rms (deg)"),
          ("roller_skew_deg_max_abs", "roller skew, largest (deg)"),
          ("roller_tilt_deg_rms", "roller tilt, rms (deg)"),
          ("pocket_peak_force_N", "largest pocket wall force (N)"),
          ("flange_peak_force_N", "largest roller end force on a rib (N)"),
          ("pocket_loss_W", "pocket loss (W)"))


def _sorted(rows: list[dict]) -> list[dict]:
    return sorted(rows, key=lambda r: (r["pocket_shape"] != "V", r["load_N"],
                                       r["misalignment_mrad"]))


def figure(rows: list[dict], folder, load_N: float, window_ms: float) -> None:
    """One figure per load: each panel a measure against the misalignment, V and
    straight pocket."""
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    for ax, (column, label) in zip(axes.flat, PANELS):
        for shape, marker in (("V", "o-"), ("straight", "s--")):
            pts = [(r["misalignment_mrad"], r[column]) for r in rows
                   if r["pocket_shape"] == shape and r["load_N"] == load_N
                   and r["status"] == "ok"]
            if pts:
                ax.plot(*zip(*pts), marker, label=f"{shape} pocket")
        ax.set(xlabel="inner ring misalignment (mrad)", ylabel=label)
        ax.set_ylim(bottom=0.0)
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend()
    fig.suptitle(f"Spatial model, 24000 r/min, {load_N:g} N, uncoupled: the last "
                 f"{window_ms:g} ms of each run, 24 slices per roller")
    fig.tight_layout()
    fig.savefig(folder / f"skew_{load_N:g}N.png", dpi=100)
    plt.close(fig)


def write_outputs(rows: list[dict], args, wall_min: float) -> None:
    """The table, the record (with the study's settings), the figures, the pages."""
    rows = _sorted(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    with (args.out / "results.csv").open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, restval="")
        writer.writeheader()
        writer.writerows(rows)
    record = new_record("roller skew and tilt in the spatial kernel at 24000 r/min",
                        ["python scripts/skew_study.py"], wall_time_min=round(wall_min, 1),
                        workers=args.workers)
    record |= {"transient_ms": args.transient_ms, "window_ms": args.window_ms,
               "slices_per_roller": 24, "seed_skew_mrad": 0.1, "seed": 28,
               "sample_ms": 0.1}
    write_record(args.out, record)
    for load in sorted({r["load_N"] for r in rows}):
        figure(rows, args.out, load, args.window_ms)
    write_pages()
