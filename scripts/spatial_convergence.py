"""Time-step and slice convergence of the spatial kernel's results (issue 28, item 6;
docs/validation/spatial_convergence.md).

    .venv/bin/python scripts/spatial_convergence.py [--workers 2]

At 24000 r/min with 100 N (the inner ring misaligned by 1 mrad) and 900 N (aligned),
each from its settled planar run and with the skew study's seeds
(scripts/skew_study.py), the spatial kernel runs ``--transient-ms`` and a window of
``--window-ms`` at 8, 16, 24 and 32 slices per roller with the default 2 us step, and
at 24 slices with 1 us. The window's measures (the skew study's) go to
docs/figures/spatial_convergence/ with the study's record; a rerun takes the cases
already in ``--work``.
"""

from __future__ import annotations

import csv
import json
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from skew_study import point_parameters, spatial_case, study_arguments
from validation_pages import new_record, write_pages, write_record

from bearing_mj.dynamics import Simulation

POINTS = ((100.0, 1.0), (900.0, 0.0))            # (load N, misalignment mrad)
CASES = ((8, 2e-6), (16, 2e-6), (24, 2e-6), (32, 2e-6), (24, 1e-6))   # (slices, step s)
COLUMNS = ("load_N", "misalignment_mrad", "slices", "timestep_us", "status",
           "roller_skew_deg_rms", "roller_skew_deg_max_abs", "roller_tilt_deg_rms",
           "pocket_peak_force_N", "flange_peak_force_N", "pocket_loss_W",
           "roller_end_loss_W", "total_loss_W", "cage_slip", "spatial_wall_s")


def point(load_N: float, misalignment_mrad: float, transient_s: float, window_s: float,
          work: Path) -> list[dict]:
    """Settle the planar run at the point; every (slices, step) case from it."""
    sim = Simulation(point_parameters("V", load_N))
    sim.run()
    rows = []
    for slices, dt in CASES:
        path = work / f"{load_N:g}N_{slices}_{dt * 1e6:g}us.json"
        if path.exists():
            rows.append(json.loads(path.read_text()))
            continue
        t = time.perf_counter()
        row = {"load_N": load_N, "misalignment_mrad": misalignment_mrad, "slices": slices,
               "timestep_us": dt * 1e6,
               **spatial_case(sim, misalignment_mrad, transient_s, window_s, slices, dt),
               "spatial_wall_s": time.perf_counter() - t}
        path.write_text(json.dumps(row))
        rows.append(row)
        print(f"  {load_N:g} N, {slices} slices, {dt * 1e6:g} us: done", flush=True)
    return rows


def main() -> None:
    args = study_arguments(__doc__, "spatial_convergence")
    start = time.perf_counter()
    rows = []
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        futures = [pool.submit(point, load, mis, args.transient_ms * 1e-3,
                               args.window_ms * 1e-3, args.work) for load, mis in POINTS]
        for future in as_completed(futures):
            rows += future.result()
    rows.sort(key=lambda r: (r["load_N"], r["timestep_us"] != 2.0, r["slices"]))
    args.out.mkdir(parents=True, exist_ok=True)
    with (args.out / "results.csv").open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore", restval="")
        writer.writeheader()
        writer.writerows(rows)
    record = new_record("time-step and slice convergence of the spatial kernel",
                        ["python scripts/spatial_convergence.py"],
                        wall_time_min=round((time.perf_counter() - start) / 60, 1),
                        workers=args.workers)
    record |= {"transient_ms": args.transient_ms, "window_ms": args.window_ms}
    write_record(args.out, record)
    write_pages()


if __name__ == "__main__":
    main()
