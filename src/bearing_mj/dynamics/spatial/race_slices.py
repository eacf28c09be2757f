"""A roller's race contacts in slices, from the bodies' spatial state: each slice's gap,
its rate and its surface speeds (docs/reference/roller_slices.md, "From the bodies'
state"), and the force and moment the sliced law puts on the roller.

Vectors are world-frame 3-vectors (numpy arrays of 3). For slice k of a roller with its
centre at p and its axis e, the slice's centre is s_k = p + x_k e. Against a ring of
axis a through c (the inner ring: moving and tilting; the outer ring: fixed, a = z,
c = 0), with d = s_k - c:

- rho = |d - (d.a) a| is the slice centre's distance from the ring's axis, n the unit
  vector along it (from the axis outwards), t = a x n the rolling direction;
- the gap is rho - R_i - r + P(x_k) on the inner race and R_o - rho - r + P(x_k) on the
  outer (P the crown's drop; the roller's surface is taken along -n, resp. +n, from the
  slice's centre, exact for a roller parallel to the ring and off by r theta^2 / 2 at a
  tilt theta);
- the speeds are those of the planar kernel (dynamics.kernel.contacts) with the slice
  centre's velocity v + omega x (x_k e) in place of the roller centre's, measured in the
  ring's non-spinning frame (velocity v_c, tilt rate Omega_t): the gap rate is the
  slice's radial speed, the surfaces' speeds along t are taken relative to the
  conjunction (the point at the ring's radius on the line from its axis to the slice,
  which turns with the slice), and the axial slide is the roller surface's velocity
  along a less the ring surface's.

A roller parallel to the bearing's axis, spinning about it, reproduces the planar
kernel's kinematics at every slice (tests/dynamics/test_spatial_race_slices.py).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...contact.roller_slices import SF_AXIAL, SF_NORMAL, SF_RESISTANCE, SF_ROLLING
from ...offsets import field_offsets

# ---- one slice's kinematics, a row of the ``kin`` array (offsets generated) -----------
RACE_SLICE_FIELDS = (
    ("gap", 1),            # h_k (m), positive = open
    ("gap_rate", 1),       # dh_k/dt (m/s)
    ("u_roller", 1),       # roller surface speed along t, relative to the conjunction (m/s)
    ("u_counter", 1),      # ring surface speed along t, relative to the conjunction (m/s)
    ("axial_slide", 1),    # roller surface less ring surface, along the ring's axis (m/s)
    ("normal", 3),         # n: from the ring's axis outwards through the slice centre (-)
    ("tangent", 3),        # t = a x n, the rolling direction (-)
    ("axis", 3),           # a, the ring's axis (-)
    ("lever", 3),          # the roller's contact point less its centre p (m)
    ("centre_lever", 3),   # the slice centre less p, x_k e (m)
    ("ring_lever", 3),     # the conjunction (the ring's contact point) less c (m)
    ("axis_lever", 3),     # the ring's axis point level with the slice, less c (m)
)
_RS, RACE_SLICE_SIZE = field_offsets(RACE_SLICE_FIELDS)
RS_GAP = _RS["gap"]
RS_GAP_RATE = _RS["gap_rate"]
RS_U_ROLLER = _RS["u_roller"]
RS_U_COUNTER = _RS["u_counter"]
RS_AXIAL_SLIDE = _RS["axial_slide"]
RS_NORMAL = _RS["normal"]
RS_TANGENT = _RS["tangent"]
RS_AXIS = _RS["axis"]
RS_LEVER = _RS["lever"]
RS_CENTRE_LEVER = _RS["centre_lever"]
RS_RING_LEVER = _RS["ring_lever"]
RS_AXIS_LEVER = _RS["axis_lever"]


@njit(inline="always")
def _cross(a, b):
    """a x b of two 3-vectors."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


