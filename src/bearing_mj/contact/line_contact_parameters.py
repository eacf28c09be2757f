"""The parameter array of the line-contact law: its indices and its construction.

One array per contact (equivalent radius, friction model, film cut-off, and the
derived coefficients the law needs at every call), built once by
:func:`line_contact_parameters`; the law itself is :mod:`.line_contact`.
"""

from __future__ import annotations

import math

import numpy as np

from .film import film_constants, formula_code
from .traction import (COUETTE_COEFFICIENT, EHL_ROLLING_COEFFICIENT, EHL_ROLLING_G_EXPONENT,
                       EHL_ROLLING_U_EXPONENT, EHL_ROLLING_W_EXPONENT, FRICTION_COULOMB,
                       FRICTION_LIMITING_SHEAR, FRICTION_TRACTION, FULL_FILM_PARAMETER,
                       ROLLING_COEFFICIENT)

# ---- indices of the parameter array --------------------------------------------------
LAW_RADIUS = 0                 #: equivalent radius R (m)
LAW_LENGTH = 1                 #: contact length l (m)
LAW_VISCOSITY = 2              #: dynamic viscosity eta (Pa s)
LAW_PRESSURE_VISCOSITY = 3     #: Barus coefficient a (1/Pa)
LAW_E_REDUCED = 4              #: reduced modulus E' (Pa)
LAW_STIFFNESS = 5              #: Palmgren K (N/m^(10/9))
LAW_FRICTION_KIND = 6          #: FRICTION_COULOMB, _TRACTION or _LIMITING_SHEAR (as float)
LAW_FRICTION_COEFFICIENT = 7   #: Coulomb mu (-)
LAW_TRACTION_A = 8             #: traction A (-)
LAW_TRACTION_B = 9             #: traction B (s/m)
LAW_TRACTION_C = 10            #: traction C (s/m)
LAW_TRACTION_D = 11            #: traction D (-)
LAW_FILM_CUTOFF = 12           #: cut-off gap h_c (m)
LAW_BLEND_WIDTH = 13           #: film-side blend width, in film thicknesses (-)
LAW_HUNT_CROSSLEY = 14         #: Hunt-Crossley alpha_h (s/m)
LAW_SLIP_SMOOTHING = 15        #: sign(du) smoothing speed (m/s)
LAW_FILM_FORMULA = 16          #: FILM_PAN_HAMROCK or FILM_DOWSON_HIGGINSON (as float)
LAW_ENTRAINMENT_FLOOR = 17     #: smooth floor on Sum u (m/s)
LAW_FILM_FLOOR = 18            #: floor on the film thickness (m)
LAW_FILM_COEFFICIENT = 19      #: c0 of h_f = c0 u_bar^m Q^-n (derived)
LAW_FILM_LOAD_EXPONENT = 20    #: n (derived)
LAW_FILM_SPEED_EXPONENT = 21   #: m (derived)
LAW_HYDRO_COEFFICIENT = 22     #: 2.44 eta R l (derived, N s)
LAW_SQUEEZE_COEFFICIENT = 23   #: C eta l R^1.5, C = 3 pi sqrt 2 (derived, N s m^0.5)
LAW_SHEAR_COEFFICIENT = 24     #: 2.83 eta l R^0.5 (derived, N s m^-0.5)
LAW_FILM_CAP = 25              #: h_c / 2, the soft upper bound of h_f (derived, m)
LAW_INV_CUTOFF = 26            #: 1/h_c (derived, 1/m)
LAW_INV_SQRT_CUTOFF = 27       #: h_c^-1/2 (derived, m^-1/2)
LAW_INV_CUTOFF_POW15 = 28      #: h_c^-3/2 (derived, m^-3/2)
LAW_LOG_HYDRO = 29             #: ln(2.44 eta R l) (derived)
LAW_LOG_FILM = 30              #: ln(c0 / 2^m), so ln h_raw = this + m ln Sum u - n ln Q (derived)
LAW_INV_FILM_CAP = 31          #: 2/h_c (derived, 1/m)
LAW_BOUNDARY_EXPONENT = 32     #: 1/(1 - n) (derived)
LAW_EYRING_STRESS = 33         #: Eyring stress tau0 (Pa)
LAW_LIMITING_SHEAR = 34        #: limiting shear coefficient Lambda, tau_L = Lambda p (-)
LAW_ROUGHNESS = 35             #: composite roughness sigma (m)
LAW_BOUNDARY_FRICTION = 36     #: boundary friction mu_b of the limiting-shear model (-)
LAW_ROLLING_KIND = 37          #: ROLLING_NONE, ROLLING_FILM or ROLLING_EHL (as float)
LAW_HERTZ_WIDTH = 38           #: 2 l sqrt(8 R/(pi l E')): the strip area 2 b l = this sqrt(Q) (derived)
LAW_INV_ROUGHNESS = 39         #: 1/sigma (derived, 1/m)
LAW_BOUNDARY_GAP = 40          #: 3 sigma for the limiting-shear model, else 0 (derived, m)
LAW_PURE_FILM_FACTOR = 41      #: film-side blend end over h_f: 1 + w, or 1 without a blend (derived)
LAW_ROLLING_HD = 42            #: c_R eta l sqrt(R), or 0 without its rigid part (derived)
LAW_LOG_ROLLING_EHL = 43       #: ln of F_R,EHL / (Sum u^0.66 Q^0.47) (derived)
LAW_FILM_EXTENT = 44           #: FILM_EXTENT_CUTOFF or FILM_EXTENT_STARVED (as float)
LAW_INV_OIL_LAYER = 45         #: 1/h_oil of the inlet supply layer (1/m); 0 with the cut-off
LAW_FILM_CAP_EXPONENT = 46     #: exponent k of the film cap h_raw (1 + (h_raw/cap)^k)^(-1/k)
LAW_MEMO_FILM_GROWTH = 47      #: MEMO_MARGIN^(m + n): how far h_f may grow inside the memo's bounds (derived)
#: Length of the parameter array.
LAW_SIZE = 48

