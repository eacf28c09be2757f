"""A roller's end faces against the outer ring's ribs and its pocket's ends, from the
bodies' spatial state (docs/reference/roller_ends.md).

Each end face (the disc of the roller's radius r at x = +-l/2 along its axis e) carries
quadrature points fixed in the roller (an equal-area polar grid). A counter-face is a
plane of normal nu (from the roller's side into the counter-body) at offset h from a
point o, bounded to the radii [rho_min, rho_max] from an axis (a rib: from the outer
ring's raceway down to its top; a pocket end: the cage's radial extent). A point q of
the face that has entered the plane by delta = (q - o) . nu - h, within those radii,
bears the foundation pressure of ``contact.end_face`` on its share of the face's area,
with its traction along the slide of the roller's material at q over the
counter-body's; the counter-body takes the opposite. A face whose every point is short
of the plane (its centre's delta plus r |nu across e| at most) is skipped.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...contact.end_face import face_traction, foundation_pressure
from .vectors import add, add_into, cross, dot, scale, sub


@njit(cache=True)
def face_reach(centre, face_x, face_y, origin, normal, offset, r):
    """How far the face's deepest point can have entered the plane (m).

    Parameters
    ----------
    centre, face_x, face_y : tuple of float
        The face's centre (m) and its two in-plane unit axes (-); numpy arrays of 3 too.
    origin, normal : tuple of float
        The plane's point o (m) and normal nu (-).
    offset : float
        h (m).
    r : float
        The face's radius (m).

    Returns
    -------
    float
        (centre - o) . nu - h + r |(face_x . nu, face_y . nu)| (m).
    """
    a, b = dot(face_x, normal), dot(face_y, normal)
    return dot(sub(centre, origin), normal) - offset + r * math.sqrt(a * a + b * b)


@njit(cache=True)
def end_face(centre, face_x, face_y, points, area, roller, plane, band, counter, law,
             on_roller, on_counter):
    """One end face on one counter-face, its points' forces added to both wrenches.

    The roller's and the counter-body's wrenches take them.

    Parameters
    ----------
    centre, face_x, face_y : tuple of float
        The face's centre (m) and its in-plane unit axes, the roller's x and y (-);
        numpy arrays of 3 too, as every vector here.
    points : numpy.ndarray
        The quadrature points (x, y) in the face's axes, flat (m).
    area : float
        Each point's share of the face (m^2).
    roller : tuple
        The roller's centre (m), velocity (m/s), angular velocity (rad/s).
    plane : tuple
        The counter-face's point o (m), normal nu (-) and offset h (m).
    band : tuple
        The axis the radii are measured from: a point on it (m), its direction (-), and
        rho_min, rho_max (m).
    counter : tuple
        The counter-body's centre (m), velocity (m/s), angular velocity (rad/s).
    law : tuple of float
        The foundation modulus k (N/m^3), Hunt-Crossley c_H (s/m), mu (-), v_0 (m/s).
    on_roller, on_counter : numpy.ndarray
        The wrenches about the roller's and the counter-body's centres, added to
        (force, then moment: N and N m, the wrench's units).

    Returns
    -------
    tuple of float
        The normal force (N) and the absorbed power (W).
    """
    p, v, omega = roller
    origin, normal, offset = plane
    axis_point, axis, rho_min, rho_max = band
    c_centre, c_v, c_omega = counter
    modulus, hunt_crossley, friction, smoothing = law
    force_sum, absorbed = 0.0, 0.0
    for i in range(points.size // 2):
        q = add(centre, add(scale(points[2 * i], face_x), scale(points[2 * i + 1], face_y)))
        depth = dot(sub(q, origin), normal) - offset
        if depth <= 0.0:
            continue
        d = sub(q, axis_point)
        radial = sub(d, scale(dot(d, axis), axis))
        rho = math.sqrt(dot(radial, radial))
        if rho < rho_min or rho > rho_max:
            continue
        relative = sub(add(v, cross(omega, sub(q, p))),
                       add(c_v, cross(c_omega, sub(q, c_centre))))
        rate = dot(relative, normal)
        pressure = foundation_pressure(depth, rate, modulus, hunt_crossley)
        if pressure == 0.0:
            continue
        slide = sub(relative, scale(rate, normal))
        speed = math.sqrt(dot(slide, slide))
        force = scale(-(pressure * area), normal)
        if speed > 0.0:
            force = sub(force, scale(face_traction(pressure, speed, friction, smoothing)
                                     * area / speed, slide))
        add_into(on_roller, 0, force)
        add_into(on_roller, 3, cross(sub(q, p), force))
        add_into(on_counter, 0, scale(-1.0, force))
        add_into(on_counter, 3, scale(-1.0, cross(sub(q, c_centre), force)))
        force_sum += pressure * area
        absorbed -= dot(force, relative)
    return force_sum, absorbed


def face_points(radius: float, rings: int = 4, angles: int = 16) -> tuple[np.ndarray, float]:
    """An equal-area polar grid over a disc: the points (x, y), flat, and each one's area.

    Ring i at the radius that halves its annulus' area, ``angles`` points on it, the
    rings staggered by half a spacing.

    Parameters
    ----------
    radius : float
        The disc's radius (m).
    rings, angles : int
        The grid's rings and points per ring.

    Returns
    -------
    tuple
        The points (2 rings angles,) (m) and each point's area (m^2).
    """
    rho = radius * np.sqrt((np.arange(rings) + 0.5) / rings)
    phi = 2.0 * np.pi * (np.arange(angles)[None, :] + 0.5 * (np.arange(rings)[:, None] % 2)) / angles
    xy = np.stack([rho[:, None] * np.cos(phi), rho[:, None] * np.sin(phi)], axis=-1)
    return np.ascontiguousarray(xy.reshape(-1)), math.pi * radius**2 / (rings * angles)
