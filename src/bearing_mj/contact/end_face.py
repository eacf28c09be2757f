"""A roller's flat end face against a flat counter-face (a rib of a ring, the end of a
cage pocket): an elastic foundation under the face, sampled at quadrature points, with
Hunt-Crossley damping and smoothed Coulomb friction (docs/reference/roller_ends.md).

The face is rigid and the counter-face an elastic (Winkler) foundation: at a point of
the face that has entered the counter-face's plane by delta the pressure is
p = k delta (1 + c_H delta'), never pulling (Johnson 1985, *Contact Mechanics*, section
2.6, the simplified elastic foundation; Hunt & Crossley 1975, the damping that vanishes
with the approach). The foundation's modulus k matches the stiffness of a rigid circular
punch of the same area A on an elastic half-space, S = 2 a E* = a E' with a = sqrt(A/pi)
(Johnson 1985, section 3.8): k = S / A = E' / sqrt(pi A). A flat face pressed evenly then
has the punch's stiffness; a tilted one bears on the part that has entered. The traction
at each point is mu p along the sliding velocity, its sign smoothed over v_0
(:func:`.traction.smooth_sign`).
"""

from __future__ import annotations

import math

from numba import njit

from .traction import smooth_sign


def foundation_modulus(e_reduced: float, area: float) -> float:
    """The elastic foundation's modulus k = E' / sqrt(pi A) (N/m^3) of a face of area A.

    A rigid circular punch of radius a = sqrt(A / pi) on a half-space of reduced modulus
    E' = 2 E* has the stiffness S = 2 a E* = a E' (Johnson 1985, section 3.8); spread
    over A it is k = S / A.

    Parameters
    ----------
    e_reduced : float
        E', the pair's reduced modulus (Pa), as ``contact.hertz.reduced_modulus``.
    area : float
        The bearing face's area A (m^2).

    Returns
    -------
    float
        k (N/m^3).

    Raises
    ------
    ValueError
        A modulus or an area that is not positive.
    """
    if not (e_reduced > 0.0 and area > 0.0):
        raise ValueError(f"e_reduced={e_reduced!r}, area={area!r}: both must be > 0")
    return e_reduced / math.sqrt(math.pi * area)


@njit(cache=True, inline="always")
def foundation_pressure(depth, depth_rate, modulus, hunt_crossley):
    """The pressure p = k delta (1 + c_H delta') of the foundation, never negative (Pa).

    Parameters
    ----------
    depth : float
        delta, how far the point has entered the counter-face (m); <= 0 out of contact.
    depth_rate : float
        d delta / dt (m/s).
    modulus : float
        k (N/m^3), :func:`foundation_modulus`.
    hunt_crossley : float
        c_H (s/m).

    Returns
    -------
    float
        p (Pa).
    """
    if depth <= 0.0:
        return 0.0
    return max(0.0, modulus * depth * (1.0 + hunt_crossley * depth_rate))


@njit(cache=True, inline="always")
def face_traction(pressure, slide_speed, friction, smoothing):
    """The Coulomb traction's magnitude mu p sign(s), its sign smoothed (Pa).

    Parameters
    ----------
    pressure : float
        p (Pa).
    slide_speed : float
        s, the slide's speed (m/s).
    friction : float
        mu (-).
    smoothing : float
        v_0 (m/s).

    Returns
    -------
    float
        The traction opposing the slide (Pa), >= 0 for s >= 0.
    """
    return friction * pressure * smooth_sign(slide_speed, smoothing)