@njit(cache=True)
def race_slices(inner, centre, axis, ring_velocity, tilt_rate, spin, ring_radius,
                p, e, v, omega, r, centres, drops, kin):
    """Every slice's gap, gap rate and surface speeds on one race, into ``kin``.

    Parameters
    ----------
    inner : bool
        True: the inner race (the roller outside the ring's surface); False: the outer.
    centre, axis : numpy.ndarray
        The ring's centre c (m) and unit axis a (-).
    ring_velocity, tilt_rate : numpy.ndarray
        The ring's centre velocity (m/s) and its angular velocity less the spin, Omega_t
        (rad/s).
    spin : float
        The ring's spin about a (rad/s).
    ring_radius : float
        The raceway's radius R_i or R_o (m).
    p, e : numpy.ndarray
        The roller's centre (m) and unit axis (-).
    v, omega : numpy.ndarray
        The roller's centre velocity (m/s) and angular velocity (rad/s), world frame.
    r : float
        The roller's radius (m).
    centres, drops : numpy.ndarray
        The slices' x_k and the crown's drop P(x_k) there (m).
    kin : numpy.ndarray
        Output, shape (n, RACE_SLICE_SIZE), rows as :data:`RACE_SLICE_FIELDS` (each in
        its field's unit).
    """
    sense = 1.0 if inner else -1.0
    for k in range(centres.shape[0]):
        arm = centres[k] * e
        d = p + arm - centre
        radial = d - (d @ axis) * axis
        rho = math.sqrt(radial @ radial)
        n = radial / rho
        t = _cross(axis, n)
        w = v + _cross(omega, arm) - ring_velocity - _cross(tilt_rate, d)  # slice, ring frame
        q = d + (ring_radius - rho) * n                      # the conjunction, from c
        frame_q = ring_velocity + _cross(tilt_rate, q)
        v_conj = frame_q @ t + ring_radius / rho * (w @ t)
        lever = arm - (sense * r) * n
        v_roller = v + _cross(omega, lever)
        v_ring = frame_q + spin * _cross(axis, q)
        row = kin[k]
        row[RS_GAP] = sense * (rho - ring_radius) - r + drops[k]
        row[RS_GAP_RATE] = sense * (w @ n)
        row[RS_U_ROLLER] = v_roller @ t - v_conj
        row[RS_U_COUNTER] = v_ring @ t - v_conj
        row[RS_AXIAL_SLIDE] = (v_roller - v_ring) @ axis
        row[RS_NORMAL:RS_NORMAL + 3] = n
        row[RS_TANGENT:RS_TANGENT + 3] = t
        row[RS_AXIS:RS_AXIS + 3] = axis
        row[RS_LEVER:RS_LEVER + 3] = lever
        row[RS_CENTRE_LEVER:RS_CENTRE_LEVER + 3] = arm
        row[RS_RING_LEVER:RS_RING_LEVER + 3] = q
        row[RS_AXIS_LEVER:RS_AXIS_LEVER + 3] = (d @ axis) * axis


@njit(cache=True)
def _wrench(inner, on_ring, kin, forces, radius, law_radius):
    """The force and the moment that the sliced law puts on the roller (``on_ring``
    False: about its centre) or on the ring (True: about the ring's centre).

    As the planar kernel places them: each slice's normal force along n on the roller of
    an inner race (-n on the outer), the ring the opposite; each body's surface takes
    its tangential forces (the ring the opposite of the roller's) and -F_R, at the
    roller's contact point or the ring's conjunction; and each body's centre line the
    pressure's tangential part 2 F_R R / (its radius), at the slice's centre or on the
    ring's axis level with the slice (docs/MODEL.md section 8.3.4).
    """
    side = -1.0 if on_ring else 1.0
    normal = side * (1.0 if inner else -1.0)
    lever_at = RS_RING_LEVER if on_ring else RS_LEVER
    centre_at = RS_AXIS_LEVER if on_ring else RS_CENTRE_LEVER
    force = np.zeros(3)
    moment = np.zeros(3)
    for k in range(kin.shape[0]):
        row, f = kin[k], forces[k]
        t = row[RS_TANGENT:RS_TANGENT + 3]
        resistance = f[SF_RESISTANCE]
        surface = ((normal * f[SF_NORMAL]) * row[RS_NORMAL:RS_NORMAL + 3]
                   + (side * f[SF_ROLLING] - resistance) * t
                   + (side * f[SF_AXIAL]) * row[RS_AXIS:RS_AXIS + 3])
        pressure = (2.0 * resistance * law_radius / radius) * t
        force += surface + pressure
        moment += (_cross(row[lever_at:lever_at + 3], surface)
                   + _cross(row[centre_at:centre_at + 3], pressure))
    return force, moment


@njit(cache=True)
def roller_wrench(inner, kin, forces, r, law_radius):
    """The force and the moment about its centre that the sliced law puts on the roller.

    Each slice's normal force along n (inner race) or -n (outer), its tangential forces
    and -F_R on the roller's surface at the contact point, and the pressure's tangential
    part 2 F_R R / r at the slice's centre, as the planar kernel places them
    (docs/MODEL.md section 8.3.4).

    Parameters
    ----------
    inner : bool
        True: the inner race; False: the outer.
    kin : numpy.ndarray
        The slices' kinematics (:func:`race_slices`; each in its field's unit).
    forces : numpy.ndarray
        The slices' forces (``contact.roller_slices.sliced_contact``; N, the power W: its
        columns' units).
    r, law_radius : float
        The roller's radius and the law's equivalent radius R (m).

    Returns
    -------
    tuple of numpy.ndarray
        The force on the roller (N) and its moment about the roller's centre (N m).
    """
    return _wrench(inner, False, kin, forces, r, law_radius)


@njit(cache=True)
def ring_wrench(inner, kin, forces, ring_radius, law_radius):
    """The force and the moment about its centre that the sliced law puts on the ring.

    The roller's forces reversed at the ring's conjunction, -F_R on its surface, and the
    pressure's tangential part 2 F_R R / R_ring on its axis level with the slice. The
    power the imposed spin takes from the drive is then -spin (moment . a).

    Parameters
    ----------
    inner : bool
        True: the inner race; False: the outer.
    kin : numpy.ndarray
        The slices' kinematics (:func:`race_slices`; each in its field's unit).
    forces : numpy.ndarray
        The slices' forces (``contact.roller_slices.sliced_contact``; N, the power W: its
        columns' units).
    ring_radius, law_radius : float
        The raceway's radius and the law's equivalent radius R (m).

    Returns
    -------
    tuple of numpy.ndarray
        The force on the ring (N) and its moment about the ring's centre (N m).
    """
    return _wrench(inner, True, kin, forces, ring_radius, law_radius)
