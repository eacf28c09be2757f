"""Cost of a full bearing step against a bare MuJoCo step of the same model, in one run.

    .venv/bin/python scripts/bench.py [--steps N] [--settle-s T]

Prints the full step (native numba callback with every contact law), a bare ``mj_step``
of the same model (same bodies, joints, geoms, integrator and step, no callback), their
ratio, measured twice: right after the cold (kinematic) start, where the outer-race
contacts are still pressed through their films, and after ``--settle-s`` of simulated
time at the default operating point (24000 r/min, 100 N), the state that warm-started
runs and coupling iterations spend their steps in. The JSON's ``ratio`` is the settled
one, ``ratio_cold_start`` the other. At both states also the scipy reference
integration (DOP853, rtol 1e-10, which MuJoCo's RK4 at the default step matches to 1 nm,
tests/dynamics/test_physics.py) of the same simulated interval against ours
(``scipy_ratio``, ``scipy_ratio_cold_start``). Then a whole cold run
(``Simulation.run()``: transient, settling and window, with the runner's bookkeeping)
against as many bare steps (``ratio_whole_cold_run``), with its simulated settle time
from cold (``settle_time_s``), and the cost per step for 13, 26 and 52 rollers. Then one
coupled point at the default operating point (``couple``, the secant loop of
docs/reference/coupling.md): its status, dynamics runs (the uncoupled one included),
simulated time of all its runs and wall time (``coupled_status``,
``coupled_dynamics_runs``, ``coupled_simulated_s``, ``coupled_wall_s``; the wall time
scales with the machine's load, the runs and simulated time do not; ``--no-couple``
skips it). Then the spatial kernel (docs/reference/kernel.md, "The spatial kernel") from
the settled planar state, its full step at the converged 24 slices per roller and at 8
against the planar full step measured in the same run (``spatial_step_ratio``, the goal
3.0, and ``spatial_step_ratio_8_slices``; ``--no-spatial`` skips it). The spatial
coupled point's keys (``spatial_coupled_dynamics_runs``, ``spatial_coupled_simulated_s``,
``spatial_coupled_wall_s``) are null: the coupling does not run the spatial model.
Last line: JSON.
"""

from __future__ import annotations

import argparse
import json
import math
import time

import mujoco

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.coupling import couple
from bearing_mj.dynamics import Simulation
from bearing_mj.dynamics.reference import reference_trajectory
from bearing_mj.dynamics.spatial.run import SpatialRun
from bearing_mj.params import load_parameters


def per_step_us(run, steps: int, repeats: int = 3) -> float:
    best = math.inf
    for _ in range(repeats):
        t = time.perf_counter()
        run(steps)
        best = min(best, time.perf_counter() - t)
    return best / steps * 1e6


def coupled_point(params) -> dict:
    """The coupled point at the default operating point: its status, runs, simulated and
    wall time."""
    t = time.perf_counter()
    solved = couple(params)
    wall = time.perf_counter() - t
    print(f"  coupled point: {solved.status}, {solved.dynamics_runs} dynamics runs, "
          f"{solved.thermal['simulated_time_s']:.3f} s simulated, {wall:.0f} s wall")
    return {"coupled_status": solved.status, "coupled_dynamics_runs": solved.dynamics_runs,
            "coupled_simulated_s": round(solved.thermal["simulated_time_s"], 4),
            "coupled_wall_s": round(wall, 1)}


