"""Thermal deformation and clearances against hand calculations (paper eqs. 1-4).

The hand checks of eqs. 1-4 use the paper's reading (free rings, 40 um clearance,
exponential viscosity: ``as_printed``); the mounted rings are in test_mounting.py.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from bearing_mj.geometry.derived import derive_geometry
from bearing_mj.thermal import (ClearanceClosedError, apply_deformation,
                                solve_bearing_temperatures, thermal_deformation,
                                wall_geometry)

TEMPS = {"roller": 60.0, "inner_race": 55.0, "outer_race": 50.0,
         "wall_a": 45.0, "wall_b": 46.0, "wall_c": 47.0, "wall_d": 48.0}
STRAIGHT = {"pocket.alpha": math.pi / 2, "pocket.beta": math.pi / 2}


def test_rings_roller_and_radial_clearance_hand(as_printed):
    d = thermal_deformation(as_printed, TEMPS)
    gamma = 11.7e-6
    d_i, d_o = 0.110 - 20e-6, 0.130 + 20e-6  # dm -/+ D -/+ Pd/2
    u_i, u_o, u_r = gamma * 30 * d_i, gamma * 25 * d_o, gamma * 35 * 0.010
    assert d.inner_raceway_growth == pytest.approx(u_i, rel=1e-12)
    assert d.outer_raceway_growth == pytest.approx(u_o, rel=1e-12)
    assert d.roller_growth == pytest.approx(u_r, rel=1e-12)
    assert d.diametral_clearance == pytest.approx(40e-6 + u_o - u_i - 2 * u_r, rel=1e-9)
    # 40 + 38.03 - 38.60 - 8.19 um
    assert d.diametral_clearance == pytest.approx(31.24e-6, abs=0.01e-6)
    assert not d.closed and d.message == "all clearances open"


def test_straight_pocket_wall_geometry_hand(as_printed):
    p = as_printed.replace(**STRAIGHT)
    r_p, r_in, r_out, s = 0.06, 0.11446 / 2, 0.12446 / 2, 0.005 + 50e-6
    wg = wall_geometry(r_p, r_in, r_out, 26, math.pi / 2, math.pi / 2, s)
    assert wg.split_radius == r_p
    # the wall line t = s from the pitch circle to the cage OD / bore
    assert wg.face_lengths[0] == pytest.approx(math.sqrt(r_out**2 - s**2) - math.sqrt(r_p**2 - s**2))
    assert wg.face_lengths[1] == pytest.approx(math.sqrt(r_p**2 - s**2) - math.sqrt(r_in**2 - s**2))

    def bar(rho):  # arc width of the bar: rho (2 pi / Z - 2 asin(s / rho))
        return rho * (2 * math.pi / 26 - 2 * math.asin(s / rho))

    mean_a = quad(bar, r_p, r_out)[0] / (r_out - r_p)
    mean_b = quad(bar, r_in, r_p)[0] / (r_p - r_in)
    assert wg.mean_bar_widths[0] == pytest.approx(mean_a, rel=1e-6)
    assert wg.mean_bar_widths[1] == pytest.approx(mean_b, rel=1e-6)
    # u_p = Gamma_c dT b/2 (sin 90 = 1); sigma~ = sigma - u_r/2 - u_p
    d = thermal_deformation(p, TEMPS)
    gc = 12.3e-6
    for k, (w, mean) in enumerate(zip("abcd", (mean_a, mean_b, mean_a, mean_b))):
        u_p = gc * (TEMPS[f"wall_{w}"] - 25.0) * mean / 2
        assert d.wall_growths[k] == pytest.approx(u_p, rel=1e-6)
        assert d.pocket_clearances[k] == pytest.approx(
            50e-6 - 11.7e-6 * 35 * 0.010 / 2 - u_p, rel=1e-6)


def test_v_pocket_wall_geometry_is_consistent(as_printed):
    g = derive_geometry(as_printed)
    a, b = as_printed.pocket.alpha, as_printed.pocket.beta
    s = g.wall_offsets[0]
    wg = wall_geometry(g.pitch_radius, 0.11446 / 2, 0.12446 / 2, 26, a, b, s)
    # vertex of walls a and b: solve m_a . x = s, m_b . x = s by hand (pocket frame)
    vertex = np.linalg.solve(g.wall_normals[:2], [s, s])
    assert wg.split_radius == pytest.approx(math.hypot(vertex[0], g.pitch_radius + vertex[1]))
    # wall a runs from the vertex along its line to the cage OD
    direction = np.array([-g.wall_normals[0, 1], g.wall_normals[0, 0]])
    end = vertex + wg.face_lengths[0] * direction
    assert math.hypot(end[0], g.pitch_radius + end[1]) == pytest.approx(0.12446 / 2)
    assert wg.face_lengths[0] == wg.face_lengths[2] and wg.face_lengths[1] == wg.face_lengths[3]
    # the bar narrows to its narrowest width at the vertex: every mean is wider
    assert min(wg.mean_bar_widths) > g.narrowest_bar_width
    d = thermal_deformation(as_printed, TEMPS)
    for k, theta in enumerate((a, b, a, b)):
        assert d.wall_growths[k] == pytest.approx(
            12.3e-6 * (TEMPS["wall_" + "abcd"[k]] - 25.0) * wg.mean_bar_widths[k] / 2
            * math.sin(theta), rel=1e-6)


def test_guide_clearance_and_cage_temperature_hand(as_printed):
    d = thermal_deformation(as_printed, TEMPS)
    t_cage = (45 + 46 + 47 + 48) / 4
    assert d.cage_temperature == pytest.approx(t_cage)
    land, od = 0.12446 + as_printed.cage.guide_diametral_clearance, 0.12446
    expected = land * (1 + 11.7e-6 * 25) - od * (1 + 12.3e-6 * (t_cage - 25))
    assert d.guide_diametral_clearance == pytest.approx(expected, rel=1e-9)


def test_viscosity_at_film_temperature(as_printed):
    d = thermal_deformation(as_printed, TEMPS)
    t_film = (2 * 60 + 55 + 50) / 4
    assert d.film_temperature == pytest.approx(t_film)
    assert d.viscosity == pytest.approx(0.033 * math.exp(-0.032 * (t_film - 25.0)), rel=1e-12)
    assert d.contact_viscosities["wall_a"] == pytest.approx(
        0.033 * math.exp(-0.032 * (52.5 - 25.0)), rel=1e-12)


def test_room_temperature_means_no_deformation(as_printed):
    d = thermal_deformation(as_printed, {n: 25.0 for n in TEMPS})
    assert d.inner_raceway_growth == d.outer_raceway_growth == d.roller_growth == 0.0
    assert d.diametral_clearance == pytest.approx(40e-6, rel=1e-9)
    assert d.pocket_clearances == pytest.approx((50e-6,) * 4)
    assert d.guide_diametral_clearance == pytest.approx(as_printed.cage.guide_diametral_clearance)
    assert as_printed.cage.guide_diametral_clearance == pytest.approx(200e-6)


def test_closing_clearance_is_reported_not_raised(as_printed):
    hot_roller = dict(TEMPS, roller=500.0)  # u_r / 2 = 27.8 um of 50 um, plus the radial 40 um
    d = thermal_deformation(as_printed, hot_roller)
    assert d.closed
    assert "radial clearance closed" in d.message
    hot_inner = dict(TEMPS, inner_race=200.0)  # u_i = 225 um > 40 um
    d = thermal_deformation(as_printed, hot_inner)
    assert d.closed and "radial" in d.message and d.diametral_clearance < 0
    with pytest.raises(ClearanceClosedError, match="radial"):
        apply_deformation(as_printed, d)
    tight = as_printed.replace(**{"pocket.clearance": 5e-6})
    # u_r/2 = 2.05 um; wall b, d at 300 C: u_p = 12.3e-6 * 275 * b/2 * sin(beta) = 3.9 um
    d = thermal_deformation(tight, dict(TEMPS, wall_b=300.0, wall_d=300.0))
    assert "wall b closed" in d.message and "wall d closed" in d.message
    assert "wall a closed" not in d.message and "radial" not in d.message
    assert d.pocket_clearances[0] > 0 > d.pocket_clearances[1]


def test_apply_deformation_round_trip(as_printed):
    d = thermal_deformation(as_printed, TEMPS)
    hot = apply_deformation(as_printed, d)
    g = derive_geometry(hot)
    assert g.inner_raceway_diameter == pytest.approx(d.inner_raceway_diameter, rel=1e-13)
    assert g.outer_raceway_diameter == pytest.approx(d.outer_raceway_diameter, rel=1e-13)
    assert g.diametral_clearance == pytest.approx(d.diametral_clearance, rel=1e-9)
    assert hot.geometry.roller_diameter == d.roller_diameter
    assert hot.pocket.clearance == pytest.approx(np.mean(d.pocket_clearances))
    assert g.guide_land_diameter == pytest.approx(
        0.12446 + as_printed.cage.guide_diametral_clearance + d.land_growth, rel=1e-12)
    assert hot.lubricant == as_printed.lubricant  # the dynamics take d.viscosity
    assert np.allclose(d.wall_offsets(), d.roller_diameter / 2 + np.array(d.pocket_clearances))


def test_deformation_from_a_solution_and_missing_nodes(as_printed, sample_heat):
    s = solve_bearing_temperatures(as_printed, sample_heat)
    d = thermal_deformation(as_printed, s)
    assert d.roller_growth > 0 and all(u > 0 for u in d.wall_growths)
    assert set(d.to_dict()) >= {"pocket_clearances", "closed", "message"}
    with pytest.raises(ValueError, match="wall_c"):
        thermal_deformation(as_printed, {k: v for k, v in TEMPS.items() if k != "wall_c"})


def test_free_rings_have_no_rotation_or_fit_growth(as_printed):
    d = thermal_deformation(as_printed, TEMPS)
    assert d.inner_raceway_centrifugal_growth == d.cage_centrifugal_growth == 0.0
    assert d.inner_raceway_fit_growth == d.outer_raceway_fit_growth == 0.0
