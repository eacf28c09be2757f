"""The spatial model's bodies between MuJoCo's generalised coordinates and world-frame
vectors: a free body's pose and velocity, the tilting inner ring's axis and tilt rate,
and a force and moment put back as generalised forces (docs/reference/mjcf.md, "The
spatial model").

MuJoCo's conventions, checked against MuJoCo itself in
tests/dynamics/test_spatial_bodies.py:

- a free joint's qpos is the body's position (world) and its orientation quaternion
  (w, x, y, z); its qvel is the linear velocity (world) and the angular velocity in the
  body's own frame; its generalised force is the force (world) and the moment in the
  body's frame;
- the inner ring's joints are x, y, z slides and the hinges tilt_x then tilt_y, so its
  orientation is R_x(theta_x) R_y(theta_y) and its angular velocity theta_x' x +
  theta_y' R_x(theta_x) y (its spin is imposed in the contacts' kinematics, not a
  joint).

The roller's axis is its body's z axis, as in the planar model.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def quaternion_matrix(w, x, y, z):
    """The rotation matrix of a unit quaternion (w, x, y, z) (-).

    Parameters
    ----------
    w, x, y, z : float
        The quaternion's components (-), of unit norm.

    Returns
    -------
    numpy.ndarray
        R (3, 3) (-), body to world.
    """
    return np.array([
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
        [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
        [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)]])


@njit(cache=True)
def free_body(qpos, qvel, at_q, at_v):
    """A free body's position, rotation, linear and angular velocity, world frame.

    Parameters
    ----------
    qpos, qvel : numpy.ndarray
        MuJoCo's generalised positions and velocities (m, rad, m/s, rad/s: their joints'
        units).
    at_q, at_v : int
        The free joint's first qpos and first dof address.

    Returns
    -------
    tuple of numpy.ndarray
        The position (m), the rotation matrix R (-), the velocity (m/s) and the angular
        velocity (rad/s), each world frame.
    """
    rotation = quaternion_matrix(qpos[at_q + 3], qpos[at_q + 4], qpos[at_q + 5],
                                 qpos[at_q + 6])
    return (qpos[at_q:at_q + 3].copy(), rotation, qvel[at_v:at_v + 3].copy(),
            rotation @ qvel[at_v + 3:at_v + 6])


@njit(cache=True)
def inner_ring(qpos, qvel, at_q, at_v):
    """The inner ring's centre, axis, centre velocity and tilt rate, world frame.

    Parameters
    ----------
    qpos, qvel : numpy.ndarray
        MuJoCo's generalised positions and velocities (m, rad, m/s, rad/s: their joints'
        units).
    at_q, at_v : int
        The ring's first qpos and first dof address (its x slide; the slides, then
        tilt_x and tilt_y, follow).

    Returns
    -------
    tuple of numpy.ndarray
        The centre (m), the unit axis (-), the centre's velocity (m/s) and the angular
        velocity of the tilts (rad/s).
    """
    tx, ty = qpos[at_q + 3], qpos[at_q + 4]
    cx, sx, cy, sy = math.cos(tx), math.sin(tx), math.cos(ty), math.sin(ty)
    axis = np.array([sy, -sx * cy, cx * cy])           # R_x(tx) R_y(ty) z
    y_turned = np.array([0.0, cx, sx])                 # R_x(tx) y
    rate = qvel[at_v + 3] * np.array([1.0, 0.0, 0.0]) + qvel[at_v + 4] * y_turned
    return qpos[at_q:at_q + 3].copy(), axis, qvel[at_v:at_v + 3].copy(), rate


@njit(cache=True)
def add_free_body_wrench(qfrc, at_v, rotation, force, moment):
    """Add a force and a moment about a free body's centre to its generalised forces.

    Parameters
    ----------
    qfrc : numpy.ndarray
        The generalised forces (N, N m: their dofs' units), added to in place.
    at_v : int
        The free joint's first dof address.
    rotation : numpy.ndarray
        The body's rotation matrix R (-).
    force, moment : numpy.ndarray
        The force (N) and the moment about the body's centre of mass (N m), world frame
        (the centre of mass is the body's origin in this model).
    """
    qfrc[at_v:at_v + 3] += force
    qfrc[at_v + 3:at_v + 6] += rotation.T @ moment
