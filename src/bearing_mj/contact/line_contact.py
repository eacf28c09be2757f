"""One lubricated line-contact law for every roller contact (docs/MODEL.md section 8.3).

The same function serves roller-inner race, roller-outer race and each roller-pocket
wall; each contact has its own parameter array (equivalent radius, friction model, film
cut-off) built once by :func:`line_contact_parameters`. :func:`line_contact` is a pure
numba function of its arguments: no state is kept between calls, so the RK4 stages of a
MuJoCo step can call it in any order and the dissipated energy closes.

Symbols (SI)

==========  ==========================================================  ============
symbol      meaning                                                     unit
==========  ==========================================================  ============
h           geometric gap between the undeformed surfaces (> 0 open)    m
h_dot       dh/dt                                                       m/s
u_r, u_w    surface speeds of roller and counter-surface along the      m/s
            contact tangent, relative to the conjunction
Sum u       entrainment sum |u_r + u_w| (floored smoothly)              m/s
u_bar       Sum u / 2, the mean speed of the EHL film formulas          m/s
du          sliding speed u_r - u_w                                     m/s
h_f         EHL film thickness Delta_cl at the load Q (film formula)    m
h_c         film extent: beyond it the contact exerts nothing (the      m
            fixed cut-off, or the supply layer h_oil when starved)
delta       Hertz penetration h_f - h in the contact regime             m
A           2.44 eta R l Sum u, so that the Martin force is A/h         N m
K           Palmgren stiffness, Q_el = K delta^(10/9)                   N/m^(10/9)
alpha_h     Hunt-Crossley factor                                        s/m
Q           quasi-static load of the contact, Q = Q_el + Q_hd           N
F           normal force returned (Q plus damping, >= 0)                N
T           tangential force on the roller, opposing du                 N
P           dissipated power -T du + normal damping power, >= 0        W
F_R         rolling force of the film, signed with Sum u (its power is  N
            the kernel's, from the bodies' velocities)
==========  ==========================================================  ============

The law (every piece is derived and sourced in docs/MODEL.md section 8.3):

* film regime, h_f(Q) <= h < h_c: Q = A (1/h - 1/h_c) (Martin 1916 with the actual gap,
  minus its value at the cut-off);
* contact regime, h < h_f(Q): Q solves Q = K (h_f(Q) - h)^(10/9) + A (1/h_f(Q) - 1/h_c),
  closed by a safeguarded Halley iteration in ln Q inside the call; the load dependence
  of the film thickness *is* the film's compliance in series with the Hertz contact (its tangent is
  exactly K1 K2/(K1 + K2)), so no further series softening is applied;
* damping: Hunt-Crossley Q_el alpha_h delta_dot on the solid's deflection rate, plus the
  rigid-cylinder squeeze film C eta l R^1.5 (g^-1.5 - h_c^-1.5)(-h_dot), C = 3 pi sqrt 2, at
  the film gap g = max(h, h_f), limited smoothly to the quasi-static load (Q tanh(x/Q));
  F = max(Q + damping, 0);
* film extent (docs/MODEL.md section 8.3.6): with the fixed cut-off as above; starved
  (the default of the parameter file), the film reaches to the inlet meniscus of a
  supply layer h_oil = h_c: the Martin load, the Couette shear and the squeeze film are
  their flooded values times the starved factors Phi(g/h_oil) of :mod:`.starvation`
  (no cut-off value subtracted), and the EHL film is capped at h_oil by the starved
  film law h_raw (1 + (h_raw/h_oil)^gamma)^(-1/gamma);
* friction (section 8.3.3), by ``friction_kind``: limiting shear (the default), the
  Eyring stress limited by Lambda p at the Hertz strip's mean pressure (from the elastic
  load Q_el) plus Couette shear 2.83 eta du l (g^-1/2 - h_c^-1/2) of the flanks at the
  film gap g, with boundary friction mu_b F for the asperities' share s(g/sigma) of the
  load, continuous without a blend; or mu(du) F (Coulomb or traction curve) in the
  contact regime and Couette shear on the film side, joined by a one-sided blend from
  h_f to h_f (1 + blend_width);
* rolling force F_R of the film (section 8.3.4, returned by :func:`line_contact_memo`
  and :func:`line_contact_state`): Goksem & Hargreaves's EHL value in the contact regime,
  Martin's rigid-isoviscous c_R eta Sum u l sqrt(R) (g^-1/2 - h_c^-1/2) beyond the
  film-side blend (starved: c_R eta Sum u l sqrt(R/g) times the starved load factor); the kernel applies -F_R to both surfaces and the pressure's part
  2 F_R R/r_j at each body's centre.
"""

from __future__ import annotations

import math

from numba import njit

