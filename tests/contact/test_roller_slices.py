"""The sliced roller-race law: slices add up to the whole roller, the slide's direction,
the gaps of a tilted crowned roller against ISO/TS 16281's laminae."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from contact_laws import RACEWAY

from bearing_mj.contact import (MEMO_SIZE, FRICTION_LIMITING_SHEAR, line_contact_memo,
                                line_contact_parameters, line_contact_state)
from bearing_mj.contact.line_contact_layout import LAW_STIFFNESS, ROLLING_EHL
from bearing_mj.contact.roller_slices import (SF_AXIAL, SF_NORMAL, SF_POWER, SF_RESISTANCE,
                                              SF_ROLLING,
                                              SLICE_FORCE_SIZE, slice_centres, slice_gaps,
                                              slice_spec, sliced_contact)
from bearing_mj.rating import crown_drop, lamina_loads, lamina_positions
from bearing_mj.rating.reference_life import LINE_CONTACT_STIFFNESS_SI

#: The raceway law three ways: the traction curve flooded to a cut-off; limiting shear
#: with the EHL rolling force and thermal traction; starved on a 2 um supply layer.
SPECS = {
    "traction": RACEWAY,
    "limiting shear, rolling, heating": replace(
        RACEWAY, friction_kind=FRICTION_LIMITING_SHEAR, rolling_resistance=ROLLING_EHL,
        viscosity_temperature_coefficient=0.03),
    "starved": replace(RACEWAY, film_extent="starved", inlet_oil_layer=2e-6,
                       starvation_exponent=2.0),
}
#: From 5 um of approach (contact regime) to an 8 um open film.
GAPS = (-5e-6, -1e-6, -1e-7, 1e-8, 2e-7, 2e-6, 8e-6)
SPEEDS = ((20.0, 19.0), (20.0, 20.0), (5.0, -3.0), (0.0, 0.0))


def _sliced(spec, slices, gap, gap_rate, u_r, u_w, axial_slide=0.0):
    law = line_contact_parameters(slice_spec(spec, slices))
    forces = np.zeros((slices, SLICE_FORCE_SIZE))
    totals = sliced_contact(np.full(slices, gap), np.full(slices, gap_rate),
                            np.full(slices, u_r), np.full(slices, u_w),
                            np.full(slices, axial_slide), law, forces)
    return totals, forces


@pytest.mark.parametrize("name", SPECS)
@pytest.mark.parametrize("slices", [2, 8])
def test_slices_at_one_gap_carry_the_whole_rollers_law(name, slices):
    """Every term is of degree one in (l, K, Q): n slices of l/n and K/n at one gap are
    the whole roller, in every regime (measured: 3e-14 of the largest)."""
    spec = SPECS[name]
    whole = line_contact_parameters(spec)
    for gap in GAPS:
        for u_r, u_w in SPEEDS:
            for rate in (0.0, -1e-3, 2e-3):
                fn, ft, power, *_, resistance = line_contact_state(gap, rate, u_r, u_w,
                                                                   whole)
                totals, _ = _sliced(spec, slices, gap, rate, u_r, u_w)
                scale = max(abs(fn), abs(ft), 1e-300)
                assert abs(totals[SF_NORMAL] - fn) <= 1e-12 * scale, (gap, u_r, u_w, rate)
                assert abs(totals[SF_ROLLING] - ft) <= 1e-12 * scale, (gap, u_r, u_w, rate)
                assert abs(totals[SF_RESISTANCE] - resistance) <= 1e-12 * max(
                    abs(resistance), 1e-300), (gap, u_r, u_w, rate)
                assert abs(totals[SF_POWER] - power) <= 1e-12 * max(abs(power), 1e-300)


def test_palmgren_stiffness_of_each_slices_own_length_would_stiffen_the_roller():
    """Why the slices share the roller's K: K(l/n) each would be n^(1/9) stiffer."""
    from bearing_mj.contact import palmgren_stiffness
    l, e = RACEWAY.length, RACEWAY.e_reduced
    assert 8 * palmgren_stiffness(l / 8, e) == pytest.approx(
        8 ** (1 / 9) * palmgren_stiffness(l, e), rel=1e-12)
    assert slice_spec(RACEWAY, 8).stiffness == pytest.approx(RACEWAY.stiffness / 8, rel=1e-15)


