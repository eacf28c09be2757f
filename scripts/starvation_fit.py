"""Regenerate the polynomial fits of the starved rigid cylinder (contact/starvation.py).

    .venv/bin/python scripts/starvation_fit.py

Samples the closed forms of :func:`bearing_mj.contact.starvation.starved_martin_exact`
on Chebyshev-spaced t = tan(atan(s)/2) in (0, 1), fits Phi / t^p by least squares
(degree 12 / 10 / 12 / 12 for load / shear / squeeze / rolling force,
p = 4 / 1 / 3 / 5), scales each so that
P(1) = 1 exactly, and prints the coefficients and their largest errors.
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial import Polynomial

from bearing_mj.contact.starvation import starved_martin_exact, starved_rolling_exact

FITS = (("LOAD", 1, 4, 12), ("SHEAR", 2, 1, 10), ("SQUEEZE", 3, 3, 12), ("ROLLING", 4, 5, 12))


def main() -> None:
    t = 0.5 * (1 - np.cos(np.linspace(0, np.pi, 4000)))[1:-1]
    s = 2 * t / (1 - t * t)  # s = tan(2 atan t)
    exact = np.array([(*starved_martin_exact(1 + x * x), starved_rolling_exact(1 + x * x))
                      for x in s])
    usable = s > 0.02  # below it the root-found exit carries noise relative to Phi ~ s^4
    for name, column, power, degree in FITS:
        y = exact[:, column]
        fit = Polynomial.fit(t[usable], y[usable] / t[usable] ** power, degree, domain=[0, 1])
        coefficients = fit.convert(domain=[-1, 1], window=[-1, 1]).coef
        coefficients = coefficients / Polynomial(coefficients)(1.0)
        error = np.max(np.abs(Polynomial(coefficients)(t) * t ** power - y))
        print(f"# {name}: max abs error {error:.1e}")
        print(f"_{name}_COEFFICIENTS = (" + ", ".join(repr(float(c)) for c in coefficients) + ")")


if __name__ == "__main__":
    main()