from ..offsets import field_offsets
from .film import FILM_DOWSON_HIGGINSON, FILM_PAN_HAMROCK
from .line_contact_parameters import *  # noqa: F401,F403  (LAW_* indices, coefficients)
from .line_contact_parameters import (LAW_BLEND_WIDTH, LAW_BOUNDARY_EXPONENT,
                                      LAW_BOUNDARY_FRICTION, LAW_BOUNDARY_GAP,
                                      LAW_ENTRAINMENT_FLOOR, LAW_EYRING_STRESS, LAW_FILM_CAP,
                                      LAW_FILM_CUTOFF, LAW_FILM_FLOOR, LAW_FILM_LOAD_EXPONENT,
                                      LAW_FILM_SPEED_EXPONENT, LAW_FRICTION_COEFFICIENT,
                                      LAW_FRICTION_KIND, LAW_HERTZ_WIDTH, LAW_HUNT_CROSSLEY,
                                      LAW_HYDRO_COEFFICIENT, LAW_INV_CUTOFF,
                                      LAW_INV_CUTOFF_POW15, LAW_INV_FILM_CAP,
                                      LAW_INV_ROUGHNESS, LAW_INV_SQRT_CUTOFF,
                                      LAW_LIMITING_SHEAR, LAW_LOG_FILM, LAW_LOG_HYDRO,
                                      LAW_LOG_ROLLING_EHL, LAW_MEMO_FILM_GROWTH,
                                      LAW_PRESSURE_VISCOSITY,
                                      LAW_PURE_FILM_FACTOR, LAW_ROLLING_HD, LAW_ROLLING_KIND,
                                      LAW_SHEAR_COEFFICIENT, LAW_SLIP_SMOOTHING,
                                      LAW_SQUEEZE_COEFFICIENT, LAW_STIFFNESS, LAW_TRACTION_A,
                                      LAW_TRACTION_B, LAW_TRACTION_C, LAW_TRACTION_D,
                                      LAW_FILM_CAP_EXPONENT, LAW_INV_OIL_LAYER,
                                      LAW_VISCOSITY, MEMO_MARGIN, ROLLING_EHL, ROLLING_FILM,
                                      ROLLING_NONE,
                                      line_contact_parameters)
from .line_contact_solve import _FASTMATH, _capped_film, _contact_load, _tanh
from .starvation import (starved_load_factor, starved_rolling_factor, starved_shear_factor,
                         starved_squeeze_factor)
from .traction import (EHL_ROLLING_U_EXPONENT, EHL_ROLLING_W_EXPONENT, FRICTION_COULOMB,
                       FRICTION_LIMITING_SHEAR, FRICTION_TRACTION, asperity_share,
                       limiting_shear_stress, smooth_sign, traction_coefficient)

# ---- the memo of :func:`line_contact_memo` (per contact, kept by the caller) ----------
#: Its fields (name, width), in order; the offsets below are generated from it.
MEMO_FIELDS = (
    ("speed_bound", 1),  # Sum u_eff may grow to this (m/s) ...
    ("load_bound", 1),   # ... and the Martin load fall to this (N) ...
    ("film_bound", 1),   # ... while the film-side blend's end stays below this (m)
    ("log_load", 1),     # ln Q of the last contact-regime solution ...
    ("has_load", 1),     # ... if this is 1
    ("contact_gap", 1),  # below this gap the contact regime is certain ...
    ("contact_speed_low", 1),   # ... while Sum u_eff stays above this ...
    ("contact_speed_high", 1),  # ... and below this
)
_MEMO, MEMO_SIZE = field_offsets(MEMO_FIELDS)  # a zero memo is empty (admits nothing)
MEMO_SPEED_BOUND = _MEMO["speed_bound"]
MEMO_LOAD_BOUND = _MEMO["load_bound"]
MEMO_FILM_BOUND = _MEMO["film_bound"]
MEMO_LOG_LOAD = _MEMO["log_load"]
MEMO_HAS_LOAD = _MEMO["has_load"]
MEMO_CONTACT_GAP = _MEMO["contact_gap"]
MEMO_CONTACT_SPEED_LOW = _MEMO["contact_speed_low"]
MEMO_CONTACT_SPEED_HIGH = _MEMO["contact_speed_high"]
#: Relative safety margin of the contact-certain gap below its bound (it covers the
#: starved load factor's fit error, < 1e-5, and rounding many times over).
_CONTACT_GAP_MARGIN = 0.999

