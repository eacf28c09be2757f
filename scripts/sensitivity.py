"""Sensitivity of the cage slip and the peak wall force to parameters the paper does not fix.

    .venv/bin/python scripts/sensitivity.py [--load-n 100]

The default bearing at 24000 r/min is settled once; the default set itself is then
restarted from that settled state, settled again and measured, and so is every
variation: each change is measured against the restarted default, which shares its
start, so that what the first settle left unsettled (the baseline row's own change)
is not read as the variation's effect. Every run is on its fits and
spinning at 25 C (as `bearing-mj simulate`), so a clearance is the cold one. Stores the
results in docs/figures/sensitivity_100N/ (the load in the name: results.csv and the
study record run.toml) and renders docs/validation/sensitivity_100N.md from them
(scripts/validation_pages.py).
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

from validation_pages import new_record, write_pages, write_record

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.dynamics import Simulation
from bearing_mj.params import load_parameters

ROOT = Path(__file__).resolve().parents[1]
COLUMNS = ("parameter", "value", "status", "cage_slip_rate", "cage_slip_stderr", "slip_change",
           "peak_wall_force_N", "collisions", "drive_power_W", "validity")

#: The reference row: the default set restarted from the baseline's settled state.
RESTARTED = "the default set, restarted from the baseline's settled state"
#: (label, dotted SI path, values in SI, values as printed)
VARIATIONS = [
    ("supply leakage fraction (starved films)", "lubricant.supply_leakage_fraction",
     [0.05, 0.2], ["0.05", "0.20"]),
    ("jet oil flow (supply layers)", "thermal.oil_flow", [0.5e-3 / 60, 4e-3 / 60],
     ["0.5 L/min", "4 L/min"]),
    ("starved-film exponent", "contact.starvation_exponent", [2.0, 3.8], ["2.0", "3.8"]),
    ("Eyring stress", "contact.eyring_stress", [2e6, 10e6], ["2 MPa", "10 MPa"]),
    ("limiting shear coefficient", "contact.limiting_shear_coefficient", [0.05, 0.1],
     ["0.05", "0.10"]),
    ("raceway composite roughness", "contact.composite_roughness_raceway", [0.05e-6, 0.2e-6],
     ["0.05 um", "0.20 um"]),
    ("rolling force of the films", "contact.rolling_resistance", ["ehl", "none"],
     ["EHL only", "none"]),
    ("squeeze-film coefficient", "contact.squeeze_film", ["paper"], ["paper's 3 pi/sqrt 2"]),
    ("stationary walls' torque factor", "lubricant.stationary_torque_factor", [0.33, 3.0],
     ["0.33", "3"]),
    ("oil fraction in the cavity", "lubricant.cavity_oil_fraction", [0.01, 0.05], ["1 %", "5 %"]),
    ("pocket edge radius", "pocket.edge_radius", [0.15e-3, 0.6e-3], ["0.15 mm", "0.6 mm"]),
    ("pocket clearance", "pocket.clearance", [30e-6, 100e-6], ["30 um", "100 um"]),
    ("diametral clearance, cold (default 130 um)", "geometry.diametral_clearance",
     [100e-6, 160e-6], ["100 um", "160 um"]),
    ("guide clearance (diametral, default 200 um)", "cage.guide_diametral_clearance",
     [150e-6, 270e-6, 400e-6], ["150 um", "270 um", "400 um"]),
]
#: Longest measurement window of every run of the study (cage revolutions): 5 instead of
#: the default 10, as in the uncertainty study (docs/validation/uncertainty.md); the window
#: ends earlier (from solver.window_min_revolutions on) once its standard errors allow.
WINDOW_REVOLUTIONS = 5.0


def measure(params, start=None):
    sim = Simulation(params)  # fitted and spinning at 25 C, as the command line runs it
    if start is not None:
        sim.set_start(start)
    t = time.perf_counter()
    result = sim.run()
    peak = max(w.peak_force_N for w in result.walls.values())
    collisions = sum(w.collision_count for w in result.walls.values())
    return result, peak, collisions, time.perf_counter() - t, sim.current_state()


def store(folder: Path, rows: list, load_n: float, wall_time_s: float) -> None:
    """The results table and the study record of the run, in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    s0 = rows[1][2].cage_slip_rate   # the restarted default: every row's reference
    with (folder / "results.csv").open("w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(COLUMNS)
        for i, (label, text, r, peak, collisions) in enumerate(rows):
            writer.writerow([label, text, r.status, r.cage_slip_rate, r.cage_slip_stderr,
                             r.cage_slip_rate - s0 if i != 1 else "", peak, collisions,
                             r.drive_power_W, r.validity])
    write_record(folder, new_record(
        f"one parameter at a time at 24000 r/min, {load_n:g} N",
        [f"python scripts/sensitivity.py --load-n {load_n:g}"],
        wall_time_min=round(wall_time_s / 60, 1), workers=1))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--load-n", type=float, default=100.0)
    args = parser.parse_args()
    started = time.perf_counter()
    base = load_parameters(DEFAULT_PARAMETERS).replace(**{
        "operating.radial_load": args.load_n, "solver.window_revolutions": WINDOW_REVOLUTIONS})
    result, peak, collisions, wall, start = measure(base)
    print(f"baseline: slip {result.cage_slip_rate:.4f}, peak {peak:.2f} N ({wall:.0f} s)",
          flush=True)
    rows = [("baseline (the default set)", "", result, peak, collisions)]
    r, pk, c, w, _ = measure(base, start)
    rows.append((RESTARTED, "", r, pk, c))
    print(f"{RESTARTED}: slip {r.cage_slip_rate:.4f}, peak {pk:.2f} N ({w:.0f} s)", flush=True)
    for label, path, values, printed in VARIATIONS:
        for value, text in zip(values, printed):
            r, pk, c, w, _ = measure(base.replace(**{path: value}), start)
            rows.append((label, text, r, pk, c))
            print(f"{label} = {text}: {r.status} slip {r.cage_slip_rate:.4f}, peak {pk:.2f} N"
                  f" ({w:.0f} s)", flush=True)
    store(ROOT / "docs" / "figures" / f"sensitivity_{args.load_n:g}N", rows, args.load_n,
          time.perf_counter() - started)
    for path in write_pages():
        print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
