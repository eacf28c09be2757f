"""A free cage's pocket walls against a roller in slices: the planar wall geometry at a
parallel roller, and the gaps of a skewed one."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.contact.roller_slices import slice_centres
from bearing_mj.dynamics.kernel.contacts import wall_geometry
from bearing_mj.dynamics.kernel_parameters import wall_segment_block
from bearing_mj.dynamics.layout import WALL_SEGMENT_WIDTH, WS_ALONG_R, WS_ALONG_T, WS_END, WS_START
from bearing_mj.dynamics.spatial.pocket_slices import (PS_ALONG_Z, PS_EDGE_WEIGHT, PS_GAP,
                                                       PS_NORMAL, POCKET_SLICE_SIZE,
                                                       pocket_slices)
from bearing_mj.geometry.derived import derive_geometry
from bearing_mj.params import load_parameters

POCKET = 3
CAGE_ANGLE = 0.3
CAGE_P = np.array([1e-5, -2e-5, 3e-6])


@pytest.fixture(scope="module")
def pocket():
    p = load_parameters(DEFAULT_PARAMETERS)
    g = derive_geometry(p)
    c, s = math.cos(CAGE_ANGLE), math.sin(CAGE_ANGLE)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    psi = g.pocket_angles[POCKET]
    axis = np.array([math.cos(psi), math.sin(psi)])
    radial = rotation @ np.array([axis[0], axis[1], 0.0])
    tangent = rotation @ np.array([-axis[1], axis[0], 0.0])
    return dict(g=g, segments=wall_segment_block(p, g, g.wall_offsets), rotation=rotation,
                axis=axis, radial=radial, tangent=tangent,
                origin=CAGE_P + g.pitch_radius * radial,
                centres=slice_centres(g.roller_length, 8))


def _on_flat(f, w, gap):
    """A roller centre (world) whose tangent point lies mid-flat on wall w, ``gap`` off."""
    g, seg = f["g"], f["segments"][WALL_SEGMENT_WIDTH * w:WALL_SEGMENT_WIDTH * (w + 1)]
    m = g.wall_normals[w]
    along = np.array([seg[WS_ALONG_T], seg[WS_ALONG_R]])
    middle = 0.5 * (seg[WS_START] + seg[WS_END])
    t_r = g.wall_offsets[w] * m + middle * along - (g.roller_radius + gap) * m
    return f["origin"] + t_r[0] * f["tangent"] + t_r[1] * f["radial"]


def _slices(f, w, p, e):
    g = f["g"]
    out = np.zeros((len(f["centres"]), POCKET_SLICE_SIZE))
    pocket_slices(CAGE_P, f["rotation"], f["axis"], g.pitch_radius, p, e, g.roller_radius,
                  f["centres"], g.wall_normals[w], g.wall_offsets[w], f["segments"],
                  WALL_SEGMENT_WIDTH * w, out)
    return out


@pytest.mark.parametrize("w", range(4))
def test_a_parallel_roller_meets_the_planar_wall_geometry(pocket, w):
    """Parallel to the cage, every slice is the planar kernel's wall geometry of the
    roller's centre, on the flat and on the edge round alike."""
    f, g = pocket, pocket["g"]
    for gap in (-1e-6, 5e-6):
        for shift in (0.0, 0.2e-3, -0.3e-3):   # along the wall: flat, then towards the round
            p = _on_flat(f, w, gap) + shift * f["tangent"]
            out = _slices(f, w, p, f["rotation"][:, 2].copy())
            d = p - f["origin"]
            planar = wall_geometry.py_func(d @ f["tangent"], d @ f["radial"],
                                           g.wall_normals[w][0], g.wall_normals[w][1],
                                           g.wall_offsets[w], g.roller_radius, f["segments"],
                                           WALL_SEGMENT_WIDTH * w)
            for row in out:
                if math.isinf(planar[0]):
                    assert math.isinf(row[PS_GAP])
                    continue
                assert row[PS_GAP] == pytest.approx(planar[0], abs=1e-15)
                assert row[PS_EDGE_WEIGHT] == pytest.approx(planar[3], abs=1e-12)
                normal = planar[1] * f["tangent"] + planar[2] * f["radial"]
                assert row[PS_NORMAL:PS_NORMAL + 3] == pytest.approx(normal, abs=1e-12)
            assert out[:, PS_ALONG_Z] == pytest.approx(
                f["centres"] + d @ f["rotation"][:, 2], abs=1e-15)


def test_a_skewed_roller_opens_one_end_and_closes_the_other(pocket):
    """Skew psi about the pocket's radial axis moves slice k by x_k sin(psi) along the
    pocket's circumference: on a flat of normal (m_t, m_r) its gap changes by
    -x_k sin(psi) m_t. Walls facing each other circumferentially (m_t of opposite signs)
    change in opposite senses at one end: together they put a couple on the roller
    against its skew."""
    f, g = pocket, pocket["g"]
    psi = 2e-3
    e = math.cos(psi) * f["rotation"][:, 2] + math.sin(psi) * f["tangent"]
    ends = {}
    for w in range(4):
        p = _on_flat(f, w, 2e-6)
        aligned = _slices(f, w, p, f["rotation"][:, 2].copy())
        skewed = _slices(f, w, p, e)
        flat = aligned[:, PS_EDGE_WEIGHT] == 0.0
        assert flat.any()
        mt = g.wall_normals[w][0]
        change = skewed[:, PS_GAP] - aligned[:, PS_GAP]
        assert change[flat] == pytest.approx(-f["centres"][flat] * math.sin(psi) * mt,
                                             abs=1e-15)
        ends[w] = change[-1] - change[0]
    mts = [g.wall_normals[w][0] for w in range(4)]
    facing = [(a, c) for a in range(4) for c in range(4) if mts[a] * mts[c] < 0]
    assert facing
    for a, c in facing:
        assert ends[a] * ends[c] < 0.0


def test_a_tilted_cage_carries_its_walls_with_it(pocket):
    """Cage and roller tilted together (about a radial line through the cage's centre):
    the gaps, the edge weights and the axial places are the untilted ones, the normals
    turned with the cage."""
    f, g = pocket, pocket["g"]
    c, s = math.cos(0.01), math.sin(0.01)
    tilt = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    for w in range(4):
        p = _on_flat(f, w, 2e-6) + 0.1e-3 * f["rotation"][:, 2]
        e = math.cos(1e-3) * f["rotation"][:, 2] + math.sin(1e-3) * f["tangent"]
        level = _slices(f, w, p, e)
        tilted = np.zeros_like(level)
        pocket_slices(CAGE_P, tilt @ f["rotation"], f["axis"], g.pitch_radius,
                      CAGE_P + tilt @ (p - CAGE_P), tilt @ e, g.roller_radius, f["centres"],
                      g.wall_normals[w], g.wall_offsets[w], f["segments"],
                      WALL_SEGMENT_WIDTH * w, tilted)
        assert tilted[:, PS_GAP] == pytest.approx(level[:, PS_GAP], abs=1e-15)
        assert tilted[:, PS_EDGE_WEIGHT] == pytest.approx(level[:, PS_EDGE_WEIGHT], abs=1e-12)
        assert tilted[:, PS_ALONG_Z] == pytest.approx(level[:, PS_ALONG_Z], abs=1e-15)
        turned = (tilt @ level[:, PS_NORMAL:PS_NORMAL + 3].T).T
        assert tilted[:, PS_NORMAL:PS_NORMAL + 3] == pytest.approx(turned, abs=1e-12)