#: Regime codes returned by :func:`line_contact`.
REGIME_OUT_OF_RANGE = 0
REGIME_FILM = 1
REGIME_CONTACT = 2


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _squeeze_extent(g, g15, law):
    """The gap factor of the rigid-cylinder squeeze film C eta l R^1.5 (this) (-h_dot) at
    the film gap g (``g15`` = g^-3/2): g^-3/2 less its value at the cut-off, or times the
    starved squeeze factor (the film between the two menisci h = h_oil)."""
    inv_oil = law[LAW_INV_OIL_LAYER]
    if inv_oil > 0.0:
        return g15 * starved_squeeze_factor(g * inv_oil)
    return g15 - law[LAW_INV_CUTOFF_POW15]


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _limited_squeeze(extent, gap_rate, load, law):
    """The squeeze film of gap factor ``extent``, limited smoothly to the quasi-static
    ``load``: Q tanh(f_sq/Q)."""
    f_sq_raw = law[LAW_SQUEEZE_COEFFICIENT] * extent * (-gap_rate)
    if load > 0.0 and f_sq_raw != 0.0:
        return load * _tanh(f_sq_raw / load)
    return 0.0


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _squeeze_force(g, g15, gap_rate, load, law):
    """Rigid-cylinder squeeze film at the film gap g (``g15`` = g^-3/2), limited to the
    quasi-static ``load`` (:func:`_squeeze_extent`, :func:`_limited_squeeze`)."""
    return _limited_squeeze(_squeeze_extent(g, g15, law), gap_rate, load, law)


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _martin_load(gap, inv_gap, a_hd, law):
    """Martin's load at the gap: A (1/h - 1/h_c) with the cut-off, (A/h) Phi(h/h_oil)
    starved (docs/MODEL.md section 8.3.6)."""
    inv_oil = law[LAW_INV_OIL_LAYER]
    if inv_oil > 0.0:
        return a_hd * inv_gap * starved_load_factor(gap * inv_oil)
    return a_hd * (inv_gap - law[LAW_INV_CUTOFF])


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _couette_extent(g, g_inv_sqrt, law):
    """The gap factor of the Couette shear 2.83 eta du l sqrt(R) (this): g^-1/2 less its
    value at the cut-off, or g^-1/2 times the starved shear factor."""
    inv_oil = law[LAW_INV_OIL_LAYER]
    if inv_oil > 0.0:
        return g_inv_sqrt * starved_shear_factor(g * inv_oil)
    return g_inv_sqrt - law[LAW_INV_SQRT_CUTOFF]


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _rolling_extent(g, g_inv_sqrt, law):
    """The gap factor of the rigid-isoviscous rolling force c_R eta Sum u l sqrt(R) (this):
    g^-1/2 less its value at the cut-off, or g^-1/2 times the starved rolling factor
    (docs/MODEL.md sections 8.3.4 and 8.3.6)."""
    inv_oil = law[LAW_INV_OIL_LAYER]
    if inv_oil > 0.0:
        return g_inv_sqrt * starved_rolling_factor(g * inv_oil)
    return g_inv_sqrt - law[LAW_INV_SQRT_CUTOFF]


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _film_forces_of(gap_rate, du, sum_signed, load, squeeze, shear, rolling, law):
    """:func:`_film_forces` from the gap factors of the squeeze film, the Couette shear
    and the rolling force (law-independent for one gap, film extent and cut-off)."""
    normal = load + _limited_squeeze(squeeze, gap_rate, load, law)
    if normal < 0.0:
        normal = 0.0
    power = -(normal - load) * gap_rate
    tangential = -(law[LAW_SHEAR_COEFFICIENT] * shear * du)
    power += -tangential * du
    return normal, tangential, power, law[LAW_ROLLING_HD] * rolling * sum_signed


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _film_forces(gap, inv_gap, gap_rate, du, sum_signed, load, law):
    """Normal force, tangential force, power and rolling force of the film regime beyond
    the film-side blend and the boundary gap (no boundary friction, no EHL rolling
    force): Martin's load at the gap, the squeeze film limited to it, Couette shear and
    the rigid-isoviscous rolling force. The one implementation of that case, used by both
    entry points. ``inv_gap`` is 1/gap as the caller computed it."""
    g_inv_sqrt = 1.0 / math.sqrt(gap)
    return _film_forces_of(gap_rate, du, sum_signed, load,
                           _squeeze_extent(gap, g_inv_sqrt * inv_gap, law),
                           _couette_extent(gap, g_inv_sqrt, law),
                           _rolling_extent(gap, g_inv_sqrt, law), law)


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _effective_entrainment(u_roller, u_counter, law):
    """Sum u_eff = sqrt(Sum u^2 + u0^2), the entrainment sum floored smoothly at u0."""
    sum_u = abs(u_roller + u_counter)
    u0 = law[LAW_ENTRAINMENT_FLOOR]
    return math.sqrt(sum_u * sum_u + u0 * u0)


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _within_film_bounds(gap, sum_eff, memo, at):
    """Whether the memo's film short cut may apply: the gap clears its film bound and
    Sum u_eff stays within its speed bound (the load bound is checked after the load)."""
    return gap >= memo[at + MEMO_FILM_BOUND] and sum_eff <= memo[at + MEMO_SPEED_BOUND]


