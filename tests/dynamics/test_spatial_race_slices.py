"""The spatial model's sliced race contacts against the planar kernel's race contacts,
and the kinematics of a skewed and a tilted roller.

The planar contacts run as their Python functions over the compiled law (``py_func``):
compiled on their own they would each compile the law's long body again.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.contact import line_contact_parameters
from bearing_mj.contact.roller_slices import (SF_AXIAL, SF_NORMAL, SF_ROLLING, SLICE_FORCE_SIZE,
                                              slice_centres, slice_gaps, slice_spec,
                                              sliced_contact)
from bearing_mj.dynamics.kernel.contacts import inner_race, outer_race
from bearing_mj.dynamics.kernel_parameters import law_specs
from bearing_mj.dynamics.spatial.race_slices import (RACE_SLICE_SIZE, RS_AXIAL_SLIDE, RS_AXIS,
                                                     RS_GAP, RS_GAP_RATE, RS_LEVER,
                                                     RS_RING_LEVER, RS_TANGENT, RS_U_COUNTER,
                                                     RS_U_ROLLER, race_slices, ring_wrench,
                                                     roller_wrench)
from bearing_mj.geometry.derived import derive_geometry
from bearing_mj.params import load_parameters
from bearing_mj.thermal.lubricant import film_viscosity

Z = np.array([0.0, 0.0, 1.0])
ZERO = np.zeros(3)


@pytest.fixture(scope="module")
def bearing():
    p = load_parameters(DEFAULT_PARAMETERS)
    g = derive_geometry(p)
    return p, g, law_specs(p, g, film_viscosity(p))


def _sliced(inner, spec, slices, ring, roller, r):
    """The spatial wrench on the roller: kinematics, the sliced law, the assembly."""
    x = slice_centres(spec.length, slices)
    kin = np.zeros((slices, RACE_SLICE_SIZE))
    race_slices(inner, *ring, *roller, r, x, np.zeros(slices), kin)
    forces = np.zeros((slices, SLICE_FORCE_SIZE))
    sliced_contact(kin[:, RS_GAP].copy(), kin[:, RS_GAP_RATE].copy(),
                   kin[:, RS_U_ROLLER].copy(), kin[:, RS_U_COUNTER].copy(),
                   kin[:, RS_AXIAL_SLIDE].copy(),
                   line_contact_parameters(slice_spec(spec, slices)), forces)
    return kin, forces, roller_wrench(inner, kin, forces, r, spec.radius)


#: A loaded roller near the bottom of the bearing, orbiting slower than ideal and sliding,
#: the inner ring displaced and moving (SI).
ROLLER_XY = (0.0041, -0.05839)
ROLLER_V = (23.1, 1.7)
ROLLER_SPIN = -4100.0
RING_XY = (3e-7, -4.6e-6)
RING_V = (0.002, -0.004)
RING_SPIN = 2513.0


@pytest.mark.parametrize("slices", [1, 8])
def test_a_parallel_roller_gets_the_planar_kernels_inner_race_force(bearing, slices):
    p, g, specs = bearing
    spec, r, ri = specs["law_inner"], g.roller_radius, g.inner_raceway_radius
    law = line_contact_parameters(spec)
    for depth in (-2e-6, -0.3e-6, 0.4e-6):
        # place the roller at this gap from the displaced ring
        ux, uy = np.array(ROLLER_XY) / math.hypot(*ROLLER_XY)
        x, y = RING_XY[0] + (ri + r + depth) * ux, RING_XY[1] + (ri + r + depth) * uy
        state = np.zeros(64)
        planar = inner_race.py_func(x, y, *ROLLER_V, ROLLER_SPIN, *RING_XY, *RING_V, r, ri, RING_SPIN,
                            law, state, 0, 0.0, 0, math.inf)
        ring = (np.array([*RING_XY, 0.0]), Z, np.array([*RING_V, 0.0]), ZERO, RING_SPIN, ri)
        roller = (np.array([x, y, 1e-4]), Z, np.array([*ROLLER_V, 0.0]), ROLLER_SPIN * Z)
        kin, forces, (force, moment) = _sliced(True, spec, slices, ring, roller, r)
        assert kin[:, RS_GAP] == pytest.approx(depth, abs=1e-15)
        assert (kin[:, RS_AXIAL_SLIDE] == 0.0).all()
        scale = max(abs(planar[5]), 1.0)
        assert forces[:, SF_NORMAL].sum() == pytest.approx(planar[5], rel=1e-9, abs=1e-9)
        assert force[:2] == pytest.approx(planar[:2], rel=1e-9, abs=1e-9 * scale)
        assert moment[2] == pytest.approx(planar[2], rel=1e-9, abs=1e-12 * scale)
        assert abs(force[2]) < 1e-12 * scale
        assert abs(moment[0]) + abs(moment[1]) < 1e-9 * scale   # symmetric slices
        ring_force, ring_moment = ring_wrench(True, kin, forces, ri, spec.radius)
        assert ring_force[:2] == pytest.approx(planar[3:5], rel=1e-9, abs=1e-9 * scale)
        # the imposed spin's drive power, -spin (moment . a), the planar kernel's
        assert -RING_SPIN * ring_moment[2] == pytest.approx(planar[6], rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("slices", [1, 8])
def test_a_parallel_roller_gets_the_planar_kernels_outer_race_force(bearing, slices):
    p, g, specs = bearing
    spec, r, ro = specs["law_outer"], g.roller_radius, g.outer_raceway_radius
    law = line_contact_parameters(spec)
    ux, uy = np.array(ROLLER_XY) / math.hypot(*ROLLER_XY)
    for depth in (-2e-6, 0.4e-6):
        x, y = (ro - r - depth) * ux, (ro - r - depth) * uy
        planar = outer_race.py_func(x, y, *ROLLER_V, ROLLER_SPIN, r, ro, law, np.zeros(64), 0, 0.0, 0,
                            math.inf)
        ring = (ZERO, Z, ZERO, ZERO, 0.0, ro)
        roller = (np.array([x, y, 0.0]), Z, np.array([*ROLLER_V, 0.0]), ROLLER_SPIN * Z)
        kin, forces, (force, moment) = _sliced(False, spec, slices, ring, roller, r)
        assert kin[:, RS_GAP] == pytest.approx(depth, abs=1e-15)
        scale = max(abs(planar[3]), 1.0)
        assert forces[:, SF_NORMAL].sum() == pytest.approx(planar[3], rel=1e-9, abs=1e-9)
        assert force[:2] == pytest.approx(planar[:2], rel=1e-9, abs=1e-9 * scale)
        assert moment[2] == pytest.approx(planar[2], rel=1e-9, abs=1e-12 * scale)


def test_a_skewed_roller_slides_along_its_race_axis(bearing):
    """Skew psi about the contact normal: the surface of a roller spinning at w about its
    own axis slides along the bearing's axis at r w sin(psi) n_x (n_x: the slice's normal
    leans by x_k sin(psi) / rho); its gaps grow only in the second order."""
    p, g, specs = bearing
    r, ro = g.roller_radius, g.outer_raceway_radius
    rho, spin, speed = ro - r + 1e-6, -4100.0, 23.0
    for psi in (0.0, 1e-3, 5e-3):
        e = np.array([0.0, -math.sin(psi), math.cos(psi)])
        ring = (ZERO, Z, ZERO, ZERO, 0.0, ro)
        roller = (np.array([rho, 0.0, 0.0]), e, np.array([0.0, speed, 0.0]), spin * e)
        x = slice_centres(g.roller_length, 8)
        kin = np.zeros((8, RACE_SLICE_SIZE))
        race_slices(False, *ring, *roller, r, x, np.zeros(8), kin)
        # the roller's surface at +r n: omega x (r n) = r w (e x n), along z r w sin(psi) n_x
        radial = np.hypot(rho, x * math.sin(psi))
        assert kin[:, RS_AXIAL_SLIDE] == pytest.approx(r * spin * math.sin(psi) * rho / radial,
                                                       rel=1e-12, abs=1e-15)
        assert kin[:, RS_GAP] == pytest.approx(-1e-6 + (rho - radial), abs=1e-15)


def test_a_tilted_roller_has_the_slice_gaps_of_its_tilt(bearing):
    """Tilt theta about the rolling direction: the gaps are h_0 + x_k sin(theta), the
    sliced law's h_0 + x_k tan(theta) to x_k theta^3 / 2, and the normal forces' moment
    about the roller's middle is the wrench's component along the rolling direction."""
    p, g, specs = bearing
    spec, r, ri = specs["law_inner"], g.roller_radius, g.inner_raceway_radius
    theta, middle = 1e-3, -1e-6
    e = np.array([math.sin(theta), 0.0, math.cos(theta)])
    ring = (ZERO, Z, ZERO, ZERO, 0.0, ri)
    roller = (np.array([ri + r + middle, 0.0, 0.0]), e, ZERO, ZERO)
    kin, forces, (force, moment) = _sliced(True, spec, 16, ring, roller, r)
    x = slice_centres(spec.length, 16)
    expected = np.zeros(16)
    slice_gaps(middle, theta, x, np.zeros(16), expected)
    assert kin[:, RS_GAP] == pytest.approx(middle + x * math.sin(theta), abs=1e-15)
    assert kin[:, RS_GAP] == pytest.approx(
        expected, abs=1.001 * np.abs(x).max() * (math.tan(theta) - math.sin(theta)))
    # the gap opens towards +x: the -x end carries the load
    assert forces[:, SF_NORMAL][x < 0].sum() > 10 * forces[:, SF_NORMAL][x > 0].sum()
    # the normal forces' lever x_k e: moment x_k F_k (e x n) = x_k F_k y cos(theta)
    assert moment[1] == pytest.approx(math.cos(theta) * (x @ forces[:, SF_NORMAL]), rel=1e-9)


def _rotation(vector):
    """exp([vector]x), the rotation by |vector| about its direction (Rodrigues)."""
    angle = float(np.linalg.norm(vector))
    if angle == 0.0:
        return np.eye(3)
    k = vector / angle
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * cross + (1.0 - math.cos(angle)) * cross @ cross


def test_a_moving_tilting_ring_gives_the_rates_its_motion_does(bearing):
    """Against finite differences of the poses: the gap rate of every slice, and the
    conjunction's speed along the rolling direction, with the inner ring displaced,
    tilted, moving and tilting, the roller tilted, skewed and turning."""
    p, g, specs = bearing
    r, ri = g.roller_radius, g.inner_raceway_radius
    x = slice_centres(g.roller_length, 4)
    c0, v_ring = np.array([2e-6, -5e-6, 1e-6]), np.array([0.01, -0.02, 0.005])
    a0, tilt_rate = _rotation(np.array([1e-3, -2e-3, 0.0])) @ Z, np.array([0.3, -0.2, 0.0])
    p0, v = np.array([0.0041, -0.05839, 2e-5]), np.array([23.1, 1.7, 0.01])
    e0 = _rotation(np.array([1.5e-3, 0.5e-3, 0.0])) @ Z
    omega = np.array([2.0, -3.0, -4100.0])

    def kinematics(t):
        ring = (c0 + v_ring * t, _rotation(tilt_rate * t) @ a0, v_ring, tilt_rate, 0.0, ri)
        roller = (p0 + v * t, _rotation(omega * t) @ e0, v, omega)
        kin = np.zeros((len(x), RACE_SLICE_SIZE))
        race_slices(True, *ring, *roller, r, x, np.zeros(len(x)), kin)
        return kin

    h = 1e-7
    now, later, earlier = kinematics(0.0), kinematics(h), kinematics(-h)
    rate = (later[:, RS_GAP] - earlier[:, RS_GAP]) / (2 * h)
    assert now[:, RS_GAP_RATE] == pytest.approx(rate, rel=1e-6, abs=1e-9)
    # the conjunction c + q: its velocity along t is v_conj = v_ring(q).t - u_counter (spin 0)
    for k in range(len(x)):
        q = now[k, RS_RING_LEVER:RS_RING_LEVER + 3]
        t = now[k, RS_TANGENT:RS_TANGENT + 3]
        moved = ((c0 + v_ring * h + later[k, RS_RING_LEVER:RS_RING_LEVER + 3])
                 - (c0 - v_ring * h + earlier[k, RS_RING_LEVER:RS_RING_LEVER + 3])) / (2 * h)
        ring_material = v_ring + np.cross(tilt_rate, q)
        assert ring_material @ t - now[k, RS_U_COUNTER] == pytest.approx(moved @ t, rel=1e-6)


def test_the_wrenches_on_roller_and_ring_balance(bearing):
    """A skewed, tilted roller sliding axially on the moving, tilted inner ring (no
    rolling force): the forces on roller and ring cancel, and their moments about the
    roller's and the ring's centres leave only the tangential forces' couple across the
    film (the roller's contact point against the ring's, a gap apart)."""
    p, g, specs = bearing
    spec = specs["law_inner"]
    spec = replace(spec, rolling_resistance=0)
    r, ri = g.roller_radius, g.inner_raceway_radius
    c = np.array([2e-6, -5e-6, 1e-6])
    axis = _rotation(np.array([1e-3, 0.0, 0.0])) @ Z
    e = _rotation(np.array([2e-3, 0.0, 1e-3])) @ Z
    centre = c + (ri + r - 1e-6) * np.array([0.0, -1.0, 0.0])
    ring = (c, axis, np.array([0.01, 0.0, 0.0]), np.array([0.2, 0.1, 0.0]), RING_SPIN, ri)
    roller = (centre, e, np.array([23.0, 0.5, 0.1]), -4100.0 * e)
    kin, forces, (force, moment) = _sliced(True, spec, 8, ring, roller, r)
    assert abs(kin[:, RS_AXIAL_SLIDE]).min() > 0.0
    ring_force, ring_moment = ring_wrench(True, kin, forces, ri, spec.radius)
    scale = np.abs(force).max()
    assert force + ring_force == pytest.approx(np.zeros(3), abs=1e-12 * scale)
    couple = np.zeros(3)
    for k in range(len(kin)):
        tangential = (forces[k, SF_ROLLING] * kin[k, RS_TANGENT:RS_TANGENT + 3]
                      + forces[k, SF_AXIAL] * kin[k, RS_AXIS:RS_AXIS + 3])
        apart = ((centre + kin[k, RS_LEVER:RS_LEVER + 3])
                 - (c + kin[k, RS_RING_LEVER:RS_RING_LEVER + 3]))
        couple += np.cross(apart, tangential)
    total = moment + ring_moment + np.cross(centre - c, force)
    assert total == pytest.approx(couple, abs=1e-12 * scale * ri)


@pytest.mark.parametrize("inner", [True, False])
def test_the_kernels_race_contact_is_the_slices_wrenches(bearing, inner):
    """The kernel's race contact (kinematics in registers, the law slice by slice with its
    memos) against race_slices, the sliced law and the two wrenches, for a skewed and
    tilted roller with a moving, tilted inner ring and a crown."""
    from bearing_mj.dynamics.spatial.roller_contacts import race_contact
    p, g, specs = bearing
    spec = specs["law_inner" if inner else "law_outer"]
    slices, r = 8, g.roller_radius
    x = slice_centres(spec.length, slices)
    drops = 1e-7 * (x / x.max()) ** 2
    law = line_contact_parameters(slice_spec(spec, slices))
    axis = np.array([1e-3, -2e-3, 1.0]) / np.linalg.norm([1e-3, -2e-3, 1.0])
    e = np.array([3e-3, 2e-3, 1.0]) / np.linalg.norm([3e-3, 2e-3, 1.0])
    radius = g.inner_raceway_radius if inner else g.outer_raceway_radius
    ux, uy = np.array(ROLLER_XY) / math.hypot(*ROLLER_XY)
    centre = radius + (r - 0.2e-6 if inner else -r + 0.2e-6)
    pos = np.array([centre * ux, centre * uy, 2e-5])
    ring = ((np.array([*RING_XY, 1e-6]), axis, np.array([*RING_V, 0.001]),
             np.array([0.3, -0.2, 0.0])) if inner else (ZERO, Z, ZERO, ZERO))
    spin = RING_SPIN if inner else 0.0
    roller = (pos, e, np.array([*ROLLER_V, 0.05]), ROLLER_SPIN * e + np.array([4.0, -3.0, 0.0]))
    kin = np.zeros((slices, RACE_SLICE_SIZE))
    race_slices(inner, *ring, spin, radius, *roller, r, x, drops, kin)
    forces = np.zeros((slices, SLICE_FORCE_SIZE))
    sliced_contact(kin[:, RS_GAP].copy(), kin[:, RS_GAP_RATE].copy(), kin[:, RS_U_ROLLER].copy(),
                   kin[:, RS_U_COUNTER].copy(), kin[:, RS_AXIAL_SLIDE].copy(), law, forces)
    expected = np.concatenate([*roller_wrench(inner, kin, forces, r, spec.radius),
                               *ring_wrench(inner, kin, forces, radius, spec.radius)])
    on_roller, on_ring = np.zeros(6), np.zeros(6)
    normal, smallest, *_ = race_contact(
        inner, tuple(tuple(float(c) for c in a) for a in ring), spin, radius,
        tuple(tuple(float(c) for c in a) for a in roller), r, x, drops, law,
        np.zeros(slices * 64), on_roller, on_ring)
    got = np.concatenate([on_roller, on_ring])
    assert normal == pytest.approx(forces[:, SF_NORMAL].sum(), rel=1e-12)
    assert normal > 0.0
    assert smallest == pytest.approx(kin[:, RS_GAP].min(), rel=1e-12)
    assert np.abs(got - expected).max() < 1e-12 * np.abs(expected).max()
