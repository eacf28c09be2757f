"""Contact physics of the bearing: pure functions in SI units, compiled with numba.

Nothing here imports MuJoCo or the parameter classes: every law takes plain floats or
float64 arrays, so the per-step kernel can call it from compiled code.

Modules
-------
hertz                    Hertz line contact, Palmgren load-deflection, reduced modulus
film                     EHL minimum and central film thickness (Pan-Hamrock, Dowson-Higginson),
                         film stiffness
traction                 traction curve, Coulomb, limiting-shear Eyring traction, asperity share,
                         Couette shear, rolling force of the films
line_contact             the one lubricated line-contact law of every roller contact
line_contact_film        its film-regime terms: Martin load, squeeze, Couette shear, rolling
line_contact_terms       its contact side: contact-regime load, blend, friction, rolling force
line_contact_solve       the contact-regime load's safeguarded Halley solve
line_contact_memo        the law with a memo per contact (the kernel's entry points)
line_contact_layout      the law's parameter array: its fields (LAW_*) and codes
line_contact_parameters  what a law is given (LineContactSpec) and its array's builder
roller_slices            a roller's race contact in slices along its length (spatial model)
starvation               the starved rigid cylinder: load, shear and squeeze from the inlet meniscus
cage_land                cage on its guide land (Ocvirk short bearing, penalty, shear torque)
drag                     oil-air drag, churning, windage
viscosity                viscosity (Walther / exponential) and density against temperature, Barus

See docs/MODEL.md section 8 for every equation, its source and each deviation from the
paper. The law's field offsets (``LAW_*``) are read from :mod:`.line_contact_layout`.
"""

from .cage_land import cage_land_force, short_bearing_force
from .drag import (cage_windage_torque, mixture_density, mixture_viscosity,
                   roller_churning_moment, roller_drag_force, rotating_cylinder_shear,
                   rotating_disk_moment)
from .film import (FILM_DOWSON_HIGGINSON, FILM_PAN_HAMROCK, central_film_thickness_line,
                   film_load_stiffness, film_thickness_line, film_thickness_line_core,
                   formula_code)
from .hertz import (PALMGREN_COEFFICIENT_MM, PALMGREN_COEFFICIENT_SI, STEEL_REDUCED_MODULUS,
                    equivalent_radius, hertz_line_half_width, hertz_line_peak_pressure,
                    palmgren_deflection, palmgren_load, palmgren_stiffness,
                    palmgren_tangent_stiffness, reduced_modulus)
from .line_contact import line_contact, line_contact_state
from .line_contact_layout import (FILM_EXTENT_CUTOFF, FILM_EXTENT_STARVED, FILM_EXTENTS,
                                  LAW_SIZE, REGIME_CONTACT, REGIME_FILM, REGIME_OUT_OF_RANGE,
                                  ROLLING_EHL, ROLLING_FILM, ROLLING_KINDS, ROLLING_NONE)
from .line_contact_memo import MEMO_SIZE, line_contact_memo, line_contact_memo_pair
from .line_contact_parameters import (ENTRAINMENT_SPEED_FLOOR, FILM_THICKNESS_FLOOR,
                                      MARTIN_COEFFICIENT, SQUEEZE_COEFFICIENT, SQUEEZE_FILMS,
                                      LineContactSpec, line_contact_parameters)
from .starvation import (starved_load_factor, starved_martin_exact, starved_shear_factor,
                         starved_squeeze_factor)
from .traction import (COUETTE_COEFFICIENT, FRICTION_COULOMB, FRICTION_LIMITING_SHEAR,
                       FRICTION_TRACTION, ROLLING_COEFFICIENT, asperity_share,
                       couette_shear_force, ehl_rolling_force, limiting_shear_stress,
                       smooth_sign, traction_coefficient)
from .viscosity import (kinematic_viscosity_walther, oil_density, oil_dynamic_viscosity,
                        oil_kinematic_viscosity, viscosity_at_pressure,
                        viscosity_at_temperature, viscosity_law_holds)