#: Relative margin of the bounds of line_contact_memo's memo: a new reference (one exact
#: film evaluation) is taken once Sum u_eff or the Martin load leave +-10 % of the last one.
MEMO_MARGIN = 1.1


#: ``rolling_resistance`` codes of the line-contact law.
ROLLING_NONE = 0
ROLLING_FILM = 1   # rigid-isoviscous on the film side, EHL on the contact side
ROLLING_EHL = 2    # the EHL rolling force only (on the contact side and its blend)

#: How far a film reaches (``contact.film_extent``): a fixed cut-off gap h_c, or the
#: inlet meniscus of a supply layer h_oil (docs/MODEL.md section 8.3.6).
FILM_EXTENT_CUTOFF = 0
FILM_EXTENT_STARVED = 1
FILM_EXTENTS = {"cutoff": FILM_EXTENT_CUTOFF, "starved": FILM_EXTENT_STARVED}
#: Exponent of the soft cap h_f <= h_c/2 of the cut-off mode (docs/MODEL.md section 8.3.1).
CUTOFF_CAP_EXPONENT = 4.0

#: Martin's rigid-isoviscous coefficient with the entrainment sum: 4.9 u_bar = 2.44 Sum u
#: (Martin 1916; the paper's eqs. 12 and 14).
MARTIN_COEFFICIENT = 2.44
#: Rigid cylinder approaching a plane, squeeze force C eta l R^1.5 h^-1.5 (-h_dot)
#: (docs/MODEL.md section 8.3.2): Reynolds' equation gives C = 3 pi sqrt 2 = 13.3
#: (contact.squeeze_film = "reynolds"); the paper's eq. (10) with L_M = l prints
#: 3 pi / sqrt 2 = 6.66, half of it ("paper").
SQUEEZE_COEFFICIENT = 3.0 * math.pi * math.sqrt(2.0)
PAPER_SQUEEZE_COEFFICIENT = 3.0 * math.pi / math.sqrt(2.0)
SQUEEZE_FILMS = {"reynolds": SQUEEZE_COEFFICIENT, "paper": PAPER_SQUEEZE_COEFFICIENT}
#: Default smooth floor on the entrainment sum (m/s).
DEFAULT_ENTRAINMENT_SPEED_FLOOR = 1e-3
#: Default floor on the film thickness (m): 1 nm, below any surface roughness.
DEFAULT_FILM_THICKNESS_FLOOR = 1e-9
#: Defaults of the limiting-shear traction (models/paper_v_pocket.toml gives the sources):
#: Eyring stress (Pa), limiting shear coefficient (-), composite roughness (m).
DEFAULT_EYRING_STRESS = 5e6
DEFAULT_LIMITING_SHEAR = 0.075
DEFAULT_COMPOSITE_ROUGHNESS = 0.11e-6


