"""MuJoCo's RK4 on the spatial model against an independent integration of the same
equations (scipy's DOP853 with Euler's equations for the free bodies): the free joints'
frames, MuJoCo's gyroscopic terms and the spatial kernel's wrenches, as
tests/dynamics/test_physics.py checks the planar model."""

from __future__ import annotations

import mujoco
import numpy as np

from bearing_mj.dynamics import Simulation
from bearing_mj.dynamics import layout as L
from bearing_mj.dynamics.spatial.reference import spatial_reference_trajectory
from bearing_mj.dynamics.spatial.run import SpatialRun
from bearing_mj.mjcf import names


def _rotation_apart(a: np.ndarray, b: np.ndarray) -> float:
    """The angle between two orientations (rad)."""
    inverse, turn = np.zeros(4), np.zeros(4)
    mujoco.mju_negQuat(inverse, b)
    mujoco.mju_mulQuat(turn, a, inverse)
    return 2.0 * float(np.linalg.norm(turn[1:]))


def test_mujoco_follows_an_independent_integration_of_the_spatial_model(default_params):
    """0.1 ms from a settled-in state with one roller skewed by 1 mrad, 8 crowned slices:
    positions to 1 nm, orientations to 1 urad, velocities to 1e-4 of their scale. At
    0.125 us (RK4's own error below the comparison's, as in the planar check) with the
    edge rounds elastic (a plastic history depends on the states an integrator visits)."""
    params = default_params.replace(**{"solver.timestep": 0.125e-6,
                                       "materials.cage.yield_strength_MPa": 1e5,
                                       "materials.roller.yield_strength_MPa": 1e5})
    sim = Simulation(params)
    sim.step(2000)
    run = SpatialRun(sim, slices=8, crowned=True)
    joint = run.model.joint(f"{names.roller(0)}_free")
    at = joint.qposadr[0]
    turn, turned = np.zeros(4), np.zeros(4)
    radial = run.data.qpos[at:at + 3] / np.linalg.norm(run.data.qpos[at:at + 3])
    mujoco.mju_axisAngle2Quat(turn, radial, 1e-3)
    mujoco.mju_mulQuat(turned, turn, run.data.qpos[at + 3:at + 7].copy())
    run.data.qpos[at + 3:at + 7] = turned
    run.step(1)
    duration, samples = 0.1e-3, 3
    _, q_ref, v_ref = spatial_reference_trajectory(run, duration, samples)
    steps = round(duration / params.solver.timestep) // (samples - 1)
    q_mj, v_mj = [run.data.qpos.copy()], [run.data.qvel.copy()]
    for _ in range(samples - 1):
        run.step(steps)
        q_mj.append(run.data.qpos.copy())
        v_mj.append(run.data.qvel.copy())
    q_mj, v_mj = np.array(q_mj), np.array(v_mj)
    m = run.model
    bodies = [m.joint(f"{names.CAGE}_free")] + [m.joint(f"{names.roller(k)}_free")
                                               for k in range(run.roller_count)]
    translations = np.r_[0:3, [j.qposadr[0] + i for j in bodies for i in range(3)]]
    assert np.abs(q_mj[:, translations] - q_ref[:, translations]).max() < 1e-9
    apart = max(_rotation_apart(q_mj[s, j.qposadr[0] + 3:j.qposadr[0] + 7],
                                q_ref[s, j.qposadr[0] + 3:j.qposadr[0] + 7])
                for s in range(samples) for j in bodies)
    assert apart < 1e-6
    scale = np.abs(v_ref).max(axis=0) + 1e-3
    assert np.max(np.abs(v_mj - v_ref) / scale) < 1e-4
    assert run.state[L.S_DIVERGED] == 0.0
