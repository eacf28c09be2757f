"""The roller ends' contacts: an end face pressed evenly into a rib or a pocket end bears
as the rigid punch the foundation is matched to; a tilted face bears on its deepest part;
the law never pulls and its traction opposes the slide."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bearing_mj.contact.end_face import foundation_modulus, foundation_pressure
from bearing_mj.dynamics.spatial.end_contacts import end_face, face_points, face_reach

R = 5e-3           # the default roller's radius (m)
PITCH = 60e-3      # its pitch radius (m)
E_REDUCED = 2.3e11  # steel on steel, E' (Pa)
X, Y, Z = np.eye(3)


def _press(depth, tilt=0.0, slide=0.0, band=(0.0, 1.0)):
    """An end face at (PITCH, 0, +l/2) pressed ``depth`` into the plane z = 0 of a fixed
    body, tilted by ``tilt`` about y, sliding along y at ``slide``: (force, moment about
    the face's centre, normal force, absorbed power)."""
    points, area = face_points(R)
    centre = np.array([PITCH, 0.0, depth])
    face_x = np.array([math.cos(tilt), 0.0, -math.sin(tilt)])
    modulus = foundation_modulus(E_REDUCED, math.pi * R**2)
    on_roller, on_counter = np.zeros(6), np.zeros(6)
    zero = np.zeros(3)
    fn, power = end_face(centre, face_x, Y.copy(), points, area,
                         (centre, np.array([0.0, slide, 0.0]), zero), (zero, Z.copy(), 0.0),
                         (zero, Z.copy(), band[0], band[1]), (zero, zero, zero),
                         (modulus, 0.0, 0.1, 1e-3), on_roller, on_counter)
    return on_roller, on_counter, fn, power, modulus


def test_an_even_press_has_the_punch_stiffness():
    """A rigid flat punch of radius a on a half-space: F = a E' delta (Johnson 1985, 3.8)."""
    on_roller, on_counter, fn, _, _ = _press(1e-6)
    assert fn == pytest.approx(R * E_REDUCED * 1e-6, rel=1e-12)
    assert on_roller[2] == pytest.approx(-fn, rel=1e-12)
    assert on_roller[:3] == pytest.approx(-on_counter[:3], abs=1e-9)
    assert np.abs(on_roller[3:]).max() < 1e-9 * fn * R     # even: no moment about it


def test_a_tilted_face_bears_on_its_deeper_side():
    on_roller, _, fn, _, _ = _press(0.0, tilt=-1e-3)     # the +x side enters the plane
    assert fn > 0.0
    assert on_roller[4] > 0.0                  # the push at +x turns the face about +y


def test_the_face_bears_only_within_the_counter_faces_band():
    _, _, whole, _, _ = _press(1e-6)
    _, _, outer, _, _ = _press(1e-6, band=(PITCH + 0.5 * R, 1.0))
    assert 0.0 < outer < 0.3 * whole


def test_the_law_never_pulls_and_its_traction_opposes_the_slide():
    assert foundation_pressure(-1e-6, 0.0, 1e15, 1.0) == 0.0
    assert foundation_pressure(1e-6, -10.0, 1e15, 1.0) == 0.0    # damping cannot pull
    on_roller, _, fn, power, _ = _press(1e-6, slide=1.0)
    assert on_roller[1] == pytest.approx(-0.1 * fn / math.sqrt(1.0 + 1e-6), rel=1e-9)
    assert power == pytest.approx(0.1 * fn / math.sqrt(1.0 + 1e-6), rel=1e-9)


def test_a_face_short_of_the_plane_is_out_of_reach():
    centre = np.array([PITCH, 0.0, -1e-5])
    face_x = np.array([math.cos(1e-3), 0.0, -math.sin(1e-3)])
    reach = face_reach(centre, face_x, Y.copy(), np.zeros(3), Z.copy(), 0.0, R)
    assert reach == pytest.approx(-1e-5 + R * math.sin(1e-3), rel=1e-9)
