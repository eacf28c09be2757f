"""How many slices a roller's race contact needs: the sliced law's load and moment
against the number of slices, for the default bearing's heaviest inner-race contact.

    .venv/bin/python scripts/slice_convergence.py

The contact (contact.roller_slices): the default roller with its logarithmic crown
(geometry.roller_crown_*), on the inner race at 24000 r/min (ideal rolling, with a slide
of 1 % of the surface speed) with the film viscosity of the default set, its middle
pressed in as far as the aligned roller needs to carry the heaviest roller load of
ISO/TS 16281's laminae at 900 N and the default's running clearance at 25 C. That middle
gap is then kept while the roller tilts by 0 to 2 mrad against the race; each tilt is
cut into 1 to 128 slices, against 1024 as the reference. Stores
docs/figures/slice_convergence/ (results.csv, run.toml) and renders
docs/validation/slice_convergence.md (scripts/validation_pages.py).
"""

from __future__ import annotations

import csv
import math
import time
from pathlib import Path

import numpy as np
from scipy.optimize import brentq
from validation_pages import new_record, write_pages, write_record

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.checks.clearance import clearance_chain
from bearing_mj.contact import line_contact_parameters
from bearing_mj.contact.roller_slices import (SF_NORMAL, SF_POWER, SF_ROLLING,
                                              SLICE_FORCE_SIZE, slice_centres, slice_gaps,
                                              slice_spec, sliced_contact)
from bearing_mj.dynamics.kernel_parameters import law_specs
from bearing_mj.thermal.lubricant import film_viscosity
from bearing_mj.geometry.derived import derive_geometry
from bearing_mj.params import load_parameters
from bearing_mj.quasistatic import ideal_kinematics
from bearing_mj.rating import crown_drop, johns_gohar_scale, lamina_loads, lamina_positions

ROOT = Path(__file__).resolve().parents[1]
FOLDER = ROOT / "docs" / "figures" / "slice_convergence"
COLUMNS = ("tilt_mrad", "slices", "normal_force_N", "moment_Nm", "rolling_force_N",
           "power_W", "force_change_percent", "moment_change_percent", "power_change_percent")
TILTS_MRAD = (0.0, 0.5, 1.0, 2.0)
SLICES = (1, 2, 4, 8, 12, 16, 24, 32, 48, 64, 128)
REFERENCE_SLICES = 1024
LOAD_N = 900.0
SPEED_RPM = 24000.0
#: The slide along the rolling direction, a share of the raceway's surface speed (-).
SLIDE_SHARE = 0.01
#: The criterion: from the chosen count on, load, moment and loss within this of the
#: reference (per cent).
CRITERION_PERCENT = 1.0


def crown(p, x):
    """The default roller's crown drop at ``x`` (m)."""
    g = p.geometry
    scale = johns_gohar_scale(g.roller_crown_design_load, g.roller_length,
                              derive_geometry(p).e_reduced_ring)
    return crown_drop(x, g.roller_length, scale, g.roller_crown_length_ratio,
                      g.roller_crown_end_drop)


def contact(p, spec, speed, middle_gap, tilt, slices):
    """(normal force N, moment about the middle N m, rolling force N, power W) at the
    surface speed ``speed`` (m/s) with a slide of SLIDE_SHARE of it."""
    x = slice_centres(p.geometry.roller_length, slices)
    gaps = np.zeros(slices)
    slice_gaps(middle_gap, tilt, x, crown(p, x), gaps)
    forces = np.zeros((slices, SLICE_FORCE_SIZE))
    totals = sliced_contact(gaps, np.zeros(slices), np.full(slices, speed),
                            np.full(slices, speed * (1.0 - SLIDE_SHARE)), np.zeros(slices),
                            line_contact_parameters(slice_spec(spec, slices)), forces)
    return (totals[SF_NORMAL], float(x @ forces[:, SF_NORMAL]), totals[SF_ROLLING],
            totals[SF_POWER])