def test_without_an_axial_slide_each_slice_is_the_planar_kernels_law_bit_for_bit():
    """The planar kernel evaluates its contacts through their memo; an empty memo is the
    law afresh, and so is each slice."""
    law = line_contact_parameters(slice_spec(RACEWAY, 4))
    _, forces = _sliced(RACEWAY, 4, -1e-6, 1e-3, 20.0, 19.5)
    fn, ft, power, _, _ = line_contact_memo(-1e-6, 1e-3, 20.0, 19.5, law, np.zeros(MEMO_SIZE), 0)
    assert (forces[:, SF_NORMAL] == fn).all() and (forces[:, SF_ROLLING] == ft).all()
    assert (forces[:, SF_POWER] == power).all() and (forces[:, SF_AXIAL] == 0.0).all()


@pytest.mark.parametrize("name", SPECS)
def test_an_axial_slide_turns_the_traction_along_the_slide(name):
    """Isotropic traction: the force opposes the slide (du, s_a), is as large as the law's
    at the slide's magnitude with the same entrainment sum, and goes over continuously
    into the planar law as s_a -> 0, for either sign of du."""
    spec = SPECS[name]
    law = line_contact_parameters(slice_spec(spec, 4))
    for du in (0.6, -0.6):
        for axial in (0.8, -0.8, 1e-9):
            _, forces = _sliced(spec, 4, -1e-6, 0.0, 20.0, 20.0 - du, axial)
            slide = math.hypot(du, axial)
            along = -(forces[0, SF_ROLLING] * du + forces[0, SF_AXIAL] * axial) / slide
            across = forces[0, SF_ROLLING] * axial - forces[0, SF_AXIAL] * du
            total = 40.0 - du
            fn, ft, *_ = line_contact_state(-1e-6, 0.0, (total + slide) / 2,
                                            (total - slide) / 2, law)
            assert along == pytest.approx(-ft, rel=1e-9)           # opposing, the law's size
            assert abs(across) <= 1e-9 * abs(ft) * slide            # along the slide
            assert along > 0.0
            assert forces[0, SF_NORMAL] == pytest.approx(fn, rel=1e-9)
        _, planar = _sliced(spec, 4, -1e-6, 0.0, 20.0, 20.0 - du, 0.0)
        assert forces[0, SF_ROLLING] == pytest.approx(planar[0, SF_ROLLING], rel=1e-6)


def test_slice_centres():
    x = slice_centres(10e-3, 5)
    assert x == pytest.approx([-4e-3, -2e-3, 0.0, 2e-3, 4e-3], abs=1e-18)
    with pytest.raises(ValueError, match="slices=0"):
        slice_centres(10e-3, 0)


