"""The roller's contacts, one function each: inner race, outer race, pocket wall
(docs/MODEL.md sections 3.1 and 6), with the lubricated line-contact law and its memo.

Kinematics (all vectors in the world x-y plane, z the bearing axis, rotation +z):
for a contact with unit normal n (pointing from the counter-body to the roller for the
inner race, from the roller to the counter-body otherwise) the tangent is T = z x n;
surface speeds are measured along T relative to the conjunction (the contact point).
Absorbed power of a contact = -T du - F h_dot (tangential slip plus normal work; the
elastic part of the latter averages out at steady state); the film's rolling force adds
its own power, -sum F.v over its forces on both bodies (a source of its own). Each is a
numba function of plain numbers and arrays, inlined into the kernel.
"""

from __future__ import annotations

import math

from numba import njit

from ...contact.edge_plastic import edge_permanent_set
from ...contact.line_contact_layout import LAW_RADIUS
from ...contact.line_contact_memo import line_contact_memo, line_contact_memo_pair
from ..layout import (WS_ALONG_R, WS_ALONG_T, WS_BLEND, WS_EDGE_R, WS_EDGE_RADIUS,
                      WS_EDGE_REACH2, WS_EDGE_T, WS_END, WS_START)
from .accounting import check_penetration


@njit(inline="always")
def _radial_frame(ex, ey):
    """Length of (ex, ey), its inverse, the unit normal along it and the tangent z x n."""
    rho = math.sqrt(ex * ex + ey * ey)
    inv_rho = 1.0 / rho
    nx, ny = ex * inv_rho, ey * inv_rho
    return rho, inv_rho, nx, ny, -ny, nx


@njit(inline="always")
def inner_race(x, y, vx, vy, wk, xi_, yi_, vxi, vyi, r, ri, omega_i, law, state, at,
                time, k, limit):
    """Roller on the inner race (normal from the ring centre to the roller).

    The film's rolling force F_R (signed with Sum u) acts as -F_R on both surfaces at the
    contact and as the pressure's tangential part 2 F_R R/r_j at each body's centre
    (docs/MODEL.md section 8.3.4). Returns the force on the roller (x, y), its moment,
    the force on the ring (x, y), the normal force, the drive power, the dissipated
    power of friction and damping, and that of the rolling force.
    """
    rho, inv_rho, nx, ny, tx, ty = _radial_frame(x - xi_, y - yi_)
    gap = rho - r - ri
    check_penetration(state, time, k, gap, limit)
    dvx, dvy = vx - vxi, vy - vyi
    gap_rate = dvx * nx + dvy * ny
    v_roller = vx * tx + vy * ty
    v_ring = vxi * tx + vyi * ty
    v_conj = v_ring + ri * inv_rho * (dvx * tx + dvy * ty)
    u_r = v_roller - wk * r - v_conj
    u_w = v_ring + omega_i * ri - v_conj
    fn, ft, _, _, f_roll = line_contact_memo(gap, gap_rate, u_r, u_w, law, state, at)
    p_roll = 0.0
    t_roller = ft
    t_ring = -ft
    if f_roll != 0.0:
        c_roller = 2.0 * f_roll * law[LAW_RADIUS] / r   # pressure, at the roller centre
        c_ring = 2.0 * f_roll * law[LAW_RADIUS] / ri    # pressure, at the ring centre
        t_roller += c_roller - f_roll
        t_ring += c_ring - f_roll
        p_roll = (f_roll * (v_roller - wk * r + v_ring + omega_i * ri)
                  - c_roller * v_roller - c_ring * v_ring)
    return (fn * nx + t_roller * tx, fn * ny + t_roller * ty, -r * (ft - f_roll),
            -fn * nx + t_ring * tx, -fn * ny + t_ring * ty, fn,
            omega_i * ri * (ft + f_roll), -ft * (u_r - u_w) - fn * gap_rate, p_roll)


