"""3-vectors as tuples of floats, for the spatial kernel's inner loops: numba keeps them
in registers where a numpy array of 3 is allocated on the heap at every operation."""

from __future__ import annotations

from numba import njit


@njit(inline="always")
def vec(a):
    """The tuple of a numpy 3-vector.

    Parameters
    ----------
    a : numpy.ndarray
        The vector (its own units).

    Returns
    -------
    tuple of float
        (a[0], a[1], a[2]) (the same units).
    """
    return (a[0], a[1], a[2])


@njit(inline="always")
def add(a, b):
    """The sum a + b.

    Parameters
    ----------
    a, b : tuple of float
        The vectors (both in the same units).

    Returns
    -------
    tuple of float
        a + b (their units).
    """
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(inline="always")
def sub(a, b):
    """The difference a - b.

    Parameters
    ----------
    a, b : tuple of float
        The vectors (both in the same units).

    Returns
    -------
    tuple of float
        a - b (their units).
    """
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@njit(inline="always")
def scale(s, a):
    """The product s a.

    Parameters
    ----------
    s : float
        The factor (its own units).
    a : tuple of float
        The vector (its own units).

    Returns
    -------
    tuple of float
        s a (the product of their units).
    """
    return (s * a[0], s * a[1], s * a[2])


@njit(inline="always")
def dot(a, b):
    """The scalar product a . b.

    Parameters
    ----------
    a, b : tuple of float
        The vectors (their own units).

    Returns
    -------
    float
        a . b (the product of their units).
    """
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(inline="always")
def cross(a, b):
    """The vector product a x b.

    Parameters
    ----------
    a, b : tuple of float
        The vectors (their own units).

    Returns
    -------
    tuple of float
        a x b (the product of their units).
    """
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


@njit(inline="always")
def add_into(out, at, a):
    """Add a 3-vector into three entries of an array: out[at:at + 3] += a.

    Parameters
    ----------
    out : numpy.ndarray
        The array added to (its own units).
    at : int
        The first entry.
    a : tuple of float
        The vector (out's units).
    """
    out[at] += a[0]
    out[at + 1] += a[1]
    out[at + 2] += a[2]
