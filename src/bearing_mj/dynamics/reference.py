"""An independent integration of the same planar equations of motion with scipy.

The model's mass matrix is diagonal (every centre of mass lies on its joint origin), so
M q'' = f(t, q, q') + M g with f the very kernel MuJoCo calls. Integrating this with
``solve_ivp`` (DOP853, tight tolerances) and comparing with MuJoCo's trajectory checks
the joints, frames, signs and force application of the MuJoCo model.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from ..mjcf.builder import GRAVITY
from . import layout as L
from .state_arrays import edge_plastic_history
from .kernel import bearing_forces
from .simulation import Simulation


def reference_trajectory(sim: Simulation, duration: float, samples: int,
                         rtol: float = 1e-10, atol: float = 1e-13):
    """Integrate from ``sim``'s present state for ``duration`` with scipy's DOP853.

    ``sim`` is not advanced. The kernel runs with one stage per call and a scratch state
    that starts from ``sim``'s history: the edge rounds' largest approaches and permanent
    sets (a law with a memory must start from the same one) and the mixture's speed (the
    start of its solve).

    Parameters
    ----------
    sim : Simulation
        The run whose model, parameters and present state are integrated.
    duration : float
        The time span (s).
    samples : int
        Evenly spaced output times, both ends included.
    rtol : float
        Relative tolerance (-).
    atol : float
        Absolute tolerance, on coordinates and velocities alike (in their units).

    Returns
    -------
    t : numpy.ndarray
        The output times (s).
    qpos, qvel : numpy.ndarray
        Shape (samples, nq): coordinates and velocities, slides in (m) and (m/s),
        hinges in (rad) and (rad/s).

    Raises
    ------
    RuntimeError
        The integration failed.
    """
    params = sim.kernel_params.copy()
    params[L.P_STAGE_COUNT] = 1.0
    state = np.zeros_like(sim.state)
    z = sim.geometry.roller_count
    edge_plastic_history(state, z)[:] = edge_plastic_history(sim.state, z)
    state[L.S_MIXTURE_SPEED] = sim.state[L.S_MIXTURE_SPEED]
    n = sim.model.nv
    masses = sim.dof_masses
    gravity = np.zeros(n)
    gravity[sim.y_dofs] = -GRAVITY
    qfrc = np.zeros(n)

    def rhs(t, y):
        q, v = y[:n], y[n:]
        bearing_forces(t, q, v, qfrc, params, state)
        return np.concatenate([v, qfrc / masses + gravity])

    return integrate_dop853(rhs, sim.data, duration, samples, rtol, atol)


def integrate_dop853(rhs, data, duration: float, samples: int, rtol: float, atol: float):
    """Integrate y' = rhs(t, y), y = (qpos, qvel), from MuJoCo's ``data`` with DOP853.

    Parameters
    ----------
    rhs : callable
        rhs(t, y) -> y' (the joints' units per second).
    data : mujoco.MjData
        The start: its time (s), qpos and qvel (the joints' units).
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
        (samples, nq) and (samples, nv) (the joints' units).

    Raises
    ------
    RuntimeError
        The integration failed.
    """
    nq = data.qpos.size
    t0 = data.time
    times = np.linspace(t0, t0 + duration, samples)
    y0 = np.concatenate([data.qpos, data.qvel])
    solution = solve_ivp(rhs, (t0, t0 + duration), y0, method="DOP853", t_eval=times,
                         rtol=rtol, atol=atol)
    if not solution.success:
        raise RuntimeError(f"reference integration failed: {solution.message}")
    return solution.t, solution.y[:nq].T, solution.y[nq:].T
