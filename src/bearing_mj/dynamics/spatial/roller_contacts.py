"""A roller's contacts in the spatial kernel: each race in slices, each pocket wall in
slices, their forces on the roller, the ring and the cage, and their powers
(docs/reference/kernel.md, "The spatial kernel").

Every function adds its forces to wrenches (6: force, N, then moment, N m) about a
body's centre in the world frame and returns the contact's powers; the absorbed power is
that of the forces as placed (-sum F . v over the bodies, the imposed spin's drive
included), so that the power balance closes to the integrator's accuracy.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...contact.edge_plastic import EDGE_PLASTIC_SIZE
from ...contact.line_contact_layout import LAW_FILM_CUTOFF, LAW_RADIUS, REGIME_CONTACT
from ...contact.line_contact_memo import MEMO_SIZE, line_contact_memo
from ...contact.roller_slices import slide_speeds
from ..layout import WALL_COUNT, WALL_SEGMENT_WIDTH, WS_EDGE_YIELD
from ..kernel.contacts import wall_geometry
from .vectors import add, add_into, cross, dot, scale, sub, vec
from .wall_slices import wall_slice

#: From one slice's wall memo (and edge history) to the next's (SLICE_STATE_FIELDS).
_MEMO_STRIDE = WALL_COUNT * MEMO_SIZE
_PLASTIC_STRIDE = WALL_COUNT * EDGE_PLASTIC_SIZE


@njit(inline="always")
def _race_slice(sense, ring, spin, radius, roller, r, x, drop):
    """Slice x's kinematics on a race (as ``race_slices``, in registers): its gap, gap
    rate, surface speeds, axial slide, and the normal n, tangent t, the levers of the
    roller's contact point and of the ring's, the slice's centre on the roller and the
    ring's axis point level with it."""
    centre, axis, ring_v, tilt_rate = ring
    p, e, v, omega = roller
    arm = scale(x, e)
    d = sub(add(p, arm), centre)
    radial = sub(d, scale(dot(d, axis), axis))
    rho = math.sqrt(dot(radial, radial))
    n = scale(1.0 / rho, radial)
    t = cross(axis, n)
    w = sub(sub(add(v, cross(omega, arm)), ring_v), cross(tilt_rate, d))
    q = add(d, scale(radius - rho, n))
    frame_q = add(ring_v, cross(tilt_rate, q))
    v_conj = dot(frame_q, t) + radius / rho * dot(w, t)
    lever = sub(arm, scale(sense * r, n))
    v_roller = add(v, cross(omega, lever))
    v_ring = add(frame_q, scale(spin, cross(axis, q)))
    return (sense * (rho - radius) - r + drop, sense * dot(w, n), dot(v_roller, t) - v_conj,
            dot(v_ring, t) - v_conj, dot(sub(v_roller, v_ring), axis), n, t, lever, q, arm,
            scale(dot(d, axis), axis))


@njit(cache=True)
def race_contact(inner, ring, spin, radius, roller, r, centres, drops, law, memo,
                 on_roller, on_ring):
    """One roller on one race, in slices, its forces added to roller's and ring's wrenches.

    The sliced law of ``contact.roller_slices`` on the kinematics of ``race_slices``, its
    forces placed as ``race_slices.roller_wrench`` and ``ring_wrench`` place them
    (tests/dynamics/test_spatial_race_slices.py checks the two against each other).

    Parameters
    ----------
    inner : bool
        True: the inner race; False: the fixed outer race.
    ring : tuple of tuple
        The ring's centre (m), axis (-), centre velocity (m/s) and tilt rate (rad/s).
    spin : float
        The ring's spin about its axis (rad/s).
    radius : float
        The raceway's radius (m).
    roller : tuple of tuple
        The roller's centre (m), axis (-), velocity (m/s) and angular velocity (rad/s).
    r : float
        The roller's radius (m).
    centres, drops : numpy.ndarray
        The slices' x_k and the crown's drop there (m).
    law : numpy.ndarray
        One slice's law (its layout's units).
    memo : numpy.ndarray
        The slices' memos, n of them (their units), renewed in place.
    on_roller, on_ring : numpy.ndarray
        The roller's and the ring's wrenches, added to (N and N m, the wrench's units).

    Returns
    -------
    tuple of float
        The summed normal force (N), the smallest gap (m), the drive's power, the law's
        friction and damping power and the rolling force's (W).
    """
    sense = 1.0 if inner else -1.0
    rolling_share = 2.0 * law[LAW_RADIUS]
    f, m = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    fg, mg = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    normal, smallest, p_law = 0.0, math.inf, 0.0
    for k in range(centres.shape[0]):
        gap, rate, u_r, u_w, axial, n, t, lever, q, arm, on_axis = _race_slice(
            sense, ring, spin, radius, roller, r, centres[k], drops[k])
        law_r, law_w, du, slide = slide_speeds(u_r, u_w, axial)
        fn, ft, power, _, resistance = line_contact_memo(gap, rate, law_r, law_w, law, memo,
                                                         k * MEMO_SIZE)
        rolling, along = (ft, 0.0) if axial == 0.0 else (ft * du / slide, ft * axial / slide)
        surface = add(add(scale(sense * fn, n), scale(rolling - resistance, t)),
                      scale(along, ring[1]))
        ring_surface = add(add(scale(-sense * fn, n), scale(-rolling - resistance, t)),
                           scale(-along, ring[1]))
        pressure = scale(rolling_share * resistance / r, t)
        ring_pressure = scale(rolling_share * resistance / radius, t)
        f = add(f, add(surface, pressure))
        m = add(m, add(cross(lever, surface), cross(arm, pressure)))
        fg = add(fg, add(ring_surface, ring_pressure))
        mg = add(mg, add(cross(q, ring_surface), cross(on_axis, ring_pressure)))
        normal += fn
        smallest = min(smallest, gap)
        p_law += power
    add_into(on_roller, 0, f)
    add_into(on_roller, 3, m)
    add_into(on_ring, 0, fg)
    add_into(on_ring, 3, mg)
    drive = -spin * dot(mg, ring[1])
    absorbed = drive - (dot(f, roller[2]) + dot(m, roller[3]) + dot(fg, ring[2])
                        + dot(mg, ring[3]))
    return normal, smallest, drive, p_law, absorbed - p_law


