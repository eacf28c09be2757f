"""A roller's line contact cut into slices along its length: the spatial model's
roller-race law (docs/reference/roller_slices.md).

Slice k of n sits at x_k from the roller's middle (the centres of n equal widths l/n,
:func:`slice_centres`) and carries the planar model's lubricated line-contact law
(:mod:`.line_contact`) over its own width: the law's spec with length l/n and Palmgren
stiffness K/n (:func:`slice_spec`). Every term of that law is of degree one in (l, K, Q)
together: the films' loads and the squeeze, shear and rolling coefficients grow with l,
while the film thickness and the Hertz half width depend on Q/l alone. So n slices at one
gap and one speed carry exactly the whole roller's law (tests/contact/test_roller_slices.py,
to round-off). Palmgren's stiffness of a length is not additive (K ~ l^(8/9): n slices of
K(l/n) each would be n^(1/9) stiffer than the roller), which is why every slice takes the
whole roller's K over n, as ISO/TS 16281:2008 shares c_l over its laminae.

The gap of slice k is h_k = h_0 + x_k tan(theta) + P(x_k) (:func:`slice_gaps`): h_0 the
gap at the roller's middle, theta the tilt of the roller's axis against the raceway's
generatrix in the plane of the contact normal (positive: the gap opens towards +x), P the
roller's crown drop at x_k (Johns & Gohar 1981, Fujiwara & Kawase 2007;
:func:`bearing_mj.rating.profile.crown_drop`). The raceway is straight: the crown is the
roller's, so P counts once per contact.

A slice slides in two directions: along the rolling direction by du = u_r - u_w, and
along the roller's axis by the axial slide s_a (a skewed roller's). The traction is
isotropic (Harris & Kotzalas 2007, *Advanced Concepts of Bearing Technology*, ch. 5, take
the traction along the sliding velocity in a skewed roller's contact): the law is
evaluated at the slide's magnitude s = sqrt(du^2 + s_a^2) with the same entrainment sum
u_r + u_w, and its tangential force is shared along du / s and s_a / s. Without an axial
slide the slice's law is the planar law itself, bit for bit. The films' rolling force F_R
is the planar law's, along the rolling direction (the caller places it as the planar
kernel does).

Symbols (SI)

=========  ==========================================================  ==========
symbol     meaning                                                     unit
=========  ==========================================================  ==========
l          effective roller length                                      m
n          slices per roller                                            -
x_k        centre of slice k from the roller's middle                   m
h_0        gap at the roller's middle, along the contact normal         m
theta      tilt of the roller's axis against the raceway                rad
P(x)       the roller's crown drop                                       m
s_a        axial slide of the roller's surface on the raceway           m/s
=========  ==========================================================  ==========
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from numba import njit

from ..offsets import field_offsets
from .line_contact_memo import MEMO_SIZE, line_contact_memo
from .line_contact_parameters import LineContactSpec

# ---- one slice's results, a row of the ``forces`` array (offsets generated) -----------
SLICE_FORCE_FIELDS = (
    ("normal", 1),        # normal force F >= 0, pushing roller and raceway apart (N)
    ("rolling", 1),       # tangential force on the roller along the rolling tangent (N)
    ("axial", 1),         # tangential force on the roller along its axis (N)
    ("resistance", 1),    # the films' rolling force F_R, signed as the planar law's (N)
    ("power", 1),         # dissipated power of friction and damping (W)
)
_SF, SLICE_FORCE_SIZE = field_offsets(SLICE_FORCE_FIELDS)
SF_NORMAL = _SF["normal"]
SF_ROLLING = _SF["rolling"]
SF_AXIAL = _SF["axial"]
SF_RESISTANCE = _SF["resistance"]
SF_POWER = _SF["power"]


def slice_centres(length: float, slices: int) -> np.ndarray:
    """Centres x_k of ``slices`` equal widths along the roller, from its middle.

    Parameters
    ----------
    length : float
        Effective roller length l (m).
    slices : int
        Number of slices n (at least 1).

    Returns
    -------
    numpy.ndarray
        x_k (m), shape (n,), ascending, symmetric about 0.

    Raises
    ------
    ValueError
        Fewer than one slice.
    """
    if slices < 1:
        raise ValueError(f"slices={slices}: must be at least 1")
    return (np.arange(slices) + 0.5) * (length / slices) - 0.5 * length


def slice_spec(spec: LineContactSpec, slices: int) -> LineContactSpec:
    """One slice's law: the whole roller's spec over a width l/n with stiffness K/n.

    Parameters
    ----------
    spec : LineContactSpec
        The whole roller's contact (its length l and Palmgren stiffness K).
    slices : int
        Number of slices n (at least 1).

    Returns
    -------
    LineContactSpec
        The same law with length l/n and stiffness K/n.

    Raises
    ------
    ValueError
        Fewer than one slice.
    """
    if slices < 1:
        raise ValueError(f"slices={slices}: must be at least 1")
    return replace(spec, length=spec.length / slices, stiffness=spec.stiffness / slices)


@njit(cache=True)
def slice_gaps(middle_gap, tilt, centres, drops, gaps):
    """The gap of every slice, h_k = h_0 + x_k tan(theta) + P(x_k), into ``gaps``.

    Parameters
    ----------
    middle_gap : float
        h_0, the gap at the roller's middle (m), positive = open.
    tilt : float
        theta, the roller axis's tilt against the raceway in the plane of the normal
        (rad), positive: the gap opens towards +x.
    centres : numpy.ndarray
        x_k (m), :func:`slice_centres`.
    drops : numpy.ndarray
        P(x_k), the crown's drop at each centre (m).
    gaps : numpy.ndarray
        Output, h_k (m), written in place.
    """
    slope = math.tan(tilt)
    for k in range(centres.shape[0]):
        gaps[k] = middle_gap + centres[k] * slope + drops[k]


@njit(cache=True, inline="always")
def slide_speeds(u_roller, u_counter, axial_slide):
    """The surface speeds the law is evaluated at for a slide in two directions.

    With an axial slide the law sees the same entrainment sum and the slide's whole
    magnitude s = sqrt(du^2 + s_a^2) (isotropic traction); without one, the speeds
    themselves.

    Parameters
    ----------
    u_roller, u_counter : float
        The roller's and the raceway's surface speeds along the rolling tangent, relative
        to the conjunction (m/s).
    axial_slide : float
        s_a, the roller surface's speed along its axis relative to the raceway's (m/s).

    Returns
    -------
    tuple of float
        The two speeds for the law (m/s), du = u_r - u_w and s (m/s).
    """
    du = u_roller - u_counter
    if axial_slide == 0.0:
        return u_roller, u_counter, du, abs(du)
    slide = math.sqrt(du * du + axial_slide * axial_slide)
    mean = 0.5 * (u_roller + u_counter)
    return mean + 0.5 * slide, mean - 0.5 * slide, du, slide


@njit(cache=True, inline="always")
def _record(forces, totals, k, fn, ft, du, slide, axial_slide, resistance, power):
    """Slice k's row of ``forces`` (its traction shared along du and s_a), added to
    ``totals``."""
    if axial_slide == 0.0:
        rolling, axial = ft, 0.0
    else:
        rolling, axial = ft * du / slide, ft * axial_slide / slide
    forces[k, SF_NORMAL] = fn
    forces[k, SF_ROLLING] = rolling
    forces[k, SF_AXIAL] = axial
    forces[k, SF_RESISTANCE] = resistance
    forces[k, SF_POWER] = power
    for j in range(SLICE_FORCE_SIZE):
        totals[j] += forces[k, j]


@njit(cache=True, inline="always")
def _slices(gaps, gap_rates, u_roller, u_counter, axial_slide, law, memo, fresh, forces):
    """Every slice through the planar kernel's memoised law: ``fresh``, one empty memo
    (which admits nothing) for every slice; otherwise slice k's own memo at
    k * MEMO_SIZE. Returns the sums over the slices."""
    totals = np.zeros(SLICE_FORCE_SIZE)
    for k in range(gaps.shape[0]):
        u_r, u_w, du, slide = slide_speeds(u_roller[k], u_counter[k], axial_slide[k])
        if fresh:
            memo[:] = 0.0
        fn, ft, power, _, resistance = line_contact_memo(gaps[k], gap_rates[k], u_r, u_w, law,
                                                         memo, 0 if fresh else k * MEMO_SIZE)
        _record(forces, totals, k, fn, ft, du, slide, axial_slide[k], resistance, power)
    return totals


@njit(cache=True)
def sliced_contact(gaps, gap_rates, u_roller, u_counter, axial_slide, law, forces):
    """Every slice's lubricated line contact into ``forces``, the law evaluated afresh.

    Rows of ``forces`` as :data:`SLICE_FORCE_FIELDS`; each slice's speeds as
    :func:`slide_speeds`. The law is the planar kernel's own evaluation
    (:func:`.line_contact_memo.line_contact_memo` with an empty memo, which renews
    nothing it reads: the compiled law the kernel shares, not another copy of it).

    Parameters
    ----------
    gaps, gap_rates : numpy.ndarray
        Each slice's gap h_k (m) and its rate (m/s).
    u_roller, u_counter : numpy.ndarray
        Each slice's roller and raceway surface speeds along the rolling tangent, relative
        to the conjunction (m/s).
    axial_slide : numpy.ndarray
        Each slice's s_a (m/s).
    law : numpy.ndarray
        One slice's law (:func:`slice_spec` through ``line_contact_parameters``; its
        entries in their layout's units).
    forces : numpy.ndarray
        Output, shape (n, SLICE_FORCE_SIZE), written in place (N, the power W: its
        columns' units).

    Returns
    -------
    numpy.ndarray
        The sums over the slices, laid out as one row of ``forces`` (N, N, N, N, W); the
        first moment of the normal forces about the roller's middle is
        ``centres @ forces[:, SF_NORMAL]`` (N m).
    """
    return _slices(gaps, gap_rates, u_roller, u_counter, axial_slide, law,
                   np.zeros(MEMO_SIZE), True, forces)


@njit(cache=True)
def sliced_contact_memo(gaps, gap_rates, u_roller, u_counter, axial_slide, law, memo,
                        forces):
    """:func:`sliced_contact` with the planar kernel's memo for every slice.

    Slice k's memo is ``memo[k * MEMO_SIZE:(k + 1) * MEMO_SIZE]``
    (:func:`.line_contact_memo.line_contact_memo`: bit-identical where it skips the
    film's work, to the solver's tolerance where it warm-starts the contact regime).

    Parameters
    ----------
    gaps, gap_rates : numpy.ndarray
        Each slice's gap h_k (m) and its rate (m/s).
    u_roller, u_counter : numpy.ndarray
        Each slice's roller and raceway surface speeds along the rolling tangent, relative
        to the conjunction (m/s).
    axial_slide : numpy.ndarray
        Each slice's s_a (m/s).
    law : numpy.ndarray
        One slice's law (its entries in their layout's units).
    memo : numpy.ndarray
        n memos (``MEMO_FIELDS``, in their units), zero or written by earlier calls with
        the same law, renewed in place.
    forces : numpy.ndarray
        Output, shape (n, SLICE_FORCE_SIZE), written in place (N, the power W: its
        columns' units).

    Returns
    -------
    numpy.ndarray
        The sums over the slices, laid out as one row of ``forces`` (N, the power W: its
        columns' units).
    """
    return _slices(gaps, gap_rates, u_roller, u_counter, axial_slide, law, memo, False,
                   forces)
