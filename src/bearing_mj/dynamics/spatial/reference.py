"""An independent integration of the spatial equations of motion with scipy.

The spatial model's bodies each have their centre of mass at their origin on principal
axes, so their equations of motion need none of MuJoCo's dynamics: for a free body of
mass m and principal inertia I (its own frame), with the kernel's force F (world) and
moment tau (body frame) and gravity g,

    m v' = F + m g,    I omega' = tau - omega x (I omega)    (Euler's equations),
    p' = v,            q' = q (0, omega) / 2                 (the quaternion, w first),

and each of the inner ring's joints (x, y, z slides, the tilts) has its diagonal mass.
Integrating these with ``solve_ivp`` (DOP853) and comparing with MuJoCo's RK4 checks
the free joints' frames, MuJoCo's gyroscopic terms and the kernel's wrenches in the
spatial model (tests/dynamics/test_spatial_reference.py), as
:mod:`..reference` does for the planar model.
"""

from __future__ import annotations

import numpy as np

from .. import layout as L
from .. import state_arrays
from ..reference import integrate_dop853
from ...mjcf import names
from . import layout as S
from .step import spatial_forces


def _free_bodies(run) -> list[tuple[int, int, float, np.ndarray]]:
    """(first qpos, first dof, mass, principal inertia) of the cage and every roller."""
    m = run.model
    bodies = [names.CAGE] + [names.roller(k) for k in range(run.roller_count)]
    out = []
    for name in bodies:
        joint = m.joint(f"{name}_free")
        body = m.body(name)
        out.append((int(joint.qposadr[0]), int(joint.dofadr[0]), float(body.mass[0]),
                    np.array(body.inertia, dtype=float)))
    return out


def _quaternion_rate(q: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """q' = q (0, omega) / 2, omega in the body's frame."""
    w, x, y, z = q
    a, b, c = omega
    return 0.5 * np.array([-x * a - y * b - z * c, w * a + y * c - z * b,
                           w * b + z * a - x * c, w * c + x * b - y * a])


def _scratch_state(run) -> np.ndarray:
    """A fresh state that starts from ``run``'s history: the planar edges' plastic
    histories, the mixture's speed, and the slices' memos and histories."""
    state = np.zeros_like(run.state)
    z = run.roller_count
    state_arrays.edge_plastic_history(state, z)[:] = state_arrays.edge_plastic_history(
        run.state, z)
    state[L.S_MIXTURE_SPEED] = run.state[L.S_MIXTURE_SPEED]
    planar_size = state_arrays.state_size(z, 1, L.R_WIDTH)
    state[planar_size:] = run.state[planar_size:]
    return state


def spatial_reference_trajectory(run, duration: float, samples: int, rtol: float = 1e-10,
                                 atol: float = 1e-13):
    """Integrate the spatial run from its present state with scipy's DOP853.

    ``run`` is not advanced.

    Parameters
    ----------
    run : SpatialRun
        The run whose model, kernel parameters and present state are integrated.
    duration : float
        The time span (s).
    samples : int
        Evenly spaced output times, both ends included.
    rtol, atol : float
        The tolerances (-; the coordinates' and velocities' units).

    Returns
    -------
    t : numpy.ndarray
        The output times (s).
    qpos, qvel : numpy.ndarray
        (samples, nq) and (samples, nv): MuJoCo's coordinates, with unit quaternions,
        and velocities, a free body's angular velocity in its own frame (the joints'
        units).

    Raises
    ------
    RuntimeError
        The integration failed.
    """
    m = run.model
    params = run.kernel_params.copy()
    params[L.P_STAGE_COUNT] = 1.0
    state = _scratch_state(run)
    nq, nv = m.nq, m.nv
    free = _free_bodies(run)
    fixed_mass = m.dof_M0.copy()          # the ring's joints (the free bodies' set below)
    gravity = np.asarray(m.opt.gravity, dtype=float)
    qfrc = np.zeros(nv)
    ring_q = int(params[S.spatial_at(params) + S.SP_RING_QPOS])
    ring_v = int(params[S.spatial_at(params) + S.SP_RING_DOF])

    def rhs(t, y):
        q, v = y[:nq].copy(), y[nq:]
        for a, _, _, _ in free:
            q[a + 3:a + 7] /= np.linalg.norm(q[a + 3:a + 7])
        spatial_forces(t, q, v, qfrc, params, state)
        q_rate, v_rate = np.zeros(nq), qfrc / fixed_mass
        q_rate[ring_q:ring_q + 5] = v[ring_v:ring_v + 5]     # slides x, y, z; tilts
        for a, d, mass, inertia in free:
            omega = v[d + 3:d + 6]
            q_rate[a:a + 3] = v[d:d + 3]
            q_rate[a + 3:a + 7] = _quaternion_rate(q[a + 3:a + 7], omega)
            v_rate[d:d + 3] = qfrc[d:d + 3] / mass + gravity
            v_rate[d + 3:d + 6] = (qfrc[d + 3:d + 6] - np.cross(omega, inertia * omega)) / inertia
        v_rate[ring_v:ring_v + 3] += gravity
        return np.concatenate([q_rate, v_rate])

    return integrate_dop853(rhs, run.data, duration, samples, rtol, atol)