@njit(inline="always")
def outer_race(x, y, vx, vy, wk, r, ro, law, state, at, time, k, limit):
    """Roller on the fixed, centred outer race (normal from the roller to the ring).

    Returns the force on the roller (x, y), its moment, the normal force, the dissipated
    power of friction and damping, and that of the rolling force (as :func:`inner_race`;
    the fixed ring takes no power).
    """
    rho, inv_rho, nx, ny, tx, ty = _radial_frame(x, y)
    gap = ro - rho - r
    check_penetration(state, time, k, gap, limit)
    gap_rate = -(vx * nx + vy * ny)
    v_roller = vx * tx + vy * ty
    v_conj = ro * inv_rho * v_roller
    u_r = v_roller + wk * r - v_conj
    u_w = -v_conj
    fn, ft, _, _, f_roll = line_contact_memo(gap, gap_rate, u_r, u_w, law, state, at)
    p_roll = 0.0
    t_roller = ft
    if f_roll != 0.0:
        c_roller = 2.0 * f_roll * law[LAW_RADIUS] / r
        t_roller += c_roller - f_roll
        p_roll = f_roll * (v_roller + wk * r) - c_roller * v_roller
    return (-fn * nx + t_roller * tx, -fn * ny + t_roller * ty, r * (ft - f_roll), fn,
            -ft * (u_r - u_w) - fn * gap_rate, p_roll)


@njit(inline="always")
def wall_geometry(xi, zeta, mt, mr, offset, r, params, ws):
    """Gap and contact normal of a roller at (xi, zeta) on one finite pocket wall.

    The wall is a flat of normal (mt, mr) in the pocket's (t, r) axes from its vertex to
    its edge round (docs/MODEL.md section 3.1, layout ``WS_*`` at ``ws``). Returns the
    gap (inf where the roller's tangent point lies beyond the vertex: the partner wall
    takes over; and where the round is beyond the film cut-off), the normal (t, r), the weight phi of the edge's law (0 on the flat) and
    kappa, the conjunction's speed along the wall as a fraction of the roller centre's
    (1 on a flat, rho/d on a round of radius rho at distance d).
    """
    lam = xi * params[ws + WS_ALONG_T] + zeta * params[ws + WS_ALONG_R]
    if lam < params[ws + WS_START]:
        return math.inf, mt, mr, 0.0, 1.0
    beyond = lam - params[ws + WS_END]
    if beyond <= 0.0:
        return offset - xi * mt - zeta * mr - r, mt, mr, 0.0, 1.0
    rho = params[ws + WS_EDGE_RADIUS]
    dt_ = params[ws + WS_EDGE_T] - xi
    dr_ = params[ws + WS_EDGE_R] - zeta
    d2 = dt_ * dt_ + dr_ * dr_
    if d2 >= params[ws + WS_EDGE_REACH2]:   # the round is beyond the film cut-off
        return math.inf, mt, mr, 0.0, 1.0
    d = math.sqrt(d2)
    inv_d = 1.0 / d
    s = beyond * inv_d * params[ws + WS_BLEND]       # sin(theta) / sin(theta_b)
    phi = 1.0 if s >= 1.0 else s * s * s * (s * (6.0 * s - 15.0) + 10.0)
    kappa = 1.0 - phi * (1.0 - rho * inv_d)
    return d - r - rho, dt_ * inv_d, dr_ * inv_d, phi, kappa


@njit(inline="always")
def wall_speeds(vx, vy, wk, r, xc, yc, vxc, vyc, wc, nx, ny, cx, cy, kappa):
    """Surface speeds of roller and wall along T = z x n relative to the conjunction,
    and the gap rate (docs/MODEL.md section 6).

    The sliding du = u_r - u_w is the relative speed of the two materials at the contact
    point (cx, cy). In the cage frame the wall's material is at rest and the conjunction
    moves along the wall at kappa V_t, V_t the roller centre's speed along T relative to
    the cage (dv_t + wc r, with dv the roller centre's velocity less the cage material's
    at the contact point); so the wall's surface speed is u_w = -kappa V_t and the
    roller's u_r = u_w + du = (omega_k - omega_c) r + (1 - kappa) V_t.
    """
    tx, ty = -ny, nx
    vwx = vxc - wc * (cy - yc)                               # cage material point
    vwy = vyc + wc * (cx - xc)
    dvx, dvy = vx - vwx, vy - vwy
    dv_t = dvx * tx + dvy * ty
    du = dv_t + wk * r
    u_w = -kappa * (dv_t + wc * r)
    return u_w + du, u_w, -(dvx * nx + dvy * ny)