def heaviest_roller_load(p) -> float:
    """The heaviest roller's load of ISO/TS 16281's laminae at LOAD_N (N); the laminae
    take the crown at both of a roller's contacts themselves (2 P)."""
    g = p.geometry
    x = lamina_positions(g.roller_length, 30)
    clearance = clearance_chain(p).running
    loads = lamina_loads(LOAD_N, g.roller_count, g.roller_length, clearance, crown(p, x))
    return float(loads.loads.sum(axis=1).max())


def figure(rows: list) -> None:
    """slice_convergence.png: each tilt's change of load, moment and loss against the
    number of slices, in per cent of the reference (log scales)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for ax, column, title in zip(axes, (6, 7, 8), ("roller load", "moment about the middle",
                                                    "dissipated power")):
        for colour, tilt in enumerate(TILTS_MRAD):
            pts = [(r[1], abs(r[column])) for r in rows
                   if r[0] == tilt and r[1] < REFERENCE_SLICES and r[column] != ""]
            if pts:
                ax.loglog(*zip(*pts), "o-", color=f"C{colour}", label=f"tilt {tilt:g} mrad")
        ax.axhline(CRITERION_PERCENT, color="k", lw=0.8, ls="--")
        ax.set(title=title, xlabel="slices per roller")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel(f"|change| against {REFERENCE_SLICES} slices (%)")
    axes[0].legend()
    fig.suptitle(f"Heaviest inner-race contact, {SPEED_RPM:g} r/min, {LOAD_N:g} N, "
                 f"default crowned roller, {100 * SLIDE_SHARE:g} % slide, middle gap held")
    fig.tight_layout()
    fig.savefig(FOLDER / "slice_convergence.png", dpi=110)
    plt.close(fig)


def main() -> int:
    started = time.perf_counter()
    p = load_parameters(DEFAULT_PARAMETERS).replace(
        **{"operating.speed": SPEED_RPM * math.pi / 30, "operating.radial_load": LOAD_N})
    g = derive_geometry(p)
    spec = law_specs(p, g, film_viscosity(p))["law_inner"]
    kin = ideal_kinematics(p.operating.speed, g.pitch_radius * 2, g.roller_radius * 2)
    speed = (p.operating.speed - kin.cage_speed) * g.inner_raceway_radius
    load = heaviest_roller_load(p)
    middle = brentq(lambda h: contact(p, spec, speed, h, 0.0, REFERENCE_SLICES)[0] - load,
                    -20e-6, 5e-6, xtol=1e-15)
    rows = []
    for tilt_mrad in TILTS_MRAD:
        ref = contact(p, spec, speed, middle, tilt_mrad * 1e-3, REFERENCE_SLICES)
        for n in SLICES + (REFERENCE_SLICES,):
            f, m, ft, power = contact(p, spec, speed, middle, tilt_mrad * 1e-3, n)
            rows.append([tilt_mrad, n, f, m, ft, power, 100 * (f - ref[0]) / ref[0],
                         100 * (m - ref[1]) / abs(ref[1]) if tilt_mrad else "",
                         100 * (power - ref[3]) / ref[3]])
        print(f"tilt {tilt_mrad} mrad: {ref[0]:.1f} N, {ref[1] * 1e3:.2f} N mm")
    FOLDER.mkdir(parents=True, exist_ok=True)
    with (FOLDER / "results.csv").open("w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(COLUMNS)
        writer.writerows(rows)
    record = new_record("slices of the heaviest inner-race contact at 24000 r/min, 900 N",
                        ["python scripts/slice_convergence.py"],
                        wall_time_min=round((time.perf_counter() - started) / 60, 2),
                        workers=1)
    record |= {"roller_load_N": load, "middle_gap_um": middle * 1e6,
               "surface_speed_m_s": speed, "slide_share": SLIDE_SHARE,
               "reference_slices": REFERENCE_SLICES, "criterion_percent": CRITERION_PERCENT}
    write_record(FOLDER, record)
    figure(rows)
    write_pages()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
