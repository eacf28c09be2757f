"""3-vectors as tuples of floats, for the spatial kernel's inner loops: numba keeps them
in registers where a numpy array of 3 is allocated on the heap at every operation."""

from __future__ import annotations

from numba import njit


@njit(inline="always")
def vec(a):
    """The tuple of a numpy 3-vector."""
    return (a[0], a[1], a[2])


@njit(inline="always")
def add(a, b):
    """a + b."""
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(inline="always")
def sub(a, b):
    """a - b."""
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@njit(inline="always")
def scale(s, a):
    """s a."""
    return (s * a[0], s * a[1], s * a[2])


@njit(inline="always")
def dot(a, b):
    """a . b."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(inline="always")
def cross(a, b):
    """a x b."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(inline="always")
def add_into(out, at, a):
    """out[at:at + 3] += a."""
    out[at] += a[0]
    out[at + 1] += a[1]
    out[at + 2] += a[2]
