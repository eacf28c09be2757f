"""Roller skew and tilt in the spatial kernel: V against straight pocket, at 24000 r/min
with 100 N and 900 N, the inner ring misaligned by 0, 1 and 2 mrad (issue 28's study,
uncoupled, docs/validation/spatial_skew.md).

    .venv/bin/python scripts/skew_study.py [--out docs/figures/spatial_skew] [--workers 2]

Each (pocket, load) settles a planar run at its point (``Simulation.run()``: the
default settling and window); from its end state each misalignment starts the spatial
kernel (``SpatialRun``, 24 slices per roller, crowned rollers) with every roller's axis
turned by a seed skew (the same seeds for every case: normal, 0.1 mrad standard
deviation, generator seed 28), runs ``--transient-ms`` and then measures a window of
``--window-ms``: the rollers' skew, tilt and axial position sampled every 0.1 ms, the
cage's tilt, the largest end-face forces on the ribs and the pocket ends, the largest
pocket wall force, the losses and the cage slip. Each case's row is kept in
``--work`` as it is done and a rerun takes it from there (delete that folder to start
over); the results table, the record and the figure go to ``--out``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import mujoco
import numpy as np
from skew_study_outputs import write_outputs

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.dynamics import Simulation
from bearing_mj.dynamics import layout as L
from bearing_mj.dynamics.cage_motion import cage_motion
from bearing_mj.dynamics.dofs import ROLLER_SPIN, roller_dof
from bearing_mj.dynamics.initial_state import ideal_cage_speed
from bearing_mj.dynamics.spatial import layout as S
from bearing_mj.dynamics.spatial.run import SpatialRun
from bearing_mj.mjcf import names
from bearing_mj.params import load_parameters
from bearing_mj.quasistatic.kinematics import cage_slip_ratio

SPEED_RPM = 24000.0
LOADS_N = (100.0, 900.0)
SHAPES = ("V", "straight")
MISALIGNMENTS_MRAD = (0.0, 1.0, 2.0)
SLICES = 24
SAMPLE_STEPS = 50
SEED, SEED_SKEW = 28, 1e-4


def point_parameters(shape: str, load_N: float):
    """The default set at 24000 r/min and ``load_N``, with its V pocket or a straight
    one (alpha = beta = 90 deg)."""
    p = load_parameters(DEFAULT_PARAMETERS).replace(**{
        "operating.speed": SPEED_RPM * math.pi / 30.0, "operating.radial_load": load_N})
    if shape == "straight":
        p = p.replace(**{"pocket.alpha": math.pi / 2, "pocket.beta": math.pi / 2})
    return p


def _seed_skews(run: SpatialRun) -> None:
    """Turn every roller's axis about its radial direction by its seed skew."""
    seeds = np.random.default_rng(SEED).normal(0.0, SEED_SKEW, run.roller_count)
    for k, angle in enumerate(seeds):
        at = run.model.joint(f"{names.roller(k)}_free").qposadr[0]
        p = run.data.qpos[at:at + 3].copy()
        radial = np.array([p[0], p[1], 0.0]) / math.hypot(p[0], p[1])
        turn, turned = np.zeros(4), np.zeros(4)
        mujoco.mju_axisAngle2Quat(turn, radial, angle)
        mujoco.mju_mulQuat(turned, turn, run.data.qpos[at + 3:at + 7].copy())
        run.data.qpos[at + 3:at + 7] = turned


def gyroscopic_rate(run: SpatialRun) -> float:
    """The rate at which the rollers' skew grows with no restraint (1/s).

    A roller of axial and transverse inertias I_z, I_t, spinning at omega_e about its
    own axis and carried round by the cage at Omega, turned by a small skew psi about
    its radial direction: its angular momentum, turned with the cage, asks a moment
    Omega (I_z omega_e - I_t Omega) psi about that direction. Without it,
    I_t psi'' = -Omega (I_z omega_e - I_t Omega) psi, which grows at
    sqrt(-Omega (I_z omega_e - I_t Omega) / I_t) where the roller spins against the
    orbit (omega_e < 0; a roller turning with the cage, omega_e = Omega, is stable as
    I_z > I_t). From the rollers' mean spin and the cage's at the run's start; 0 if
    stable."""
    _, pv = run.planar_view()
    omega_e = float(np.mean([pv[roller_dof(k) + ROLLER_SPIN] for k in range(run.roller_count)]))
    cage = float(pv[4])
    inertia = run.model.body(names.roller(0)).inertia
    stiffness = cage * (inertia[2] * omega_e - inertia[0] * cage)
    return math.sqrt(-stiffness / inertia[0]) if stiffness < 0.0 else 0.0


