"""The spatial model's bodies read from and written to MuJoCo's generalised coordinates,
checked against MuJoCo's own kinematics and mj_applyFT on the real spatial model."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from bearing_mj.dynamics.spatial.bodies import add_free_body_wrench, free_body, inner_ring
from bearing_mj.mjcf import build_model, names


@pytest.fixture(scope="module")
def moving(default_params):
    """The spatial model in a state where every body moves and turns (seeded)."""
    m = build_model(default_params, motion="spatial").model
    data = mujoco.MjData(m)
    rng = np.random.default_rng(7)
    for j in range(m.njnt):
        q, v = m.jnt_qposadr[j], m.jnt_dofadr[j]
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            data.qpos[q:q + 3] += rng.normal(0.0, 1e-4, 3)
            quat = rng.normal(size=4)
            data.qpos[q + 3:q + 7] = quat / np.linalg.norm(quat)
            data.qvel[v:v + 6] = rng.normal(0.0, [20, 20, 1, 500, 500, 3000])
        else:
            data.qpos[q] = rng.normal(0.0, 1e-3)
            data.qvel[v] = rng.normal(0.0, 0.1)
    mujoco.mj_forward(m, data)
    return m, data


def _velocity(m, data, body):
    """MuJoCo's (angular, linear) velocity of a body at its origin, world frame."""
    out = np.zeros(6)
    mujoco.mj_objectVelocity(m, data, mujoco.mjtObj.mjOBJ_BODY, body, out, 0)
    return out[:3], out[3:]


def test_a_free_bodys_pose_and_velocity_are_mujocos(moving):
    m, data = moving
    for name in (names.CAGE, names.roller(0), names.roller(13)):
        body = m.body(name).id
        j = m.body_jntadr[body]
        p, rotation, v, omega = free_body(data.qpos, data.qvel, m.jnt_qposadr[j],
                                          m.jnt_dofadr[j])
        assert p == pytest.approx(data.xpos[body], abs=1e-15)
        assert rotation == pytest.approx(data.xmat[body].reshape(3, 3), abs=1e-12)
        angular, linear = _velocity(m, data, body)
        assert omega == pytest.approx(angular, rel=1e-12, abs=1e-9)
        assert v == pytest.approx(linear, rel=1e-12, abs=1e-12)


def test_the_inner_rings_axis_and_tilt_rate_are_mujocos(moving):
    m, data = moving
    body = m.body(names.INNER_RING).id
    j = m.body_jntadr[body]
    centre, axis, v, rate = inner_ring(data.qpos, data.qvel, m.jnt_qposadr[j],
                                       m.jnt_dofadr[j])
    assert centre == pytest.approx(data.xpos[body], abs=1e-15)
    assert axis == pytest.approx(data.xmat[body].reshape(3, 3)[:, 2], abs=1e-12)
    angular, linear = _velocity(m, data, body)
    assert rate == pytest.approx(angular, rel=1e-12, abs=1e-12)
    assert v == pytest.approx(linear, rel=1e-12, abs=1e-12)


def test_a_wrench_becomes_mujocos_generalised_force(moving):
    m, data = moving
    body = m.body(names.roller(5)).id
    j = m.body_jntadr[body]
    force, moment = np.array([3.0, -40.0, 0.7]), np.array([0.02, -0.005, 0.11])
    ours = np.zeros(m.nv)
    add_free_body_wrench(ours, m.jnt_dofadr[j], data.xmat[body].reshape(3, 3), force, moment)
    theirs = np.zeros(m.nv)
    mujoco.mj_applyFT(m, data, force, moment, data.xpos[body], body, theirs)
    assert ours == pytest.approx(theirs, rel=1e-12, abs=1e-15)