@njit(cache=True, fastmath=_FASTMATH, error_model="numpy", inline="always")
def line_contact_memo(gap, gap_rate, u_roller, u_counter, law, memo, at):
    """:func:`line_contact` with a memo: it skips the film evaluation where it cannot
    matter, and starts the contact-regime solve from the contact's last solution.

    In the film regime beyond the film-side blend (h >= h_f (1 + blend_width), or h >= h_f
    without a blend) and beyond the boundary gap 3 sigma of the limiting-shear model, the
    forces do not depend on the film thickness h_f: it only decides the regime. After an
    exact evaluation the memo ``memo[at:at + MEMO_SIZE]`` keeps an upper bound of
    that end of the blend valid while Sum u_eff stays below 1.1 times, and the Martin
    load above 1/1.1 times, their values then (h_f = c Sum u^m Q^-n grows at most by
    1.1^(m + n)); a later call inside those bounds whose gap clears the film bound
    takes the film-regime forces directly, without the two logarithms and the
    exponential of the film: bit-identical to :func:`line_contact`. Any other call
    evaluates exactly and renews the memo; in the contact regime its solve starts at
    the memo's ln Q (between integrator stages usually one Halley step from the root)
    and ends at the same tolerance, so the results agree with :func:`line_contact` to
    that tolerance (~1e-12 relative). Below the memo's contact-certain gap
    (:func:`contact_certain_gap`, valid while Sum u_eff stays within 1.1 times of its
    value then) the contact regime is known and the film-regime test at the gap (the
    Martin load and its film) is skipped; the results are those of the full
    evaluation. ``memo`` must be zero or written by earlier calls with the same ``law``.

    Returns (normal, tangential, power, regime) as :func:`line_contact`, and the film's
    rolling force F_R (N, signed with Sum u = u_roller + u_counter; section 8.3.4).
    """
    h_c = law[LAW_FILM_CUTOFF]
    if not gap < h_c:
        return 0.0, 0.0, 0.0, REGIME_OUT_OF_RANGE, 0.0
    sum_eff = _effective_entrainment(u_roller, u_counter, law)
    if _within_film_bounds(gap, sum_eff, memo, at):
        a_hd = law[LAW_HYDRO_COEFFICIENT] * sum_eff
        inv_gap = 1.0 / gap
        load = _martin_load(gap, inv_gap, a_hd, law)
        if load >= memo[at + MEMO_LOAD_BOUND]:
            normal, tangential, power, rolling = _film_forces(
                gap, inv_gap, gap_rate, u_roller - u_counter, u_roller + u_counter, load, law)
            return normal, tangential, power, REGIME_FILM, rolling
    known_contact = (gap < memo[at + MEMO_CONTACT_GAP] and memo[at + MEMO_HAS_LOAD] == 1.0
                     and memo[at + MEMO_CONTACT_SPEED_LOW] <= sum_eff
                     and sum_eff <= memo[at + MEMO_CONTACT_SPEED_HIGH])
    return _line_contact_renew(gap, gap_rate, u_roller, u_counter, law, memo, at, sum_eff,
                               known_contact)


@njit(cache=True, fastmath=_FASTMATH, error_model="numpy", inline="always")
def line_contact_memo_pair(gap, gap_rate, u_roller, u_counter, law_a, law_b, memo, at_a,
                           at_b):
    """:func:`line_contact_memo` of two laws at one gap and one pair of surface speeds
    (a pocket wall's flat and its edge round where their laws are blended), each with
    its own memo: ``(results of law_a, results of law_b)``, bit-identical to two calls.

    Where both memos admit the film regime's short cut and both laws have the same
    starved film extent (supply layer and entrainment floor), the starved factors of
    the gap, which do not depend on the law, are evaluated once for both.
    """
    inv_oil = law_a[LAW_INV_OIL_LAYER]
    if (inv_oil > 0.0 and law_b[LAW_INV_OIL_LAYER] == inv_oil
            and law_b[LAW_ENTRAINMENT_FLOOR] == law_a[LAW_ENTRAINMENT_FLOOR]
            and gap < law_a[LAW_FILM_CUTOFF] and gap < law_b[LAW_FILM_CUTOFF]):
        sum_eff = _effective_entrainment(u_roller, u_counter, law_a)
        if (_within_film_bounds(gap, sum_eff, memo, at_a)
                and _within_film_bounds(gap, sum_eff, memo, at_b)):
            inv_gap = 1.0 / gap
            rho = gap * inv_oil
            load_factor = starved_load_factor(rho)
            load_a = law_a[LAW_HYDRO_COEFFICIENT] * sum_eff * inv_gap * load_factor
            load_b = law_b[LAW_HYDRO_COEFFICIENT] * sum_eff * inv_gap * load_factor
            if load_a >= memo[at_a + MEMO_LOAD_BOUND] and load_b >= memo[at_b + MEMO_LOAD_BOUND]:
                g_inv_sqrt = 1.0 / math.sqrt(gap)
                squeeze = g_inv_sqrt * inv_gap * starved_squeeze_factor(rho)
                shear = g_inv_sqrt * starved_shear_factor(rho)
                rolling = g_inv_sqrt * starved_rolling_factor(rho)
                du = u_roller - u_counter
                sum_signed = u_roller + u_counter
                fa, ta, pa, ra = _film_forces_of(gap_rate, du, sum_signed, load_a, squeeze,
                                                 shear, rolling, law_a)
                fb, tb, pb, rb = _film_forces_of(gap_rate, du, sum_signed, load_b, squeeze,
                                                 shear, rolling, law_b)
                return (fa, ta, pa, REGIME_FILM, ra), (fb, tb, pb, REGIME_FILM, rb)
    return (line_contact_memo(gap, gap_rate, u_roller, u_counter, law_a, memo, at_a),
            line_contact_memo(gap, gap_rate, u_roller, u_counter, law_b, memo, at_b))