def _rms_skew(run: SpatialRun) -> float:
    skew = run.attitudes()[0]
    return float(np.sqrt((skew**2).mean()))


def early_growth(run: SpatialRun, steps: int, chunks: int) -> float:
    """The rms skew's growth rate over the run's first ``chunks`` x ``steps`` steps
    (1/s): the slope of its logarithm, fitted while it stays below 1 mrad."""
    dt = run.model.opt.timestep
    times, values = [0.0], [_rms_skew(run)]
    for i in range(chunks):
        run.step(steps)
        if values[-1] >= 1e-3:
            continue
        times.append((i + 1) * steps * dt)
        values.append(_rms_skew(run))
    return float(np.polyfit(times, np.log(values), 1)[0])


def _stats(name: str, values: np.ndarray, scale: float) -> dict[str, float]:
    a = np.abs(values) * scale
    return {f"{name}_mean_abs": float(a.mean()), f"{name}_rms": float(np.sqrt((a**2).mean())),
            f"{name}_max_abs": float(a.max())}


def _window_start(run: SpatialRun) -> None:
    """Start the window's statistics: wall peaks counted from here, end peaks reset."""
    at = int(run.kernel_params[S.spatial_at(run.kernel_params) + S.SP_SLICE_STATE])
    run.state[at + S.ST_END_RIB_PEAK] = 0.0
    run.state[at + S.ST_END_CAGE_PEAK] = 0.0
    run.state[L.S_PEAK_FORCE:L.S_PEAK_FORCE + L.WALL_COUNT] = 0.0
    run.state[L.S_STATS_ON] = 1.0


def _losses(run: SpatialRun, before: np.ndarray, ends_before: float, window_s: float):
    spent = (run.energies() - before) / window_s
    ends = (sum(run.end_energies()) - ends_before) / window_s
    pocket = float(spent[L.E_WALL:L.E_WALL + L.WALL_COUNT].sum() + spent[L.E_ROLLING_POCKET])
    total = float(spent.sum() - spent[L.E_DRIVE]) + ends
    return {"pocket_loss_W": pocket, "roller_end_loss_W": ends, "total_loss_W": total}


def spatial_case(sim: Simulation, misalignment_mrad: float, transient_s: float,
                 window_s: float, slices: int = SLICES, timestep: float | None = None,
                 clearance: float = math.nan) -> dict:
    """One misalignment from the settled planar run ``sim``: the window's measures (at
    ``slices`` per roller and, if given, another time step than the planar run's, s;
    the cage's stability index needs its guide's radial ``clearance``, m)."""
    run = SpatialRun(sim, slices=slices, misalignment=misalignment_mrad * 1e-3)
    if timestep is not None:
        run.model.opt.timestep = timestep
        run.kernel_params[L.P_TIMESTEP] = timestep
    _seed_skews(run)
    dt = run.model.opt.timestep
    gyroscopic = gyroscopic_rate(run)
    early_steps, chunks = 25, 20
    growth = early_growth(run, early_steps, chunks)
    run.step(int(round(transient_s / dt)) - early_steps * chunks)
    _window_start(run)
    before, ends_before = run.energies().copy(), sum(run.end_energies())
    samples = int(round(window_s / dt)) // SAMPLE_STEPS
    skew, tilt, axial, cage_tilt, cage_angle, cage = [], [], [], [], [], []
    for _ in range(samples):
        run.step(SAMPLE_STEPS)
        if run.state[L.S_DIVERGED] != 0.0:
            return {"status": "diverged", "diverged_at_s": float(run.state[L.S_DIVERGED_TIME])}
        s, t, z, c = run.attitudes()
        skew.append(s), tilt.append(t), axial.append(z), cage_tilt.append(c)
        pq, pv = run.planar_view()
        cage_angle.append(pq[4])
        cage.append((run.data.time, pq[2], pq[3], pv[4]))
    turned = np.unwrap(np.array(cage_angle))
    cage_speed = (turned[-1] - turned[0]) / ((samples - 1) * SAMPLE_STEPS * dt)
    rib, pocket_end = run.end_peaks()
    deg = 180.0 / math.pi
    motion = cage_motion(*np.array(cage).T, clearance)
    return {"status": "ok", "gyroscopic_rate_per_s": gyroscopic,
            "early_growth_rate_per_s": growth,
            **_stats("roller_skew_deg", np.array(skew), deg),
            **_stats("roller_tilt_deg", np.array(tilt), deg),
            "roller_axial_um_max_abs": float(np.abs(axial).max() * 1e6),
            "cage_tilt_deg_max_abs": float(max(cage_tilt) * deg),
            "cage_whirl_ratio": motion.whirl_ratio, "cage_stability_index": motion.stability_index,
            "cage_orbit_class": motion.orbit_class,
            "flange_peak_force_N": rib, "pocket_end_peak_force_N": pocket_end,
            "pocket_peak_force_N": float(run.state[L.S_PEAK_FORCE:L.S_PEAK_FORCE
                                                   + L.WALL_COUNT].max()),
            "cage_slip": cage_slip_ratio(cage_speed, ideal_cage_speed(sim.params, sim.geometry)),
            **_losses(run, before, ends_before, window_s)}


