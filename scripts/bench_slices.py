"""Cost of the sliced roller-race contact against the planar law, per roller.

Usage: .venv/bin/python scripts/bench_slices.py [--slices 1 4 8 16 32]

For the default bearing's heaviest inner-race contact at 24000 r/min and 900 N
(scripts/slice_convergence.py), aligned and tilted by 1 mrad, prints the time of one
whole-roller evaluation of the planar law (``contact.line_contact``) and of the sliced
contact at each slice count (``contact.roller_slices.sliced_contact``, n evaluations of
the law over l/n), and their ratio; then both with the planar kernel's memo per contact
(per slice), the gaps moving by 0.1 nm between calls as between integrator stages; all
measured in this run (best of several repeats).
The spatial step kernel is not built, so this is the race contacts' share of its cost,
not a step ratio; it bounds what slicing alone adds.
"""

from __future__ import annotations

import argparse
import time
import tomllib

import numpy as np
from numba import njit
from slice_convergence import FOLDER as FIGURES
from slice_convergence import LOAD_N, SPEED_RPM, crown

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.contact import MEMO_SIZE, line_contact, line_contact_memo, line_contact_parameters
from bearing_mj.contact.roller_slices import (SF_NORMAL, SLICE_FORCE_SIZE, slice_centres,
                                              slice_gaps, slice_spec, sliced_contact,
                                              sliced_contact_memo)
from bearing_mj.dynamics.kernel_parameters import law_specs
from bearing_mj.geometry.derived import derive_geometry
from bearing_mj.params import load_parameters
from bearing_mj.thermal.lubricant import film_viscosity

REPEATS = 7
CALLS = 2000


@njit(cache=False)  # always measure the current code
def _planar(n, gap, u_r, u_w, law):
    total = 0.0
    for i in range(n):
        f, t, p, _ = line_contact(gap + 1e-18 * i, 0.0, u_r, u_w, law)
        total += f + t + p
    return total


@njit(cache=False)
def _sliced(n, gaps, rates, u_r, u_w, axial, law, forces):
    total = 0.0
    for i in range(n):
        gaps[0] += 1e-18
        totals = sliced_contact(gaps, rates, u_r, u_w, axial, law, forces)
        total += totals[SF_NORMAL]
    return total


@njit(cache=False)
def _planar_memo(n, gap, u_r, u_w, law, memo):
    total = 0.0
    for i in range(n):   # stage-sized changes: 0.1 nm up and down
        f, t, p, _, _ = line_contact_memo(gap + 1e-10 * (i % 2), 0.0, u_r, u_w, law, memo, 0)
        total += f + t + p
    return total


@njit(cache=False)
def _sliced_memo(n, gaps, rates, u_r, u_w, axial, law, memo, forces):
    total = 0.0
    for i in range(n):
        step = 1e-10 if i % 2 else -1e-10
        for k in range(gaps.shape[0]):
            gaps[k] += step
        totals = sliced_contact_memo(gaps, rates, u_r, u_w, axial, law, memo, forces)
        total += totals[SF_NORMAL]
    return total


def _best(run) -> float:
    """The best time of REPEATS runs of CALLS evaluations, per evaluation (s)."""
    best = float("inf")
    for _ in range(REPEATS):
        t = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - t)
    return best / CALLS


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--slices", type=int, nargs="+", default=[1, 4, 8, 16, 32])
    args = parser.parse_args()
    p = load_parameters(DEFAULT_PARAMETERS).replace(
        **{"operating.speed": SPEED_RPM * np.pi / 30, "operating.radial_load": LOAD_N})
    g = derive_geometry(p)
    spec = law_specs(p, g, film_viscosity(p))["law_inner"]
    whole = line_contact_parameters(spec)
    study = tomllib.loads((FIGURES / "run.toml").read_text(encoding="utf-8"))
    speed, gap = study["surface_speed_m_s"], study["middle_gap_um"] * 1e-6   # (m/s), (m)
    _planar(1, gap, speed, 0.99 * speed, whole)
    planar = _best(lambda: _planar(CALLS, gap, speed, 0.99 * speed, whole))
    memo = np.zeros(MEMO_SIZE)
    _planar_memo(1, gap, speed, 0.99 * speed, whole, memo)
    planar_memo = _best(lambda: _planar_memo(CALLS, gap, speed, 0.99 * speed, whole, memo))
    print(f"planar law, one whole roller: {planar * 1e9:.0f} ns; with its memo "
          f"(0.1 nm steps): {planar_memo * 1e9:.0f} ns")
    for tilt in (0.0, 1e-3):
        for n in args.slices:
            x = slice_centres(g.roller_length, n)
            gaps = np.zeros(n)
            slice_gaps(gap, tilt, x, crown(p, x), gaps)
            law = line_contact_parameters(slice_spec(spec, n))
            arrays = (gaps, np.zeros(n), np.full(n, speed), np.full(n, 0.99 * speed),
                      np.zeros(n), law, np.zeros((n, SLICE_FORCE_SIZE)))
            _sliced(1, *arrays)
            sliced = _best(lambda: _sliced(CALLS, *arrays))
            memos = np.zeros(n * MEMO_SIZE)
            _sliced_memo(1, *arrays[:6], memos, arrays[6])
            memoised = _best(lambda: _sliced_memo(CALLS, *arrays[:6], memos, arrays[6]))
            print(f"tilt {tilt * 1e3:g} mrad, {n:3d} slices: {sliced * 1e9:7.0f} ns "
                  f"({sliced / n * 1e9:4.0f} ns a slice), {sliced / planar:5.2f} x the planar "
                  f"law; with memos {memoised * 1e9:7.0f} ns, {memoised / planar_memo:5.2f} x "
                  "the planar law with its memo")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