@njit(cache=True, fastmath=_FASTMATH, error_model="numpy")
def _line_contact_renew(gap, gap_rate, u_roller, u_counter, law, memo, at, sum_eff,
                        known_contact):
    """The exact evaluation of :func:`line_contact_memo` (not inlined into it, so that
    the fast path inlines into the kernel at little compile cost), and the memo's
    renewal. ``known_contact``: the memo's contact-certain gap holds, so the film-regime
    test (the Martin load at the gap and its film) is skipped (it would find contact)."""
    guess = memo[at + MEMO_LOG_LOAD] if memo[at + MEMO_HAS_LOAD] == 1.0 else math.nan
    (normal, tangential, power, regime, _, _, _, _, rolling, raw, load,
     x_root) = _line_contact_full(gap, gap_rate, u_roller, u_counter, law, guess,
                                  known_contact)
    if regime == REGIME_CONTACT:
        memo[at + MEMO_LOG_LOAD] = x_root
        memo[at + MEMO_HAS_LOAD] = 1.0
    if raw > 0.0:  # the Martin load and its raw film were evaluated: a new reference
        bound = max(raw * law[LAW_MEMO_FILM_GROWTH], law[LAW_FILM_FLOOR])
        memo[at + MEMO_FILM_BOUND] = max(bound * law[LAW_PURE_FILM_FACTOR] * (1.0 + 1e-12),
                                         law[LAW_BOUNDARY_GAP])
        memo[at + MEMO_SPEED_BOUND] = sum_eff * MEMO_MARGIN
        memo[at + MEMO_LOAD_BOUND] = load / MEMO_MARGIN
    if not (memo[at + MEMO_CONTACT_SPEED_LOW] <= sum_eff <= memo[at + MEMO_CONTACT_SPEED_HIGH]):
        memo[at + MEMO_CONTACT_GAP] = contact_certain_gap(sum_eff, law)
        memo[at + MEMO_CONTACT_SPEED_LOW] = sum_eff / MEMO_MARGIN
        memo[at + MEMO_CONTACT_SPEED_HIGH] = sum_eff * MEMO_MARGIN
    return normal, tangential, power, regime, rolling


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def contact_certain_gap(sum_eff, law):
    """A gap G below which the contact regime is certain for every Sum u_eff within
    [1/1.1, 1.1] times ``sum_eff`` (docs/MODEL.md section 8.3, the memo).

    The regime test is h < h_f(Q_M(h)). The Martin load is at most A/h (the cut-off and
    the starved factor only lower it) and h_f falls with the load, so h_f(Q_M(h)) >=
    h_f(A/h) >= kappa B h^n, with B = e^(ln c) A^-n the raw film at A/h over h^n and
    kappa <= 1 the cap factor at the largest boundary film h_b = B^(1/(1-n)) of the speed
    range (the cap factor falls with the film). So h < G = (B_min kappa)^(1/(1-n)) is
    in contact; B ~ Sum u^(m - n) is smallest at one end of the range.
    """
    n = law[LAW_FILM_LOAD_EXPONENT]
    m = law[LAW_FILM_SPEED_EXPONENT]
    log_b = law[LAW_LOG_FILM] - n * law[LAW_LOG_HYDRO] + (m - n) * math.log(sum_eff)
    spread = abs(m - n) * math.log(MEMO_MARGIN)
    inv = law[LAW_BOUNDARY_EXPONENT]
    log_hb_max = (log_b + spread) * inv
    k = law[LAW_FILM_CAP_EXPONENT]
    log_x = log_hb_max + math.log(law[LAW_INV_FILM_CAP])
    log_kappa = -math.log(1.0 + math.exp(k * log_x)) / k
    return _CONTACT_GAP_MARGIN * math.exp((log_b - spread + log_kappa) * inv)


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def line_contact_state(gap, gap_rate, u_roller, u_counter, law):
    """The line-contact law with its internal state, for diagnostics and tests.

    Parameters as :func:`line_contact`.

    Returns
    -------
    tuple
        (normal_force N, tangential_force N, dissipated_power W, regime int,
        film_thickness h_f m, penetration delta m, quasi_static_load Q N,
        film_side_blend phi -, rolling_force F_R N).
    """
    (normal, tangential, power, regime, film, delta, q_static, phi, rolling, _, _,
     _) = _line_contact_full(gap, gap_rate, u_roller, u_counter, law, math.nan, False)
    return normal, tangential, power, regime, film, delta, q_static, phi, rolling


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _contact_regime(gap, gap_rate, law, x_guess, x_start, raw, log_c, log_sum, a_hd):
    """The contact regime h < h_f(Q): the load Q = K (h_f - h)^(10/9) + A (1/h_f - 1/h_c)
    solved from ``x_guess`` (if finite), else from the Martin load's ``x_start`` and
    ``raw``, else (gap below the film floor) from the boundary film; and the rate of the
    solid's deflection. Returns (h_f, delta, Q_el, Q, delta_dot, ln Q)."""
    n = law[LAW_FILM_LOAD_EXPONENT]
    inv_cap = law[LAW_INV_FILM_CAP]
    floor = law[LAW_FILM_FLOOR]
    inv_hc = law[LAW_INV_CUTOFF]
    stiffness = law[LAW_STIFFNESS]
    start_raw = raw
    if math.isfinite(x_guess):
        x_start = x_guess
        start_raw = math.exp(log_c - n * x_start)
    elif not gap >= floor:
        # start: the boundary film h_b = c (A/h_b)^-n (Martin alone, no cut-off) plus
        # Palmgren at the penetration h_b - h, Q0 = A/h_b + K (h_b - h)^(10/9)
        log_a = law[LAW_LOG_HYDRO] + log_sum
        h_b = math.exp((log_c - n * log_a) * law[LAW_BOUNDARY_EXPONENT])
        # (within the film's range [floor, cap], so that h_b - h > 0)
        h_b = min(max(h_b, floor), law[LAW_FILM_CAP])
        q0 = a_hd / h_b + stiffness * math.exp((10.0 / 9.0) * math.log(h_b - gap))
        x_start = math.log(q0)
        start_raw = math.exp(log_c - n * x_start)
    inv_oil = law[LAW_INV_OIL_LAYER]
    film, dlf, delta, t, x_root, m0, m1 = _contact_load(
        gap, stiffness, a_hd, inv_hc, log_c, n, inv_cap, floor, x_start, start_raw,
        law[LAW_FILM_CAP_EXPONENT], inv_oil)
    q_el = stiffness * delta * t
    k1 = (10.0 / 9.0) * stiffness * t
    inv_f = 1.0 / film
    # dh_f/dQ = (d ln h_f/d ln Q) h_f / Q
    # dQ/dh by implicit differentiation; delta_dot = (h_f' dQ/dh - 1) h_dot
    if inv_oil > 0.0:  # (m0, m1: the Martin load and its slope at h_f, from the solve)
        q_static = q_el + m0
        dfilm = dlf * film / q_static
        slope = (k1 + m1) * dfilm - 1.0
    else:
        q_static = q_el + a_hd * (inv_f - inv_hc)
        dfilm = dlf * film / q_static
        slope = k1 * dfilm - a_hd * dfilm * inv_f * inv_f - 1.0
    dq_dh = k1 / slope
    delta_rate = -(1.0 - dfilm * dq_dh) * gap_rate
    return film, delta, q_el, q_static, delta_rate, x_root


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _film_side_blend(gap, film, contact, law):
    """Weight phi of the contact side: 1 at and below h_f (the contact regime), a C2
    smootherstep down to 0 at h_f (1 + w) on the film side (w = blend_width); 0 in the
    whole film regime when w = 0, and when nothing is blended (limiting-shear friction,
    which needs no blend, without a rolling force)."""
    if contact:
        return 1.0
    if (law[LAW_FRICTION_KIND] == FRICTION_LIMITING_SHEAR
            and law[LAW_ROLLING_KIND] == ROLLING_NONE):
        return 0.0
    width = law[LAW_BLEND_WIDTH] * film
    if width > 0.0:
        xb = (gap - film) / width
        if xb <= 0.0:
            return 1.0
        if xb >= 1.0:
            return 0.0
        return 1.0 - xb * xb * xb * (10.0 + xb * (-15.0 + 6.0 * xb))
    return 0.0


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _hertz_strip_traction(du, film, q_el, law):
    """Traction of the Hertz strip, 2 b l tau(p_m, du/h_f): the limited Eyring stress
    at the strip's mean pressure p_m = Q_el/(2 b l), b from the elastic load Q_el."""
    if q_el <= 0.0 or du == 0.0:
        return 0.0
    area = law[LAW_HERTZ_WIDTH] * math.sqrt(q_el)
    tau = limiting_shear_stress(du / film, law[LAW_VISCOSITY], law[LAW_PRESSURE_VISCOSITY],
                                q_el / area, law[LAW_EYRING_STRESS], law[LAW_LIMITING_SHEAR])
    return area * tau


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _tangential_force(phi, du, normal, g_inv_sqrt, film_gap, q_el, law):
    """The friction force on the roller (docs/MODEL.md section 8.3.3).

    Limiting shear (the default): -((1 - s)(Couette at the film gap g + Hertz strip)
    + s mu_b F sign_s(du)), s the asperity share at g/sigma. Traction curve or Coulomb:
    -(phi mu(du) F sign_s(du) + (1 - phi) Couette at g)."""
    kind = law[LAW_FRICTION_KIND]
    t_film = law[LAW_SHEAR_COEFFICIENT] * _couette_extent(film_gap, g_inv_sqrt, law) * du
    if kind == FRICTION_LIMITING_SHEAR:
        t_fluid = t_film + _hertz_strip_traction(du, film_gap, q_el, law)
        share = asperity_share(film_gap * law[LAW_INV_ROUGHNESS])
        if share > 0.0:
            t_boundary = (law[LAW_BOUNDARY_FRICTION] * normal
                          * smooth_sign(du, law[LAW_SLIP_SMOOTHING]))
            return -(share * t_boundary + (1.0 - share) * t_fluid)
        return -t_fluid
    if phi > 0.0:
        if kind == FRICTION_TRACTION:
            mu = traction_coefficient(abs(du), law[LAW_TRACTION_A], law[LAW_TRACTION_B],
                                      law[LAW_TRACTION_C], law[LAW_TRACTION_D])
        else:
            mu = law[LAW_FRICTION_COEFFICIENT]
        t_contact = mu * normal * smooth_sign(du, law[LAW_SLIP_SMOOTHING])
    else:
        t_contact = 0.0
    return -(phi * t_contact + (1.0 - phi) * t_film)


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _rolling_force(phi, sum_signed, sum_eff, film_gap, g_inv_sqrt, log_sum, log_load, law):
    """The film's rolling force F_R, signed with Sum u (docs/MODEL.md section 8.3.4):
    phi F_R,EHL(Q) + (1 - phi) F_R,rigid(g), the EHL rolling force of Goksem & Hargreaves
    at the quasi-static load (ln Q = ``log_load``) on the contact side, Martin's rigid-
    isoviscous c_R eta Sum u l sqrt(R) (g^-1/2 - h_c^-1/2) on the film side."""
    if law[LAW_ROLLING_KIND] == ROLLING_NONE:
        return 0.0
    f = 0.0
    if phi < 1.0:
        f = ((1.0 - phi) * law[LAW_ROLLING_HD] * _rolling_extent(film_gap, g_inv_sqrt, law)
             * sum_signed)
    if phi > 0.0:
        f += phi * (math.exp(law[LAW_LOG_ROLLING_EHL] + EHL_ROLLING_U_EXPONENT * log_sum
                             + EHL_ROLLING_W_EXPONENT * log_load) * (sum_signed / sum_eff))
    return f


@njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _line_contact_full(gap, gap_rate, u_roller, u_counter, law, x_guess, known_contact):
    """The law (see the module docstring): the outputs of :func:`line_contact_state`,
    then the raw film h_raw of the Martin load at the gap and that load (both 0 when the
    gap is below the film floor and they are not evaluated), and ln Q of the contact
    regime's solution (NaN in the other regimes). A finite ``x_guess`` starts the
    contact-regime solve at ln Q = x_guess (e.g. the last solution of the contact);
    ``known_contact`` (with a finite ``x_guess`` only) skips the film-regime test."""
    h_c = law[LAW_FILM_CUTOFF]
    if not gap < h_c:  # beyond the cut-off (or NaN): nothing
        return (0.0, 0.0, 0.0, REGIME_OUT_OF_RANGE, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                math.nan)
    n = law[LAW_FILM_LOAD_EXPONENT]
    inv_cap = law[LAW_INV_FILM_CAP]
    floor = law[LAW_FILM_FLOOR]
    inv_hc = law[LAW_INV_CUTOFF]
    sum_eff = _effective_entrainment(u_roller, u_counter, law)
    du = u_roller - u_counter
    sum_signed = u_roller + u_counter
    log_sum = math.log(sum_eff)
    a_hd = law[LAW_HYDRO_COEFFICIENT] * sum_eff
    # ln h_raw(Q) = ln(c0 u_bar^m) - n ln Q
    log_c = law[LAW_LOG_FILM] + law[LAW_FILM_SPEED_EXPONENT] * log_sum

    # film regime: Martin's force at the actual gap, if the film it carries is thinner
    contact = True
    film = 0.0
    load = 0.0
    x_start = 0.0
    raw = 0.0
    inv_gap = 0.0
    if gap >= floor and not known_contact:  # (h_f >= floor: a smaller gap is in contact)
        inv_gap = 1.0 / gap
        load = _martin_load(gap, inv_gap, a_hd, law)
        if not load > 0.0:  # starved, at the meniscus to rounding: nothing
            return (0.0, 0.0, 0.0, REGIME_OUT_OF_RANGE, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                    math.nan)
        x_start = math.log(load)
        raw = math.exp(log_c - n * x_start)
        film, _, _, _ = _capped_film(raw, inv_cap, n, floor, law[LAW_FILM_CAP_EXPONENT])
        if gap >= film:
            contact = False
    x_root = math.nan
    if not contact:
        # beyond the film-side blend and the boundary gap: the common film-regime case,
        # shared with line_contact_memo
        if gap >= film * law[LAW_PURE_FILM_FACTOR] and gap >= law[LAW_BOUNDARY_GAP]:
            normal, tangential, power, rolling = _film_forces(gap, inv_gap, gap_rate, du,
                                                              sum_signed, load, law)
            return (normal, tangential, power, REGIME_FILM, film, 0.0, load, 0.0, rolling,
                    raw, load, math.nan)
        q_el = 0.0
        q_static = load
        delta_rate = 0.0
        film_gap = gap
        delta = 0.0
        g_inv_sqrt = 1.0 / math.sqrt(gap)
    else:
        film, delta, q_el, q_static, delta_rate, x_root = _contact_regime(
            gap, gap_rate, law, x_guess, x_start, raw, log_c, log_sum, a_hd)
        film_gap = film
        g_inv_sqrt = 1.0 / math.sqrt(film)

    # damping: Hunt-Crossley on the solid's deflection, squeeze film on the film gap
    f_hc = q_el * law[LAW_HUNT_CROSSLEY] * delta_rate
    normal = q_static + f_hc + _squeeze_force(film_gap, g_inv_sqrt / film_gap, gap_rate,
                                              q_static, law)
    if normal < 0.0:
        normal = 0.0
    power = -(normal - q_static) * gap_rate

    # friction and rolling force: contact side, film side, the film-side blend phi
    phi = _film_side_blend(gap, film, contact, law)
    tangential = _tangential_force(phi, du, normal, g_inv_sqrt, film_gap, q_el, law)
    power += -tangential * du
    log_load = x_root if contact else x_start
    rolling = _rolling_force(phi, sum_signed, sum_eff, film_gap, g_inv_sqrt, log_sum,
                             log_load, law)
    regime = REGIME_CONTACT if contact else REGIME_FILM
    return (normal, tangential, power, regime, film, delta, q_static, phi, rolling, raw, load,
            x_root)


