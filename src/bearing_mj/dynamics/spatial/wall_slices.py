"""One slice of a roller on one pocket wall of a free cage: its speeds from the bodies'
spatial state, the planar wall law over the slice's width, and the forces it puts on
roller and cage (docs/reference/roller_slices.md, "Against the pocket walls").

The planar contact (``dynamics.kernel.contacts.pocket_wall``) in three dimensions, a in
place of z: with n the wall's normal at the slice (from the roller to the wall, the
cage's frame turned into the world; ``pocket_slices``), T = a x n (a the cage's axis),
s the slice's centre and c = s + r n its contact point,

- the sliding du = (v_roller(c) - v_cage(c)) . T, the axial slide
  (v_roller(c) - v_cage(c)) . a, the gap rate -(v_roller(s) - v_cage(c)) . n;
- the conjunction moves along the wall at kappa V_t, V_t = (v_roller(s) - v_cage(s)) . T
  the slice centre's speed in the cage's frame, so u_w = -kappa V_t and u_r = u_w + du;
- the law (flat, edge round or their blend, the round elastic-perfectly plastic with the
  slice's own history) at the slide's magnitude, its traction shared along du and the
  axial slide (``contact.roller_slices.slide_speeds``);
- on the roller -F n + (F_t - F_R) T + F_a a at c and the pressure's tangential part
  2 F_R R / r along T at s; on the cage the opposite of their sum at c.

The absorbed power is that of the forces as placed, -(sum of F . v over both bodies);
its part beyond the law's friction and damping is the films' rolling force's.
"""

from __future__ import annotations

from numba import njit

from ...contact.roller_slices import slide_speeds
from ..kernel.contacts import wall_law
from .vectors import add, add_into, cross, dot, scale, sub


@njit(inline="always")
def wall_slice(s, p, v, omega, r, cage_p, cage_v, cage_omega, cage_axis, n, gap, phi,
               kappa, law_flat, law_edge, state, at_flat, at_edge, at_plastic,
               yield_approach, on_roller, on_cage):
    """One slice on one wall: its law, its forces added to both wrenches.

    The roller's and the cage's wrenches take them.

    Parameters
    ----------
    s, p : tuple of float
        The slice's centre and the roller's centre (m).
    v, omega : tuple of float
        The roller's centre velocity (m/s) and angular velocity (rad/s), world frame.
    r : float
        The roller's radius (m).
    cage_p, cage_v, cage_omega, cage_axis : tuple of float
        The cage's centre (m), its velocity (m/s), angular velocity (rad/s) and axis (-).
    n : tuple of float
        The wall's normal at the slice, from the roller to the wall (-).
    gap, phi, kappa : float
        The slice's gap (m), the edge round's share of the law and the conjunction's
        speed ratio (-) (``pocket_slices``).
    law_flat, law_edge : numpy.ndarray
        One slice's law of the flat and of the edge round (their layout's units).
    state : numpy.ndarray
        The kernel's state (its layout's units): the slice's memos at ``at_flat`` and
        ``at_edge``, its edge history at ``at_plastic``, renewed in place.
    at_flat, at_edge, at_plastic : int
        Those offsets.
    yield_approach : float
        The round's yield onset a_y (m).
    on_roller, on_cage : numpy.ndarray
        Force and moment about the roller's and the cage's centre, added to (N and
        N m, the wrench's units).

    Returns
    -------
    tuple
        The normal force (N), the regime, the law's friction and damping power (W) and
        the rolling force's (W).
    """
    t = cross(cage_axis, n)
    c = add(s, scale(r, n))
    v_s = add(v, cross(omega, sub(s, p)))
    v_c = add(v, cross(omega, sub(c, p)))
    w_c = add(cage_v, cross(cage_omega, sub(c, cage_p)))
    w_s = add(cage_v, cross(cage_omega, sub(s, cage_p)))
    relative = sub(v_c, w_c)
    du = dot(relative, t)
    axial = dot(relative, cage_axis)
    u_w = -kappa * dot(sub(v_s, w_s), t)
    gap_rate = -dot(sub(v_s, w_c), n)
    law_r, law_w, _, slide = slide_speeds(u_w + du, u_w, axial)
    fn, ft, regime, f_roll, c_roller = wall_law(
        gap, gap_rate, law_r, law_w, phi, r, law_flat, law_edge, state, at_flat, at_edge,
        at_plastic, yield_approach)
    if fn == 0.0 and ft == 0.0:
        return 0.0, regime, 0.0, 0.0
    f_t, f_a = (ft, 0.0) if axial == 0.0 else (ft * du / slide, ft * axial / slide)
    surface = add(add(scale(-fn, n), scale(f_t - f_roll, t)), scale(f_a, cage_axis))
    centre = scale(c_roller, t)
    total = add(surface, centre)
    add_into(on_roller, 0, total)
    add_into(on_roller, 3, cross(sub(c, p), surface))
    add_into(on_cage, 0, scale(-1.0, total))
    add_into(on_cage, 3, scale(-1.0, cross(sub(c, cage_p), total)))
    p_law = -ft * (law_r - law_w) - fn * gap_rate
    absorbed = -(dot(surface, sub(v_c, w_c)) + dot(centre, sub(v_s, w_c)))
    return fn, regime, p_law, absorbed - p_law