@njit(inline="always")
def wall_law(gap, gap_rate, u_r, u_w, phi, r, law_flat, law_edge, state, at_flat, at_edge,
             at_plastic, yield_approach):
    """A pocket wall's law at its gap: the flat's (phi = 0), the edge round's at the gap
    plus its permanent set (phi = 1) or their blend, through the memos at ``at_flat`` and
    ``at_edge`` (docs/MODEL.md section 3.1).

    Returns the normal force, the tangential force, the regime, the rolling force F_R
    and the pressure's tangential part at the roller centre over the roller radius r,
    2 F_R R / r (the flat wall's R, the edge round's R, blended).
    """
    c_roller = 0.0
    regime = 0
    dent = 0.0   # the edge round's permanent set
    if phi > 0.0:
        dent = edge_permanent_set(-gap, state, at_plastic, yield_approach)
    if 0.0 < phi < 1.0 and dent == 0.0:   # the blend at one gap (starved factors shared)
        flat, edge = line_contact_memo_pair(gap, gap_rate, u_r, u_w, law_flat, law_edge,
                                            state, at_flat, at_edge)
    elif 0.0 < phi < 1.0:
        flat = line_contact_memo(gap, gap_rate, u_r, u_w, law_flat, state, at_flat)
        edge = line_contact_memo(gap + dent, gap_rate, u_r, u_w, law_edge, state, at_edge)
    elif phi < 1.0:
        flat = line_contact_memo(gap, gap_rate, u_r, u_w, law_flat, state, at_flat)
        edge = (0.0, 0.0, 0.0, 0, 0.0)
    else:
        flat = (0.0, 0.0, 0.0, 0, 0.0)
        edge = line_contact_memo(gap + dent, gap_rate, u_r, u_w, law_edge, state, at_edge)
    fn, ft, f_roll = 0.0, 0.0, 0.0
    if phi < 1.0:
        fn, ft, _, regime, f_roll = flat
        c_roller = 2.0 * f_roll * (1.0 - phi) * law_flat[LAW_RADIUS] / r
        f_roll *= 1.0 - phi
    if phi > 0.0:
        fe, te, _, regime_e, fe_roll = edge
        fn += phi * (fe - fn)
        ft += phi * (te - ft)
        f_roll += phi * fe_roll
        c_roller += 2.0 * phi * fe_roll * law_edge[LAW_RADIUS] / r
        if phi >= 0.5:
            regime = regime_e
    return fn, ft, regime, f_roll, c_roller


@njit(inline="always")
def pocket_wall(x, y, vx, vy, wk, r, xc, yc, vxc, vyc, wc, qx, qy, rx, ry, gap, law_flat,
                 law_edge, phi, kappa, mt, mr, state, at_flat, at_edge, at_plastic,
                 yield_approach):
    """Roller on one pocket wall: normal (mt, mr) in the pocket's (t, r) axes, its law
    the flat's (phi = 0), the edge round's (phi = 1) or a blend (docs/MODEL.md section 3.1).

    The edge round is elastic-perfectly plastic (:mod:`bearing_mj.contact.edge_plastic`):
    its history at ``state[at_plastic:]`` (renewed from the approach -gap beyond
    ``yield_approach``, m) gives its permanent set, and the edge's law is evaluated at
    the gap plus that set.

    Surface speeds from :func:`wall_speeds`.

    Returns the normal and tangential force, the regime, the force on the roller
    (x, y) (the cage takes the opposite at the contact point), the roller's moment, the
    contact point, the dissipated power of friction and damping, and that of the rolling
    force (the flat wall takes none of the pressure's tangential part: 2 F_R acts at the
    roller centre, -F_R on each surface; on an edge round, 2 F_R R/r at the roller centre
    and the cage the opposite of the roller's total at the contact point, the round's
    centre lying within its radius of it). The rolling power is that of the forces as
    placed, so the balance stays exact.
    """
    nx, ny = mt * qx + mr * rx, mt * qy + mr * ry            # wall normal, world
    tx, ty = -ny, nx
    cx, cy = x + r * nx, y + r * ny                          # contact point
    u_r, u_w, gap_rate = wall_speeds(vx, vy, wk, r, xc, yc, vxc, vyc, wc, nx, ny, cx, cy,
                                      kappa)
    du = u_r - u_w
    fn, ft, regime, f_roll, c_roller = wall_law(gap, gap_rate, u_r, u_w, phi, r, law_flat,
                                                law_edge, state, at_flat, at_edge,
                                                at_plastic, yield_approach)
    # roller: -fn n + (ft - F_R + 2 F_R R/r) T, the cage the opposite at the contact point
    t_roller = ft - f_roll + c_roller
    dv_t = du - wk * r        # roller centre less the cage material at the contact, along T
    return (fn, ft, regime, -fn * nx + t_roller * tx, -fn * ny + t_roller * ty,
            r * (ft - f_roll), cx, cy, -ft * du - fn * gap_rate,
            f_roll * du - c_roller * dv_t)
