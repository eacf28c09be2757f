"""A roller's slices against one finite pocket wall of a free cage: each slice's gap,
normal, edge-law weight and conjunction speed ratio (docs/reference/roller_slices.md,
"Against the pocket walls").

The walls are prisms along the cage's axis: in the cage's frame a wall is the planar
model's flat with its edge round (``dynamics.kernel.contacts.wall_geometry``), the same
in every plane across the axis. Slice k's centre s_k = p + x_k e is expressed in its
pocket's axes (circumferential t, radial r, axial z of the cage, from the pocket's
centre on the pitch circle), and the planar wall geometry is evaluated there: a skewed roller's
ends sit at different circumferential places in the pocket, so their gaps differ, which
is how the walls restrain skew. The roller's section across the cage's axis is taken as
its circle of radius r (exact for a roller parallel to the cage, r / cos of the tilt
otherwise: 0.5 ppm at 1 mrad).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ...offsets import field_offsets
from ..kernel.contacts import wall_geometry

# ---- one slice on one wall, a row of the ``out`` array (offsets generated) ------------
POCKET_SLICE_FIELDS = (
    ("gap", 1),         # the planar wall geometry's gap at the slice (m); inf: no contact
    ("edge_weight", 1),  # phi, the edge round's share of the law (-)
    ("kappa", 1),       # the conjunction's speed along the wall over the slice's (-)
    ("normal", 3),      # the wall's normal, world frame (-)
    ("along_t", 1),     # the slice centre's circumferential place in the pocket (m)
    ("along_r", 1),     # its radial place (m)
    ("along_z", 1),     # its axial place, along the cage's axis (m)
)
_PS, POCKET_SLICE_SIZE = field_offsets(POCKET_SLICE_FIELDS)
PS_GAP = _PS["gap"]
PS_EDGE_WEIGHT = _PS["edge_weight"]
PS_KAPPA = _PS["kappa"]
PS_NORMAL = _PS["normal"]
PS_ALONG_T = _PS["along_t"]
PS_ALONG_R = _PS["along_r"]
PS_ALONG_Z = _PS["along_z"]


@njit(cache=True)
def pocket_slices(cage_p, cage_rotation, pocket_axis, pitch_radius, p, e, r, centres,
                  normal, offset, segments, at, out):
    """Every slice of one roller against one wall of its pocket, into ``out``.

    Parameters
    ----------
    cage_p, cage_rotation : numpy.ndarray
        The cage's centre (m) and rotation matrix (-).
    pocket_axis : numpy.ndarray
        The pocket's radial direction in the cage's frame, (cos psi_k, sin psi_k) (-).
    pitch_radius : float
        The pockets' centres' radius in the cage (m).
    p, e : numpy.ndarray
        The roller's centre (m) and unit axis (-).
    r : float
        The roller's radius (m).
    centres : numpy.ndarray
        The slices' x_k (m).
    normal : numpy.ndarray
        The wall's normal (m_t, m_r) in the pocket's axes (-).
    offset : float
        The wall's plane offset s_w (m).
    segments : numpy.ndarray
        The walls' segment block (layout ``WS_*``; m, and the blend's 1/sin (-)).
    at : int
        This wall's first entry in ``segments``.
    out : numpy.ndarray
        Output, shape (n, POCKET_SLICE_SIZE), rows as :data:`POCKET_SLICE_FIELDS` (each in
        its field's unit).
    """
    c, s = pocket_axis[0], pocket_axis[1]
    radial = cage_rotation @ np.array([c, s, 0.0])
    tangent = cage_rotation @ np.array([-s, c, 0.0])
    axial = cage_rotation[:, 2].copy()
    origin = cage_p + pitch_radius * radial
    for k in range(centres.shape[0]):
        d = p + centres[k] * e - origin
        xi, zeta = d @ tangent, d @ radial
        gap, mt, mr, phi, kappa = wall_geometry(xi, zeta, normal[0], normal[1], offset, r,
                                                segments, at)
        row = out[k]
        row[PS_GAP] = gap
        row[PS_EDGE_WEIGHT] = phi
        row[PS_KAPPA] = kappa
        row[PS_NORMAL:PS_NORMAL + 3] = mt * tangent + mr * radial
        row[PS_ALONG_T] = xi
        row[PS_ALONG_R] = zeta
        row[PS_ALONG_Z] = d @ axial
