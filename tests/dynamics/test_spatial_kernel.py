"""The spatial kernel against the planar one, on the real spatial model.

Locked (no force along the axis, no moment across it) and with straight rollers, the
spatial kernel's slices, free bodies and 3-D contact kinematics must give the planar
kernel's forces at the same state and follow the planar run step by step; unlocked it
must close its power balance to the integrator's accuracy (RK4: 16-fold per halved step
in the limit) and turn a skewed roller's skew on the pocket walls."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from bearing_mj.dynamics import Simulation
from bearing_mj.dynamics import layout as L
from bearing_mj.dynamics.dofs import roller_dof
from bearing_mj.dynamics.kernel import bearing_forces
from bearing_mj.dynamics.spatial.bodies import free_body
from bearing_mj.dynamics.spatial.run import SpatialRun
from bearing_mj.dynamics.spatial.step import spatial_forces
from bearing_mj.mjcf import names


@pytest.fixture(scope="module")
def planar(default_params):
    """The default bearing's planar run 2 ms from its start (its rollers strike no wall
    yet; one wall contact in the film regime)."""
    sim = Simulation(default_params)
    sim.step(1000)
    return sim


def _planar_forces(run: SpatialRun, qfrc: np.ndarray) -> np.ndarray:
    """The spatial forces on the planar model's coordinates (x, y and the moment about
    the body's own axis), and the rest (z and the moments across) apart."""
    m = run.model
    mapped = np.zeros(5 + 3 * run.roller_count)
    mapped[:2] = qfrc[:2]
    across = [qfrc[2:5]]
    joints = [(m.joint(f"{names.CAGE}_free"), 2)] + [
        (m.joint(f"{names.roller(k)}_free"), roller_dof(k)) for k in range(run.roller_count)]
    for joint, j in joints:
        d = joint.dofadr[0]
        mapped[j:j + 2] = qfrc[d:d + 2]
        mapped[j + 2] = qfrc[d + 5]
        across.append(qfrc[d + 2:d + 5])
    return mapped, np.concatenate(across)


def _evaluate(kernel, data, params, state, nv):
    qfrc = np.zeros(nv)
    kernel(data.time, data.qpos, data.qvel, qfrc, params, state.copy())
    return qfrc


@pytest.mark.parametrize("slices", [1, 8])
@pytest.mark.parametrize("locked", [True, False])
def test_straight_parallel_rollers_get_the_planar_forces(planar, slices, locked):
    """Locked or not: a roller parallel to the axis with no crown is symmetric about its
    middle, so its slices' forces sum to the planar contact's and leave nothing across."""
    run = SpatialRun(planar, slices=slices, locked=locked, crowned=False)
    expected = _evaluate(bearing_forces, planar.data, planar.kernel_params, planar.state,
                         planar.model.nv)
    got, across = _planar_forces(run, _evaluate(spatial_forces, run.data, run.kernel_params,
                                                run.state, run.model.nv))
    scale = np.abs(expected).max()
    assert np.abs(got - expected).max() < 1e-10 * scale
    assert np.abs(across).max() < 1e-10 * scale


def test_a_locked_run_follows_the_planar_run(planar):
    """2 ms of the locked spatial run (8 slices) against the planar run from one state."""
    sim = Simulation(planar.params, mounting="as_given")
    sim.set_start(planar.current_state())
    run = SpatialRun(sim, slices=8, locked=True, crowned=False)
    run.step(1000)
    sim.step(1000)
    qpos, qvel = run.planar_view()
    wrapped = np.angle(np.exp(1j * (qpos - sim.data.qpos)))   # the angles' turns apart
    position = np.delete(wrapped, [4] + [roller_dof(k) + 2 for k in range(run.roller_count)])
    assert np.abs(position).max() < 1e-12                      # m
    assert np.abs(qvel - sim.data.qvel).max() < 1e-6 * np.abs(sim.data.qvel).max()


def _balance(run: SpatialRun, steps: int) -> float:
    before, energies = run.mechanical_energy(), run.energies().copy()
    ends = sum(run.end_energies())
    run.step(steps)
    spent = run.energies() - energies
    drive = spent[L.E_DRIVE]
    ends = sum(run.end_energies()) - ends
    return (run.mechanical_energy() - before - (2.0 * drive - spent.sum() - ends)) / drive