def test_dry_slices_of_a_tilted_crowned_roller_carry_iso_16281s_lamina_loads():
    """The most loaded roller of ISO/TS 16281's laminae (900 N, 1 mrad tilt, its crown at
    both contacts, its stiffness c_l) as one sliced contact at rest: the slices' loads
    the laminae's Palmgren loads of the same approach, plus what the law keeps at rest
    (its film of nm, and the film load of its speed and film floors), and so is their
    moment about the roller's middle."""
    length, laminae = 7e-3, 30
    x = lamina_positions(length, laminae)
    crown = crown_drop(x, length, 3.5e-6, 1.0, math.inf)
    iso = lamina_loads(900.0, 26, length, 20e-6, crown, misalignment=1e-3)
    most = int(np.argmax(iso.loads.sum(axis=1)))
    psi = iso.azimuth[most]
    spec = replace(RACEWAY, length=length,
                   stiffness=LINE_CONTACT_STIFFNESS_SI * length ** (8 / 9))
    assert slice_centres(length, laminae) == pytest.approx(x, abs=1e-18)
    gaps = np.zeros(laminae)
    # ISO's delta = approach cos(psi) - s/2 + tan(theta) cos(psi) x - 2 P, as a gap
    middle = -(iso.approach * math.cos(psi) - 10e-6)
    tilt = -math.atan(math.tan(1e-3) * math.cos(psi))
    slice_gaps(middle, tilt, x, 2.0 * crown, gaps)
    law = line_contact_parameters(slice_spec(spec, laminae))
    forces = np.zeros((laminae, SLICE_FORCE_SIZE))
    rest = np.zeros(laminae)
    sliced_contact(gaps, rest, rest, rest, rest, law, forces)
    q = iso.loads[most]
    assert q.sum() > 100.0 and q[x > 0].sum() > 1.5 * q[x < 0].sum()   # one end more
    # the law's contact regime is Palmgren's of the approach plus the film it keeps at
    # rest (h_f, nm): the laminae's approach (q / (c_l/n))^(9/10) and that film
    loaded = q > 0.0
    k = law[LAW_STIFFNESS]
    film = np.array([line_contact_state(h, 0.0, 0.0, 0.0, law)[4] for h in gaps])
    assert (film < 0.05e-6).all()
    approach = (q[loaded] / k) ** 0.9
    assert approach == pytest.approx(-gaps[loaded], rel=1e-9)
    # what is left is one load per slice: Martin's film load 2.44 eta R (l/n) u_0 / h_f
    # at the law's floors on the entrainment (1 mm/s) and the film (1 nm), the law's rest
    extra = forces[loaded, SF_NORMAL] - k * (approach + film[loaded]) ** (10 / 9)
    at_rest = 2.44 * spec.viscosity * spec.radius * spec.length / laminae * 1e-3 / 1e-9
    assert extra == pytest.approx(at_rest, rel=0.05)
    assert forces[~loaded, SF_NORMAL].max() < 0.02 * q.max()    # open: the film's only
    assert x @ forces[:, SF_NORMAL] == pytest.approx(x @ q, rel=0.05)


@pytest.mark.parametrize("name", SPECS)
def test_the_memo_per_slice_gives_the_laws_results(name):
    """Along a walk of stage-sized changes through the contact and film regimes, with and
    without an axial slide, the memoised slices agree with the law evaluated afresh (to
    the contact solve's tolerance where the memo warm-starts it)."""
    from bearing_mj.contact import MEMO_SIZE
    from bearing_mj.contact.roller_slices import sliced_contact_memo

    slices = 8
    law = line_contact_parameters(slice_spec(SPECS[name], slices))
    memo = np.zeros(slices * MEMO_SIZE)
    rng = np.random.default_rng(3)
    gaps = np.linspace(-3e-6, 2e-6, slices)
    for step in range(200):
        gaps += rng.normal(0.0, 2e-9, slices)
        rates = rng.normal(0.0, 1e-3, slices)
        u_r = 20.0 + rng.normal(0.0, 0.05, slices)
        u_w = 19.5 + rng.normal(0.0, 0.05, slices)
        axial = np.full(slices, 0.0 if step % 2 else 0.3)
        fresh, with_memo = np.zeros((slices, SLICE_FORCE_SIZE)), np.zeros((slices, SLICE_FORCE_SIZE))
        sliced_contact(gaps, rates, u_r, u_w, axial, law, fresh)
        sliced_contact_memo(gaps, rates, u_r, u_w, axial, law, memo, with_memo)
        scale = np.abs(fresh).max(axis=0) + 1e-300
        assert (np.abs(with_memo - fresh) <= 1e-10 * scale).all(), step