def point(shape: str, load_N: float, transient_s: float, window_s: float,
          work: Path) -> list[dict]:
    """Settle the planar run at (shape, load) and run every misalignment from it."""
    rows = []
    t = time.perf_counter()
    sim = Simulation(point_parameters(shape, load_N))
    planar = sim.run()
    settle_wall = time.perf_counter() - t
    for mis in MISALIGNMENTS_MRAD:
        t = time.perf_counter()
        row = {"pocket_shape": shape, "load_N": load_N, "speed_rpm": SPEED_RPM,
               "misalignment_mrad": mis, "planar_cage_slip": planar.cage_slip_rate,
               "planar_total_loss_W": sum(planar.losses_W.values()),
               "planar_cage_whirl_ratio": planar.cage.whirl_ratio,
               "planar_cage_stability_index": planar.cage.stability_index,
               "planar_cage_orbit_class": planar.cage.orbit_class,
               "planar_pocket_loss_W": sum(v for k, v in planar.losses_W.items()
                                           if k.startswith("wall_") or k == "rolling_pocket"),
               **spatial_case(sim, mis, transient_s, window_s,
                              clearance=planar.guide_radial_clearance_um * 1e-6),
               "planar_wall_s": settle_wall, "spatial_wall_s": time.perf_counter() - t}
        (work / f"{shape}_{load_N:g}N_{mis:g}mrad.json").write_text(json.dumps(row))
        rows.append(row)
    return rows


def _done(work: Path, shape: str, load_N: float) -> list[dict] | None:
    files = [work / f"{shape}_{load_N:g}N_{m:g}mrad.json" for m in MISALIGNMENTS_MRAD]
    if all(f.exists() for f in files):
        return [json.loads(f.read_text()) for f in files]
    return None


def study_arguments(description: str, name: str) -> argparse.Namespace:
    """The spatial studies' command line: where results and work go, the workers, the
    transient and the window (ms); the work folder made."""
    parser = argparse.ArgumentParser(description=description,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("docs/figures") / name)
    parser.add_argument("--work", type=Path, default=Path("build") / name)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--transient-ms", type=float, default=10.0)
    parser.add_argument("--window-ms", type=float, default=10.0)
    args = parser.parse_args()
    args.work.mkdir(parents=True, exist_ok=True)
    return args


def main() -> None:
    args = study_arguments(__doc__, "spatial_skew")
    start = time.perf_counter()
    rows, todo = [], []
    for shape in SHAPES:
        for load in LOADS_N:
            done = _done(args.work, shape, load)
            if done is None:
                todo.append((shape, load))
            else:
                rows += done
                print(f"{shape} pocket, {load:g} N: taken from {args.work}", flush=True)
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        futures = {pool.submit(point, shape, load, args.transient_ms * 1e-3,
                               args.window_ms * 1e-3, args.work): (shape, load)
                   for shape, load in todo}
        for future in as_completed(futures):
            shape, load = futures[future]
            rows += future.result()
            print(f"{shape} pocket, {load:g} N: done ({len(rows)} of "
                  f"{len(SHAPES) * len(LOADS_N) * len(MISALIGNMENTS_MRAD)} cases, "
                  f"{(time.perf_counter() - start) / 60:.1f} min)", flush=True)
    write_outputs(rows, args, (time.perf_counter() - start) / 60.0)


if __name__ == "__main__":
    main()