def line_contact_parameters(radius_eq: float, length: float, viscosity: float,
                            pressure_viscosity: float, e_reduced: float,
                            stiffness_palmgren: float, friction_kind: int,
                            friction_coefficient: float, traction_a: float,
                            traction_b: float, traction_c: float, traction_d: float,
                            film_cutoff: float, blend_width: float,
                            hunt_crossley_damping: float, slip_speed_smoothing: float,
                            film_formula, *,
                            entrainment_speed_floor: float = DEFAULT_ENTRAINMENT_SPEED_FLOOR,
                            film_thickness_floor: float = DEFAULT_FILM_THICKNESS_FLOOR,
                            eyring_stress: float = DEFAULT_EYRING_STRESS,
                            limiting_shear_coefficient: float = DEFAULT_LIMITING_SHEAR,
                            composite_roughness: float = DEFAULT_COMPOSITE_ROUGHNESS,
                            boundary_friction_coefficient: float | None = None,
                            rolling_resistance: int = ROLLING_NONE,
                            film_extent: str | int = FILM_EXTENT_CUTOFF,
                            inlet_oil_layer: float = math.nan,
                            starvation_exponent: float = math.nan,
                            squeeze_coefficient: float = SQUEEZE_COEFFICIENT,
                            ) -> np.ndarray:
    """Parameter array of one line contact for :func:`.line_contact.line_contact`.

    Parameters
    ----------
    radius_eq : float
        Equivalent radius R (m): inner race 1/R = 1/r + 1/R_i, outer race
        1/R = 1/r - 1/R_o, flat pocket wall R = r.
    length : float
        Contact length l (m).
    viscosity : float
        Current (temperature-corrected) dynamic viscosity eta (Pa s).
    pressure_viscosity : float
        Barus coefficient a (1/Pa).
    e_reduced : float
        Reduced modulus E' of the pair (Pa).
    stiffness_palmgren : float
        K of Q = K delta^(10/9) (N/m^(10/9)), e.g. from
        :func:`bearing_mj.contact.palmgren_stiffness` (already scaled by E'/E'_steel).
    friction_kind : int
        FRICTION_COULOMB (0), FRICTION_TRACTION (1, the A-D curve) or
        FRICTION_LIMITING_SHEAR (2, docs/MODEL.md section 8.3.3).
    friction_coefficient : float
        Coulomb mu (-), used with FRICTION_COULOMB; the boundary friction of
        FRICTION_LIMITING_SHEAR unless ``boundary_friction_coefficient`` is given.
    traction_a, traction_d : float
        A, D of mu = (A + B u_s) exp(-C u_s) + D (-), used with FRICTION_TRACTION.
    traction_b, traction_c : float
        B, C (s/m).
    film_cutoff : float
        h_c (m): gaps at and beyond it give zero force; > 0. Used with the cut-off
        extent only.
    blend_width : float
        Width w of the film-side blend h_f <= h <= h_f (1 + w), in film thicknesses (-),
        of the contact-side friction (models 0, 1) and of the EHL rolling force; 0 = switch.
    hunt_crossley_damping : float
        alpha_h (s/m), >= 0.
    slip_speed_smoothing : float
        Speed over which sign(du) is smoothed (m/s), >= 0.
    film_formula : int or str
        FILM_PAN_HAMROCK (0, "pan-hamrock") or FILM_DOWSON_HIGGINSON (1).
    entrainment_speed_floor : float, optional
        u_0 of the smooth floor Sum u_eff = sqrt(Sum u^2 + u_0^2) (m/s), > 0.
    film_thickness_floor : float, optional
        Lower bound of the film thickness h_f (m), > 0.
    eyring_stress, limiting_shear_coefficient : float, optional
        tau0 (Pa) and Lambda (-) of FRICTION_LIMITING_SHEAR, > 0.
    composite_roughness : float, optional
        sigma = sqrt(Rq1^2 + Rq2^2) (m), > 0, of FRICTION_LIMITING_SHEAR.
    boundary_friction_coefficient : float, optional
        mu_b of FRICTION_LIMITING_SHEAR (-), >= 0; default ``friction_coefficient``.
    rolling_resistance : int, optional
        ROLLING_NONE (0), ROLLING_FILM (1: rigid-isoviscous and EHL) or ROLLING_EHL (2: EHL
        only): the film's rolling force (docs/MODEL.md section 8.3.4).
    film_extent : {"cutoff", "starved"} or int, optional
        How far a film reaches (docs/MODEL.md section 8.3.6): to the fixed ``film_cutoff``
        (default here; the flooded law with its cut-off values subtracted), or to the
        inlet meniscus of the supply layer ``inlet_oil_layer`` (the starved law).
    inlet_oil_layer : float, optional
        h_oil (m), the supply layer of both surfaces together; starved extent only:
        gaps at and beyond it carry nothing, and it caps the EHL film.
    starvation_exponent : float, optional
        gamma of the starved EHL film h_f = h_raw (1 + (h_raw/h_oil)^gamma)^(-1/gamma)
        (Chevalier et al. 1998); starved extent only, 0 < gamma < 1/(2 n).
    squeeze_coefficient : float, optional
        C of the squeeze force C eta l R^1.5 g^-1.5 (-h_dot): 3 pi sqrt 2 from Reynolds'
        equation (default), 3 pi / sqrt 2 as the paper prints it.

    Returns
    -------
    numpy.ndarray
        float64 array of length LAW_SIZE.
    """
    formula = formula_code(film_formula)
    kind = int(friction_kind)
    if kind not in (FRICTION_COULOMB, FRICTION_TRACTION, FRICTION_LIMITING_SHEAR):
        raise ValueError(f"friction_kind = {friction_kind!r}: must be 0 (Coulomb), "
                         "1 (traction curve) or 2 (limiting shear)")
    rolling = int(rolling_resistance)
    if rolling not in (ROLLING_NONE, ROLLING_FILM, ROLLING_EHL):
        raise ValueError(f"rolling_resistance = {rolling_resistance!r}: must be 0 (none), "
                         "1 (film) or 2 (EHL only)")
    mu_b = (friction_coefficient if boundary_friction_coefficient is None
            else boundary_friction_coefficient)
    for name, value in (("radius_eq", radius_eq), ("length", length), ("viscosity", viscosity),
                        ("pressure_viscosity", pressure_viscosity), ("e_reduced", e_reduced),
                        ("stiffness_palmgren", stiffness_palmgren), ("film_cutoff", film_cutoff),
                        ("entrainment_speed_floor", entrainment_speed_floor),
                        ("film_thickness_floor", film_thickness_floor),
                        ("eyring_stress", eyring_stress),
                        ("limiting_shear_coefficient", limiting_shear_coefficient),
                        ("composite_roughness", composite_roughness)):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} = {value!r}: must be positive and finite")
    for name, value in (("friction_coefficient", friction_coefficient),
                        ("blend_width", blend_width),
                        ("hunt_crossley_damping", hunt_crossley_damping),
                        ("slip_speed_smoothing", slip_speed_smoothing),
                        ("traction_c", traction_c),
                        ("boundary_friction_coefficient", mu_b)):
        if not (math.isfinite(value) and value >= 0.0):
            raise ValueError(f"{name} = {value!r}: must be >= 0 and finite")
    for name, value in (("traction_a", traction_a), ("traction_b", traction_b),
                        ("traction_d", traction_d)):
        if not math.isfinite(value):
            raise ValueError(f"{name} = {value!r}: must be finite")
    k, n, m, g = film_constants(formula)
    extent = FILM_EXTENTS.get(film_extent, film_extent)
    if extent not in (FILM_EXTENT_CUTOFF, FILM_EXTENT_STARVED):
        raise ValueError(f"film_extent = {film_extent!r}: must be one of "
                         f"{', '.join(FILM_EXTENTS)}")
    if extent == FILM_EXTENT_STARVED:
        if not (math.isfinite(inlet_oil_layer) and inlet_oil_layer > 10.0 * film_thickness_floor):
            raise ValueError(f"inlet_oil_layer = {inlet_oil_layer!r}: must be finite and above "
                             f"ten film-thickness floors ({10.0 * film_thickness_floor!r} m)")
        if not (math.isfinite(starvation_exponent)
                and 0.0 < starvation_exponent < max_starvation_exponent(n)):
            raise ValueError(f"starvation_exponent = {starvation_exponent!r}: must lie in "
                             f"(0, {max_starvation_exponent(n):.4g}) for this film formula "
                             "(above it the contact load is no longer unique near the meniscus)")
        film_cutoff = float(inlet_oil_layer)  # the meniscus gap plays the cut-off's role
    r, ln, eta, e = float(radius_eq), float(length), float(viscosity), float(e_reduced)
    law = np.empty(LAW_SIZE)
    law[LAW_RADIUS] = r
    law[LAW_LENGTH] = ln
    law[LAW_VISCOSITY] = eta
    law[LAW_PRESSURE_VISCOSITY] = pressure_viscosity
    law[LAW_E_REDUCED] = e
    law[LAW_STIFFNESS] = stiffness_palmgren
    law[LAW_FRICTION_KIND] = kind
    law[LAW_FRICTION_COEFFICIENT] = friction_coefficient
    law[LAW_TRACTION_A] = traction_a
    law[LAW_TRACTION_B] = traction_b
    law[LAW_TRACTION_C] = traction_c
    law[LAW_TRACTION_D] = traction_d
    law[LAW_FILM_CUTOFF] = film_cutoff
    law[LAW_BLEND_WIDTH] = blend_width
    law[LAW_HUNT_CROSSLEY] = hunt_crossley_damping
    law[LAW_SLIP_SMOOTHING] = slip_speed_smoothing
    law[LAW_FILM_FORMULA] = formula
    law[LAW_ENTRAINMENT_FLOOR] = entrainment_speed_floor
    law[LAW_FILM_FLOOR] = film_thickness_floor
    # h_f = R k (Q/(E' R l))^-n (eta u_bar/(E' R))^m (a E')^g = c0 u_bar^m Q^-n
    law[LAW_FILM_COEFFICIENT] = (r * k * (e * r * ln) ** n * (eta / (e * r)) ** m
                                 * (pressure_viscosity * e) ** g)
    law[LAW_FILM_LOAD_EXPONENT] = n
    law[LAW_FILM_SPEED_EXPONENT] = m
    law[LAW_HYDRO_COEFFICIENT] = MARTIN_COEFFICIENT * eta * r * ln
    law[LAW_SQUEEZE_COEFFICIENT] = squeeze_coefficient * eta * ln * r ** 1.5
    law[LAW_SHEAR_COEFFICIENT] = COUETTE_COEFFICIENT * eta * ln * math.sqrt(r)
    law[LAW_FILM_CAP] = 0.5 * film_cutoff
    law[LAW_INV_CUTOFF] = 1.0 / film_cutoff
    law[LAW_INV_SQRT_CUTOFF] = 1.0 / math.sqrt(film_cutoff)
    law[LAW_INV_CUTOFF_POW15] = (1.0 / film_cutoff) / math.sqrt(film_cutoff)
    law[LAW_FILM_EXTENT] = extent
    law[LAW_INV_OIL_LAYER] = 0.0
    law[LAW_FILM_CAP_EXPONENT] = CUTOFF_CAP_EXPONENT
    if extent == FILM_EXTENT_STARVED:
        # the starved factors replace the subtracted cut-off values; the EHL film is
        # capped at the supply layer with the starved-film exponent
        law[LAW_FILM_CAP] = film_cutoff
        law[LAW_INV_CUTOFF] = 0.0
        law[LAW_INV_SQRT_CUTOFF] = 0.0
        law[LAW_INV_CUTOFF_POW15] = 0.0
        law[LAW_INV_OIL_LAYER] = 1.0 / film_cutoff
        law[LAW_FILM_CAP_EXPONENT] = float(starvation_exponent)
    law[LAW_LOG_HYDRO] = math.log(law[LAW_HYDRO_COEFFICIENT])
    law[LAW_LOG_FILM] = math.log(law[LAW_FILM_COEFFICIENT]) - m * math.log(2.0)
    law[LAW_INV_FILM_CAP] = 1.0 / law[LAW_FILM_CAP]
    law[LAW_BOUNDARY_EXPONENT] = 1.0 / (1.0 - n)
    law[LAW_MEMO_FILM_GROWTH] = MEMO_MARGIN ** (m + n)
    law[LAW_EYRING_STRESS] = eyring_stress
    law[LAW_LIMITING_SHEAR] = limiting_shear_coefficient
    law[LAW_ROUGHNESS] = composite_roughness
    law[LAW_BOUNDARY_FRICTION] = mu_b
    law[LAW_ROLLING_KIND] = rolling
    # Hertz strip: b = sqrt(8 Q R/(pi l E')), so 2 b l = (2 l sqrt(8 R/(pi l E'))) sqrt(Q)
    law[LAW_HERTZ_WIDTH] = 2.0 * ln * math.sqrt(8.0 * r / (math.pi * ln * e))
    law[LAW_INV_ROUGHNESS] = 1.0 / composite_roughness
    limiting = kind == FRICTION_LIMITING_SHEAR
    law[LAW_BOUNDARY_GAP] = FULL_FILM_PARAMETER * composite_roughness if limiting else 0.0
    blended = (not limiting) or rolling != ROLLING_NONE
    law[LAW_PURE_FILM_FACTOR] = 1.0 + float(blend_width) if blended else 1.0
    if rolling != ROLLING_NONE:
        law[LAW_ROLLING_HD] = (ROLLING_COEFFICIENT * eta * ln * math.sqrt(r)
                               if rolling == ROLLING_FILM else 0.0)
        # F_R = 2.86 E'R l G^g (eta Sum u/(2 E'R))^u (Q/(E'R l))^w
        er = e * r
        law[LAW_LOG_ROLLING_EHL] = (math.log(EHL_ROLLING_COEFFICIENT * er * ln)
                                    + EHL_ROLLING_G_EXPONENT * math.log(pressure_viscosity * e)
                                    + EHL_ROLLING_U_EXPONENT * math.log(eta / (2.0 * er))
                                    - EHL_ROLLING_W_EXPONENT * math.log(er * ln))
    else:
        law[LAW_ROLLING_HD] = 0.0
        law[LAW_LOG_ROLLING_EHL] = 0.0  # (not used)
    return law


def max_starvation_exponent(load_exponent: float) -> float:
    """Largest starved-film exponent gamma for which the contact-regime load stays
    unique: 1/(2 n), n the film formula's load exponent (docs/MODEL.md section 8.3.6;
    near the meniscus d ln(A Phi/h_f)/d ln Q tends to 2 n gamma, which must stay < 1)."""
    return 1.0 / (2.0 * load_exponent)


__all__ = sorted(
    [name for name in list(globals()) if name.startswith(("LAW_", "FILM_EXTENT"))]
    + ["MARTIN_COEFFICIENT", "PAPER_SQUEEZE_COEFFICIENT", "SQUEEZE_COEFFICIENT",
       "SQUEEZE_FILMS", "DEFAULT_ENTRAINMENT_SPEED_FLOOR",
       "DEFAULT_FILM_THICKNESS_FLOOR", "DEFAULT_EYRING_STRESS", "DEFAULT_LIMITING_SHEAR",
       "DEFAULT_COMPOSITE_ROUGHNESS", "ROLLING_NONE", "ROLLING_FILM", "ROLLING_EHL",
       "CUTOFF_CAP_EXPONENT", "MEMO_MARGIN", "line_contact_parameters",
       "max_starvation_exponent"])