def spatial_step(sim, steps: int) -> dict:
    """The spatial kernel's full step from the planar run's present state, at 24 and 8
    slices per roller, against the planar full step measured right after."""
    costs = {}
    for slices in (24, 8):
        run = SpatialRun(sim, slices=slices)
        run.step(50)  # compile (or load the cache), and leave the start
        costs[slices] = per_step_us(run.step, steps)
    planar = per_step_us(sim.step, steps)
    for slices, cost in costs.items():
        print(f"  spatial kernel, {slices:2d} slices per roller: {cost:8.2f} us per step, "
              f"{cost / planar:5.1f} x the planar full step ({planar:.2f} us)")
    return {"spatial_step_us": round(costs[24], 2), "planar_step_us": round(planar, 3),
            "spatial_step_ratio": round(costs[24] / planar, 2),
            "spatial_step_ratio_8_slices": round(costs[8] / planar, 2),
            "spatial_coupled_dynamics_runs": None, "spatial_coupled_simulated_s": None,
            "spatial_coupled_wall_s": None}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--settle-s", type=float, default=0.4,
                        help="simulated time before the settled measurement (s)")
    parser.add_argument("--no-couple", action="store_true",
                        help="skip the coupled point (several dynamics runs)")
    parser.add_argument("--no-spatial", action="store_true",
                        help="skip the spatial kernel's step")
    args = parser.parse_args()
    params = load_parameters(DEFAULT_PARAMETERS)
    sim = Simulation(params)
    print(f"default bearing, {params.solver.integrator} at {params.solver.timestep * 1e6:g} us, "
          f"{sim.model.nv} DOF")

    interval = 100 * params.solver.timestep

    def measure(label: str) -> tuple[float, float, float]:
        full = per_step_us(sim.step, args.steps)
        bare_data = mujoco.MjData(sim.model)
        bare_data.qpos[:], bare_data.qvel[:] = sim.data.qpos, sim.data.qvel
        bare = per_step_us(lambda n: mujoco.mj_step(sim.model, bare_data, nstep=n), args.steps)
        t = time.perf_counter()
        reference_trajectory(sim, interval, 2)
        scipy_time = time.perf_counter() - t
        ours = per_step_us(sim.step, 100) * 100e-6
        print(f"  {label}: full step {full:8.2f} us, bare step {bare:8.2f} us, "
              f"ratio {full / bare:5.2f}; scipy DOP853 for {interval * 1e3:g} ms "
              f"{scipy_time:.3f} s against ours {ours:.4f} s, ratio {scipy_time / ours:.1f}")
        return full, bare, scipy_time / ours

    sim.step(200)  # compile, and leave the ideal start
    cold_full, cold_bare, cold_scipy = measure("cold start (t = 0.4 ms)")
    sim.step(int(round(args.settle_s / params.solver.timestep)))
    full, bare, scipy_ratio = measure(f"settled (t = {sim.data.time:.2f} s)  ")

    # a whole cold run as a user starts it: transient, settling and window, with the
    # runner's own chunking and bookkeeping, against as many bare steps
    run_sim = Simulation(params)
    t = time.perf_counter()
    result = run_sim.run()
    run_wall = time.perf_counter() - t
    run_ratio = run_wall / (result.steps * bare * 1e-6)
    print(f"  whole cold run (settles at {result.settle_time_s:.2f} s, {result.steps} steps): "
          f"{run_wall:.1f} s, {run_wall / result.steps * 1e6:.2f} us per step, "
          f"ratio {run_ratio:.2f}")

    small = params.replace(**{"geometry.roller_diameter": 5e-3, "geometry.roller_length": 3.5e-3,
                              "pocket.length": 3.7e-3, "cage.inner_diameter": 116e-3,
                              "cage.outer_diameter": 122e-3, "pocket.alpha": math.pi / 2,
                              "pocket.beta": math.pi / 2})
    costs = {}
    for z in (13, 26, 52):
        s = Simulation(small.replace(**{"geometry.roller_count": z}))
        s.step(200)
        costs[z] = per_step_us(s.step, args.steps // 2)
        print(f"  {z:3d} rollers (D 5 mm, straight pockets): {costs[z]:8.2f} us per step, "
              f"{costs[z] / z:6.2f} us per roller")
    coupled = {} if args.no_couple else coupled_point(params)
    spatial = {} if args.no_spatial else spatial_step(sim, args.steps // 4)
    print(json.dumps({"full_step_us": round(full, 3), "bare_step_us": round(bare, 3),
                      "ratio": round(full / bare, 3),
                      "ratio_cold_start": round(cold_full / cold_bare, 3),
                      "ratio_whole_cold_run": round(run_ratio, 3),
                      "scipy_ratio": round(scipy_ratio, 2),
                      "scipy_ratio_cold_start": round(cold_scipy, 2),
                      "settle_time_s": (round(result.settle_time_s, 4)
                                        if result.settle_time_s is not None else None),
                      "per_roller_step_us": {str(z): round(c, 3) for z, c in costs.items()},
                      **coupled, **spatial}))


if __name__ == "__main__":
    main()