def _skewed(run: SpatialRun, k: int, angle: float) -> None:
    """Turn roller k about its radial direction by ``angle`` (rad)."""
    joint = run.model.joint(f"{names.roller(k)}_free")
    at = joint.qposadr[0]
    p = run.data.qpos[at:at + 3]
    turn, turned = np.zeros(4), np.zeros(4)
    mujoco.mju_axisAngle2Quat(turn, p / np.linalg.norm(p), angle)
    mujoco.mju_mulQuat(turned, turn, run.data.qpos[at + 3:at + 7].copy())
    run.data.qpos[at + 3:at + 7] = turned


def test_the_power_balance_closes_as_rk4_does(planar):
    """Unlocked, crowned, one roller skewed by 1 mrad: the balance's residual over 0.2 ms
    falls at least 8-fold from 2 us to 1 us (fourth order: 16-fold)."""
    residuals = []
    for dt, steps in ((2e-6, 100), (1e-6, 200)):
        sim = Simulation(planar.params.replace(**{"solver.timestep": dt}), mounting="as_given")
        sim.set_start(planar.current_state())
        run = SpatialRun(sim, slices=8, crowned=True)
        _skewed(run, 0, 1e-3)
        run.step(1)
        residuals.append(abs(_balance(run, steps)))
    assert residuals[1] < residuals[0] / 8.0


def _skew(run: SpatialRun, k: int) -> float:
    """Roller k's axis turned towards the circumferential direction (rad)."""
    joint = run.model.joint(f"{names.roller(k)}_free")
    p, rotation, _, _ = free_body(run.data.qpos, run.data.qvel, joint.qposadr[0],
                                  joint.dofadr[0])
    radial = np.array([p[0], p[1], 0.0]) / np.hypot(p[0], p[1])
    return float(np.arcsin(rotation[:, 2] @ np.cross([0.0, 0.0, 1.0], radial)))


def test_a_skewed_roller_turns_further_until_its_walls_hold_it(planar):
    """The races do not restrain skew (it grows from 1 mrad); the pocket's walls do, on
    the diagonal of the pocket's clearance (tens of mrad), 2 ms on."""
    run = SpatialRun(planar, slices=8, crowned=True)
    _skewed(run, 0, -1e-3)
    seed = _skew(run, 0)
    run.step(500)
    grown = _skew(run, 0)
    run.step(500)
    held = _skew(run, 0)
    assert seed == pytest.approx(1e-3, rel=1e-9)
    assert grown > 3 * seed                   # grown, the same way, in 1 ms
    assert abs(held) < 0.1                    # held by the walls
    assert run.state[L.S_DIVERGED] == 0.0


def test_a_misalignment_stays_imposed_and_the_attitudes_read_the_axes(planar):
    """The ring's tilt is held where the run puts it; a roller's seeded skew reads back
    as its skew, with no tilt, and every roller starts in the bearing's middle plane."""
    run = SpatialRun(planar, slices=8, misalignment=1e-3)
    tilt_x = run.model.joint(f"{names.INNER_RING}_tilt_x").qposadr[0]
    skew, tilt, axial, cage_tilt = run.attitudes()
    assert np.abs(skew).max() < 1e-12 and np.abs(tilt).max() < 1e-12
    assert np.abs(axial).max() == 0.0 and cage_tilt < 1e-12
    _skewed(run, 3, 2e-3)
    skew, tilt, _, _ = run.attitudes()
    assert skew[3] == pytest.approx(-2e-3, rel=1e-9)
    assert abs(tilt[3]) < 1e-12
    run.step(200)
    assert run.data.qpos[tilt_x] == 1e-3
    assert run.state[L.S_DIVERGED] == 0.0
    tilted = Simulation(planar.params.replace(**{"operating.misalignment": 2e-3}),
                        mounting="as_given")
    assert SpatialRun(tilted, slices=1).data.qpos[tilt_x] == 2e-3   # the set's own