@njit(cache=True)
def line_contact(gap, gap_rate, u_roller, u_counter, law):
    """Lubricated line-contact law: normal and tangential force, dissipated power, regime.

    Pure function (no state between calls), callable from other numba code.

    Parameters
    ----------
    gap : float
        Geometric gap h between the undeformed surfaces (m), positive = open.
    gap_rate : float
        dh/dt (m/s).
    u_roller : float
        Surface speed of the roller along the contact tangent, relative to the
        conjunction (m/s).
    u_counter : float
        Surface speed of the counter-surface (raceway, pocket wall) along the same
        tangent, relative to the conjunction (m/s); 0 for a pocket wall.
    law : numpy.ndarray
        Parameters from :func:`line_contact_parameters`.

    Returns
    -------
    normal_force : float
        F >= 0 (N), pushing the two bodies apart.
    tangential_force : float
        Force on the roller along the tangent (N), opposing du = u_r - u_w; the
        counter-surface receives its negative.
    dissipated_power : float
        -T du plus the power of the normal damping terms (W), >= 0.
    regime : int
        0 beyond the cut-off, 1 film (h >= h_f), 2 contact (h < h_f).
    """
    normal, tangential, power, regime, _, _, _, _, _ = line_contact_state(
        gap, gap_rate, u_roller, u_counter, law)
    return normal, tangential, power, regime


__all__ = sorted(
    [name for name in list(globals()) if name.startswith(("LAW_", "MEMO_", "REGIME_"))]
    + ["FILM_EXTENT_CUTOFF", "FILM_EXTENT_STARVED", "FILM_EXTENTS",
       "FILM_PAN_HAMROCK", "FILM_DOWSON_HIGGINSON", "FRICTION_COULOMB", "FRICTION_TRACTION",
       "FRICTION_LIMITING_SHEAR", "ROLLING_NONE", "ROLLING_FILM", "ROLLING_EHL",
       "MARTIN_COEFFICIENT", "SQUEEZE_COEFFICIENT", "DEFAULT_ENTRAINMENT_SPEED_FLOOR",
       "DEFAULT_FILM_THICKNESS_FLOOR", "line_contact", "line_contact_memo",
       "line_contact_memo_pair",
       "line_contact_parameters", "line_contact_state"])
