"""``spatial_forces``: the spatial model's generalised forces of one evaluation, from
the MuJoCo state (docs/reference/kernel.md, "The spatial kernel").

Per roller (a free body): its races in slices against the inner ring (moving radially,
tilted as its start holds it, spinning at its imposed speed) and the fixed outer ring,
its pocket's four walls in slices against the free cage, the mixture's drag and churning
(:mod:`.roller_contacts`); then the cage's land and windage and the radial load. The
mixture, the land, the drag and the accounting (stages, energies, statistics, record
rows) are the planar kernel's own functions, given the bodies' motion in the bearing's
plane; the energies go where the planar kernel puts them, so that a spatial run's
power balance and losses read as a planar run's.

The inner ring's axial slide and tilts take no force: they keep the values they start
with (an imposed misalignment, the shaft holding the ring axially). With the lock
(``SP_LOCKED``) every roller and the cage take no force along the axis and no moment
about an axis across their own: started in the plane, they stay in it, and the kernel
reproduces the planar one (tests/dynamics/test_spatial_kernel.py).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...contact.edge_plastic import EDGE_PLASTIC_SIZE
from ...contact.line_contact_layout import LAW_SIZE, REGIME_CONTACT
from ...contact.line_contact_memo import MEMO_SIZE
from ..dofs import (DOFS_PER_ROLLER, FIRST_ROLLER_DOF, ROLLER_SPIN, ROLLER_X, ROLLER_Y,
                    roller_dof)
from ..kernel.accounting import (RaceSums, WallSums, add_energy, begin_evaluation,
                                 check_penetration, count_wall_contact, end_evaluation,
                                 record_wall_contact, start_scratch)
from ..kernel_cache import source_keyed_njit
from ..layout import (DIVERGED_NON_FINITE, E_CHURNING, E_ROLLER_DRAG, K_FLAGS,
                      P_AT_POCKET_AXIS, P_AT_ROLLER_ORIGIN, P_AT_WALL_NORMAL,
                      P_AT_WALL_OFFSET, P_AT_WALL_SEGMENT, P_CAGE_INNER_RADIUS,
                      P_CAGE_OUTER_RADIUS, P_HUNT_CROSSLEY, P_INNER_RACEWAY_RADIUS,
                      P_INNER_SPEED, P_LAND_SIGN, P_OUTER_RACEWAY_RADIUS,
                      P_PENETRATION_LIMIT, P_PITCH_RADIUS, P_RADIAL_LOAD, P_ROLLER_COUNT,
                      P_ROLLER_RADIUS, P_SLIP_SMOOTHING, P_STAGE_COUNT, P_TIMESTEP,
                      S_DIVERGED,
                      S_DIVERGED_BODY, S_DIVERGED_TIME, S_DIVERGED_VALUE, WALL_COUNT,
                      roller_at)
from ..losses import cage_land_and_windage, roller_drag_and_churning
from ..mixture import solve_mixture
from .bodies import add_free_body_wrench, free_body, inner_ring
from .layout import (FREE_DOF, FREE_QPOS, SP_AT_END_POINTS, SP_END_POINT_AREA,
                     SP_END_POINT_COUNT, SP_HALF_LENGTH, SP_POCKET_END_FRICTION,
                     SP_POCKET_END_MODULUS, SP_POCKET_HALF_LENGTH, SP_RIB_FRICTION,
                     SP_RIB_HALF_WIDTH, SP_RIB_MODULUS, SP_RIB_TOP_RADIUS,
                     ST_END_CAGE_ENERGY, ST_END_CAGE_PEAK, ST_END_RIB_ENERGY,
                     ST_END_RIB_PEAK, SP_AT_CENTRES, SP_AT_DROPS, SP_AT_LAW_EDGE,
                     SP_AT_LAW_INNER, SP_AT_LAW_OUTER, SP_AT_LAW_WALL, SP_CAGE_DOF,
                     SP_CAGE_QPOS, SP_LOCKED, SP_RING_DOF, SP_RING_QPOS, SP_ROLLER_DOF,
                     SP_ROLLER_QPOS, SP_SLICE_COUNT, SP_SLICE_STATE, SS_EDGE_MEMOS,
                     SS_EDGE_PLASTIC, SS_INNER_MEMO, SS_OUTER_MEMO, SS_WALL_MEMOS,
                     slice_state_at, spatial_at)
from .end_contacts import end_face, face_reach
from .roller_contacts import race_contact, wall_contact
from .vectors import add, dot, scale, vec

_Z_T = (0.0, 0.0, 1.0)
_ORIGIN_T = (0.0, 0.0, 0.0)
#: The outer ring: centred, along z, at rest (centre, axis, velocity, tilt rate).
_FIXED_RING = ((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


@njit
def _non_finite(qpos, qvel, state, time, roller_q):
    """Report the first non-finite coordinate (the roller it belongs to, -1 the ring or
    the cage); True if there is one."""
    for values in (qpos, qvel):
        for i in range(values.size):
            if not math.isfinite(values[i]):
                if state[S_DIVERGED] == 0.0:
                    state[S_DIVERGED] = DIVERGED_NON_FINITE
                    state[S_DIVERGED_TIME] = time
                    state[S_DIVERGED_BODY] = -1.0 if i < roller_q else float(
                        (i - roller_q) // FREE_QPOS)
                    state[S_DIVERGED_VALUE] = float(i)
                return True
    return False


@njit
def _lock(qfrc, dof):
    """No force along the axis and no moment across it on the free body at ``dof``."""
    qfrc[dof + 2] = 0.0
    qfrc[dof + 3] = 0.0
    qfrc[dof + 4] = 0.0


@njit
def _planar_view(qpos, qvel, params, sp, z, wc):
    """The rollers' motion in the bearing's plane, in the planar kernel's coordinates
    (their displacement from their start, its rate, their spin about their own axis,
    which is the body-frame angular velocity's z), for the mixture."""
    pq = np.zeros(FIRST_ROLLER_DOF + DOFS_PER_ROLLER * z)
    pv = np.zeros(FIRST_ROLLER_DOF + DOFS_PER_ROLLER * z)
    origins = params[int(params[P_AT_ROLLER_ORIGIN]):]
    at_q, at_v = int(params[sp + SP_ROLLER_QPOS]), int(params[sp + SP_ROLLER_DOF])
    for k in range(z):
        q, d = at_q + FREE_QPOS * k, at_v + FREE_DOF * k
        j = roller_dof(k)
        pq[j + ROLLER_X] = qpos[q] - origins[2 * k]
        pq[j + ROLLER_Y] = qpos[q + 1] - origins[2 * k + 1]
        pv[j + ROLLER_X] = qvel[d]
        pv[j + ROLLER_Y] = qvel[d + 1]
        pv[j + ROLLER_SPIN] = qvel[d + 5]    # the angular velocity is in the body's frame
    return pq, pv, origins


@njit
def _walls(k, state, ev, time, z, cage, roller, params, sp, on_roller, on_cage, walls):
    """Roller k on its pocket's four walls: forces into the wrenches, statistics, record
    and the walls' sums."""
    n = int(params[sp + SP_SLICE_COUNT])
    start = int(params[sp + SP_SLICE_STATE])
    r = params[P_ROLLER_RADIUS]
    centres = params[int(params[sp + SP_AT_CENTRES]):][:n]
    laws = (params[int(params[sp + SP_AT_LAW_WALL]):][:LAW_SIZE],
            params[int(params[sp + SP_AT_LAW_EDGE]):][:LAW_SIZE])
    axis_at = int(params[P_AT_POCKET_AXIS]) + 2 * k
    normals = int(params[P_AT_WALL_NORMAL])
    powers = np.zeros(WALL_COUNT)
    rolling = 0.0
    for w in range(WALL_COUNT):
        pocket = (params[axis_at:axis_at + 2], params[P_PITCH_RADIUS],
                  params[normals + 2 * w:normals + 2 * w + 2],
                  params[int(params[P_AT_WALL_OFFSET]) + w])
        at = (slice_state_at(start, n, k, SS_WALL_MEMOS) + w * MEMO_SIZE,
              slice_state_at(start, n, k, SS_EDGE_MEMOS) + w * MEMO_SIZE,
              slice_state_at(start, n, k, SS_EDGE_PLASTIC) + w * EDGE_PLASTIC_SIZE)
        fn, contact, smallest, p_law, p_roll = wall_contact(
            w, cage, roller, r, centres, pocket, params, int(params[P_AT_WALL_SEGMENT]),
            laws, state, at, on_roller, on_cage)
        check_penetration(state, time, k, smallest, params[P_PENETRATION_LIMIT])
        flag = roller_at(k) + K_FLAGS + w
        if fn == 0.0:
            if ev.stats:
                state[flag] = 0.0
            continue
        regime = REGIME_CONTACT if contact else 0
        record_wall_contact(state, ev, z, k, w, fn, regime)
        if ev.stats:
            count_wall_contact(state, flag, w, fn, regime)
        powers[w] += p_law
        rolling += p_roll
    return WallSums(walls.cage_fx, walls.cage_fy, walls.cage_tz,
                    walls.rolling_pocket + rolling, walls.wall_a + powers[0],
                    walls.wall_b + powers[1], walls.wall_c + powers[2],
                    walls.wall_d + powers[3])


@njit
def _races(k, state, time, ring, roller, params, sp, on_roller, on_ring, races):
    """Roller k on the inner and the outer race, in slices: forces into the wrenches, the
    races' sums."""
    n = int(params[sp + SP_SLICE_COUNT])
    start = int(params[sp + SP_SLICE_STATE])
    r = params[P_ROLLER_RADIUS]
    centres = params[int(params[sp + SP_AT_CENTRES]):][:n]
    drops = params[int(params[sp + SP_AT_DROPS]):][:n]
    at = slice_state_at(start, n, k, SS_INNER_MEMO)
    f_in, gap_in, drive, p_in, roll_in = race_contact(
        True, ring, params[P_INNER_SPEED], params[P_INNER_RACEWAY_RADIUS], roller, r,
        centres, drops, params[int(params[sp + SP_AT_LAW_INNER]):][:LAW_SIZE],
        state[at:at + n * MEMO_SIZE], on_roller, on_ring)
    at = slice_state_at(start, n, k, SS_OUTER_MEMO)
    f_out, gap_out, _, p_out, roll_out = race_contact(
        False, _FIXED_RING, 0.0, params[P_OUTER_RACEWAY_RADIUS], roller, r, centres, drops,
        params[int(params[sp + SP_AT_LAW_OUTER]):][:LAW_SIZE], state[at:at + n * MEMO_SIZE],
        on_roller, np.zeros(6))
    limit = params[P_PENETRATION_LIMIT]
    check_penetration(state, time, k, gap_in, limit)
    check_penetration(state, time, k, gap_out, limit)
    return RaceSums(races.ring_fx, races.ring_fy, races.drive + drive, races.inner + p_in,
                    races.rolling_inner + roll_in, races.outer + p_out,
                    races.rolling_outer + roll_out, max(races.inner_max, f_in),
                    max(races.outer_max, f_out))


@njit
def _side(v):
    return 1.0 if v >= 0.0 else -1.0


@njit(inline="always")
def _column(m, j):
    """Column j of a 3x3 matrix as a tuple."""
    return (m[0, j], m[1, j], m[2, j])


@njit
def _ends(k, state, ev, params, sp, body, cage, on_roller, on_cage_ends):
    """Roller k's two end faces on the outer ring's ribs and on its pocket's ends: the
    forces into the wrenches, their energies and peaks into the spatial state."""
    p, rotation, v, omega = (vec(body[0]), body[1], vec(body[2]), vec(body[3]))
    e, face_x, face_y = _column(rotation, 2), _column(rotation, 0), _column(rotation, 1)
    r = params[P_ROLLER_RADIUS]
    points = params[int(params[sp + SP_AT_END_POINTS]):][:2 * int(params[sp + SP_END_POINT_COUNT])]
    area = params[sp + SP_END_POINT_AREA]
    cage_p, cage_rotation, cage_v, cage_omega = cage
    cage_axis = _column(cage_rotation, 2)
    at = int(params[P_AT_POCKET_AXIS]) + 2 * k
    ax, ay = params[at], params[at + 1]
    pocket = add(vec(cage_p), scale(params[P_PITCH_RADIUS],
                                    add(scale(ax, _column(cage_rotation, 0)),
                                        scale(ay, _column(cage_rotation, 1)))))
    roller = (p, v, omega)
    damping, smoothing = params[P_HUNT_CROSSLEY], params[P_SLIP_SMOOTHING]
    rib_band = (_ORIGIN_T, _Z_T, params[sp + SP_RIB_TOP_RADIUS], params[P_OUTER_RACEWAY_RADIUS])
    rib_law = (params[sp + SP_RIB_MODULUS], damping, params[sp + SP_RIB_FRICTION], smoothing)
    cage_band = (vec(cage_p), cage_axis, params[P_CAGE_INNER_RADIUS],
                 params[P_CAGE_OUTER_RADIUS])
    cage_law = (params[sp + SP_POCKET_END_MODULUS], damping,
                params[sp + SP_POCKET_END_FRICTION], smoothing)
    counter = (vec(cage_p), vec(cage_v), vec(cage_omega))
    rib, pocket_end, p_rib, p_cage = 0.0, 0.0, 0.0, 0.0
    fixed_ring = np.zeros(6)     # the outer ring's share: held, not needed
    for side in (1.0, -1.0):
        centre = add(p, scale(side * params[sp + SP_HALF_LENGTH], e))
        if params[sp + SP_RIB_HALF_WIDTH] > 0.0:
            plane = (_ORIGIN_T, scale(_side(side * e[2]), _Z_T), params[sp + SP_RIB_HALF_WIDTH])
            if face_reach(centre, face_x, face_y, plane[0], plane[1], plane[2], r) > 0.0:
                f, power = end_face(centre, face_x, face_y, points, area, roller, plane,
                                    rib_band, (_ORIGIN_T, _ORIGIN_T, _ORIGIN_T), rib_law,
                                    on_roller, fixed_ring)
                rib, p_rib = max(rib, f), p_rib + power
        plane = (pocket, scale(_side(side * dot(e, cage_axis)), cage_axis),
                 params[sp + SP_POCKET_HALF_LENGTH])
        if face_reach(centre, face_x, face_y, plane[0], plane[1], plane[2], r) > 0.0:
            f, power = end_face(centre, face_x, face_y, points, area, roller, plane,
                                cage_band, counter, cage_law, on_roller, on_cage_ends)
            pocket_end, p_cage = max(pocket_end, f), p_cage + power
    start = int(params[sp + SP_SLICE_STATE])
    state[start + ST_END_RIB_ENERGY] += ev.weight_dt * p_rib
    state[start + ST_END_CAGE_ENERGY] += ev.weight_dt * p_cage
    if ev.first_stage:
        state[start + ST_END_RIB_PEAK] = max(state[start + ST_END_RIB_PEAK], rib)
        state[start + ST_END_CAGE_PEAK] = max(state[start + ST_END_CAGE_PEAK], pocket_end)


@njit
def _roller(k, qpos, qvel, qfrc, params, sp, state, ev, time, ring, cage, mix, on_ring,
            on_cage, on_cage_ends, sums):
    """Roller k's contacts, drag and churning into its generalised forces, the ring's and
    the cage's wrenches and the running sums (races, walls)."""
    z = int(params[P_ROLLER_COUNT])
    dof = int(params[sp + SP_ROLLER_DOF]) + FREE_DOF * k
    p, rotation, v, omega = free_body(qpos, qvel,
                                      int(params[sp + SP_ROLLER_QPOS]) + FREE_QPOS * k, dof)
    e = rotation[:, 2].copy()
    roller = (p, e, v, omega)
    on_roller = np.zeros(6)
    races = _races(k, state, time, ring, (vec(p), vec(e), vec(v), vec(omega)), params, sp,
                   on_roller, on_ring, sums[0])
    walls = _walls(k, state, ev, time, z, cage, roller, params, sp, on_roller, on_cage,
                   sums[1])
    _ends(k, state, ev, params, sp, (p, rotation, v, omega), cage, on_roller, on_cage_ends)
    spin = qvel[dof + 5]     # about the roller's own axis (body frame)
    dfx, dfy, dtz, p_drag, p_churn = roller_drag_and_churning(p[0], p[1], v[0], v[1], spin,
                                                              mix.speed, params)
    add_energy(state, ev, E_ROLLER_DRAG, p_drag)
    add_energy(state, ev, E_CHURNING, p_churn)
    on_roller[0] += dfx
    on_roller[1] += dfy
    add_free_body_wrench(qfrc, dof, rotation, on_roller[:3], on_roller[3:] + dtz * e)
    if params[sp + SP_LOCKED] > 0.0:
        _lock(qfrc, dof)
    return races, walls


@njit
def _cage_land_and_load(qfrc, params, sp, ring, cage, mix, races, on_ring, on_cage):
    """The cage's land and windage, the rollers' reactions on cage (``on_cage``: their
    walls' and ends') and ring and the radial load into ``qfrc``; returns the planar
    accounting's ``cage_loads``."""
    cage_p, rotation, cage_v, cage_omega = cage
    centre, _, ring_v, _ = ring
    axis = rotation[:, 2].copy()
    wc = cage_omega @ axis
    lfx, lfy, ltz, wtz, p_land, p_wind, p_land_drive = cage_land_and_windage(
        cage_p[0], cage_p[1], cage_v[0], cage_v[1], wc, centre[0], centre[1], ring_v[0],
        ring_v[1], -mix.cage, mix.speed, params)
    dof = int(params[sp + SP_CAGE_DOF])
    land = np.array([lfx, lfy, 0.0])
    add_free_body_wrench(qfrc, dof, rotation, on_cage[:3] + land,
                         on_cage[3:] + (ltz + wtz) * axis)
    if params[sp + SP_LOCKED] > 0.0:
        _lock(qfrc, dof)
    ring_dof = int(params[sp + SP_RING_DOF])
    qfrc[ring_dof] += on_ring[0]
    qfrc[ring_dof + 1] += on_ring[1]
    if params[P_LAND_SIGN] < 0.0:  # an inner-ring land takes the reaction
        qfrc[ring_dof] -= lfx
        qfrc[ring_dof + 1] -= lfy
    qfrc[ring_dof + 1] -= params[P_RADIAL_LOAD]
    return (p_land, p_wind, races.drive + p_land_drive + mix.ring * params[P_INNER_SPEED],
            ltz, wtz, (lfx, lfy))


# cached on disk under a hash of the package's source, as the planar kernel (.kernel_cache)
@source_keyed_njit(error_model="numpy", fastmath={"contract"})
def spatial_forces(time, qpos, qvel, qfrc, params, state):
    """Write the spatial bearing's generalised forces into ``qfrc``.

    What it computes is the module's docstring; the signature is the planar
    ``bearing_forces``'s.

    Parameters
    ----------
    time : float
        MuJoCo's time (s).
    qpos, qvel : numpy.ndarray
        The spatial model's coordinates and velocities (the joints' units).
    qfrc : numpy.ndarray
        The generalised forces, overwritten (N, N m: the dofs' units).
    params : numpy.ndarray
        The spatial kernel's parameter array (its layout's units).
    state : numpy.ndarray
        The spatial kernel's state array (its layout's units).
    """
    z = int(params[P_ROLLER_COUNT])
    sp = spatial_at(params)
    ev = begin_evaluation(time, qpos, z, int(params[P_STAGE_COUNT]), params[P_TIMESTEP],
                          state)
    for i in range(qfrc.size):
        qfrc[i] = 0.0
    if _non_finite(qpos, qvel, state, time, int(params[sp + SP_ROLLER_QPOS])):
        return
    ring = inner_ring(qpos, qvel, int(params[sp + SP_RING_QPOS]), int(params[sp + SP_RING_DOF]))
    ring_vectors = (vec(ring[0]), vec(ring[1]), vec(ring[2]), vec(ring[3]))
    cage = free_body(qpos, qvel, int(params[sp + SP_CAGE_QPOS]), int(params[sp + SP_CAGE_DOF]))
    rotation = cage[1]
    wc = cage[3] @ rotation[:, 2].copy()
    start_scratch(state, ev.first_stage)
    pq, pv, origins = _planar_view(qpos, qvel, params, sp, z, wc)
    mix = solve_mixture(pq, pv, origins, wc, params, state)
    on_ring = np.zeros(6)
    on_cage = np.zeros(6)
    on_cage_ends = np.zeros(6)
    sums = (RaceSums(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            WallSums(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    for k in range(z):
        sums = _roller(k, qpos, qvel, qfrc, params, sp, state, ev, time, ring_vectors, cage,
                       mix, on_ring, on_cage, on_cage_ends, sums)
    races, walls = sums
    cage_loads = _cage_land_and_load(qfrc, params, sp, ring, cage, mix, races, on_ring,
                                     on_cage + on_cage_ends)
    walls = WallSums(on_cage[0], on_cage[1], on_cage[3:] @ rotation[:, 2].copy(),
                     walls.rolling_pocket,
                     walls.wall_a, walls.wall_b, walls.wall_c, walls.wall_d)
    thc = math.atan2(rotation[1, 0], rotation[0, 0])
    cage_state = (cage[0][0], cage[0][1], cage[2][0], cage[2][1], wc, math.cos(thc),
                  math.sin(thc))
    ring_state = (ring[0][0], ring[0][1], ring[2][0], ring[2][1])
    end_evaluation(state, ev, races, walls, cage_loads, time, thc, cage_state, ring_state,
                   mix, params[P_INNER_SPEED])