@njit(inline="always")
def _pocket_axes(cage, axis_in_cage, pitch):
    """Pocket k's radial, circumferential and axial directions and its centre, world."""
    cage_p, rotation, _, _ = cage
    c, s = axis_in_cage[0], axis_in_cage[1]
    radial = (rotation[0, 0] * c + rotation[0, 1] * s, rotation[1, 0] * c + rotation[1, 1] * s,
              rotation[2, 0] * c + rotation[2, 1] * s)
    tangent = (rotation[0, 1] * c - rotation[0, 0] * s, rotation[1, 1] * c - rotation[1, 0] * s,
               rotation[2, 1] * c - rotation[2, 0] * s)
    axial = (rotation[0, 2], rotation[1, 2], rotation[2, 2])
    return radial, tangent, axial, add(vec(cage_p), scale(pitch, radial))


@njit(cache=True)
def wall_contact(w, cage, roller, r, centres, pocket, params, seg_at, laws, state, at,
                 on_roller, on_cage):
    """One roller on one wall of its pocket, slice by slice, into both wrenches.

    Each slice's centre in its pocket's axes, the planar wall geometry there, its law
    and forces by :func:`.wall_slices.wall_slice`. The finite gap is 1-Lipschitz in the
    slice's place, which moves across the cage's axis by |x| |e x a| at most: the wall
    is skipped if the middle's gap less that is beyond the film's reach (an infinite
    middle gap bounds nothing: every slice is evaluated).

    Parameters
    ----------
    w : int
        The wall, 0-3 for a-d.
    cage : tuple of numpy.ndarray
        The cage's centre (m), rotation (-), velocity (m/s), angular velocity (rad/s).
    roller : tuple of numpy.ndarray
        The roller's centre (m), axis (-), velocity (m/s) and angular velocity (rad/s).
    r : float
        The roller's radius (m).
    centres : numpy.ndarray
        The slices' x_k (m).
    pocket : tuple
        The pocket's radial direction in the cage (-), the pitch radius (m), the wall's
        normal (m_t, m_r) (-) and its plane offset (m).
    params : numpy.ndarray
        The kernel's parameter array (its layout's units).
    seg_at : int
        Its walls' segment block's start.
    laws : tuple of numpy.ndarray
        One slice's law of the flat and of the edge round (their layout's units).
    state : numpy.ndarray
        The kernel's state (its layout's units).
    at : tuple of int
        Slice 0's flat memo, edge memo and edge history of this wall in ``state``.
    on_roller, on_cage : numpy.ndarray
        The roller's and the cage's wrenches, added to (N and N m, the wrench's units).

    Returns
    -------
    tuple
        The wall's normal force summed over its slices (N), whether a slice is in the
        contact regime, the smallest gap (m), the law's power and the rolling force's (W).
    """
    axis_in_cage, pitch, normal, offset = pocket
    radial, tangent, axial, origin = _pocket_axes(cage, axis_in_cage, pitch)
    p, e = vec(roller[0]), vec(roller[1])
    ws = seg_at + WALL_SEGMENT_WIDTH * w
    cutoff = laws[0][LAW_FILM_CUTOFF]
    d = sub(p, origin)
    middle = wall_geometry(dot(d, tangent), dot(d, radial), normal[0], normal[1], offset, r,
                           params, ws)[0]
    across = math.sqrt(max(0.0, 1.0 - dot(e, axial) ** 2))
    if math.isfinite(middle) and middle - np.max(np.abs(centres)) * across >= cutoff:
        return 0.0, False, middle, 0.0, 0.0
    motion = (vec(roller[2]), vec(roller[3]), vec(cage[0]), vec(cage[2]), vec(cage[3]))
    fn, contact, smallest, p_law, p_roll = 0.0, False, math.inf, 0.0, 0.0
    for i in range(centres.shape[0]):
        s = add(p, scale(centres[i], e))
        d = sub(s, origin)
        gap, mt, mr, phi, kappa = wall_geometry(dot(d, tangent), dot(d, radial), normal[0],
                                                normal[1], offset, r, params, ws)
        smallest = min(smallest, gap)
        if not gap < cutoff:
            continue
        f, regime, law_power, rolling = wall_slice(
            s, p, motion[0], motion[1], r, motion[2], motion[3], motion[4], axial,
            add(scale(mt, tangent), scale(mr, radial)), gap, phi, kappa, laws[0], laws[1],
            state, at[0] + i * _MEMO_STRIDE, at[1] + i * _MEMO_STRIDE,
            at[2] + i * _PLASTIC_STRIDE, params[ws + WS_EDGE_YIELD], on_roller, on_cage)
        fn += f
        contact = contact or regime == REGIME_CONTACT
        p_law += law_power
        p_roll += rolling
    return fn, contact, smallest, p_law, p_roll
