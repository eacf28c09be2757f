"""The spatial kernel's arrays: its parameter block, appended to the planar kernel's
parameter array, and its slices' state, appended to the planar state array
(docs/reference/kernel_layout.md, "The spatial kernel").

Parameters: the planar array (``dynamics.layout``, whose values and laws the spatial
kernel reads as they are), then the spatial block, then one last entry holding the
spatial block's start. The block is its scalars (:data:`SPATIAL_SCALARS`: the slice
count, the lock, the joints' addresses in the spatial model and where the slices'
state starts), then its arrays in :data:`SPATIAL_BLOCKS` order, each block's start kept
in an ``at_*`` scalar.

State: the planar state array (its header: energies, statistics, divergence, record;
its roller blocks: the walls' contact flags), then the spatial state: its header
(:data:`SPATIAL_STATE_FIELDS`: the roller ends' energies and peaks), then one block per
roller of its slices' memos and edge histories: field f of roller k
(:data:`SLICE_STATE_FIELDS`) holds n entries of its width, contiguous, at
:func:`slice_state_at`.
"""

from __future__ import annotations

from numba import njit

from ...contact.edge_plastic import EDGE_PLASTIC_SIZE
from ...contact.line_contact_memo import MEMO_SIZE
from ...offsets import field_offsets
from ..layout import WALL_COUNT

#: The spatial block's scalars: (name, width).
SPATIAL_SCALARS = (
    ("slice_count", 1),     # n, slices per roller
    ("locked", 1),          # 1: skew, tilt and axial motion locked (a test switch)
    ("ring_qpos", 1),       # the inner ring's first qpos (its x slide; y, z, tilts follow)
    ("ring_dof", 1),        # its first dof
    ("cage_qpos", 1),       # the cage's free joint: first qpos
    ("cage_dof", 1),        # and first dof
    ("roller_qpos", 1),     # roller 0's free joint: first qpos (roller k: + 7 k)
    ("roller_dof", 1),      # and first dof (roller k: + 6 k)
    ("slice_state", 1),     # start of the spatial state (its header, then the slices')
    ("half_length", 1),     # l/2, from the roller's middle to its end faces (m)
    ("end_point_area", 1),  # the area of one quadrature point of an end face (m^2)
    ("end_point_count", 1), # the quadrature points of an end face
    ("rib_half_width", 1),  # the outer ring's ribs' faces from the middle, along z (m)
    ("rib_top_radius", 1),  # the ribs' inner radius (m); they reach to the raceway's
    ("rib_modulus", 1),     # the foundation modulus of an end face on a rib (N/m^3)
    ("rib_friction", 1),    # mu of an end face on a rib (-)
    ("pocket_half_length", 1),  # the pocket's end faces from its middle (m)
    ("pocket_end_modulus", 1),  # the foundation modulus of an end face on a pocket end
    ("pocket_end_friction", 1),  # mu of an end face on a pocket end (-)
)
#: Then its arrays, in order: the slices' centres x_k and the crown's drop there (m),
#: one slice's line-contact law of each contact (LAW_FIELDS, their units), and an end
#: face's quadrature points, (x, y) in the roller's frame (m).
SPATIAL_BLOCKS = ("slice_centres", "slice_drops", "slice_law_inner", "slice_law_outer",
                  "slice_law_wall", "slice_law_edge", "end_points")
SPATIAL_FIELDS = SPATIAL_SCALARS + tuple((f"at_{name}", 1) for name in SPATIAL_BLOCKS)
_SP, SPATIAL_HEADER = field_offsets(SPATIAL_FIELDS)
SP_SLICE_COUNT = _SP["slice_count"]
SP_LOCKED = _SP["locked"]
SP_RING_QPOS = _SP["ring_qpos"]
SP_RING_DOF = _SP["ring_dof"]
SP_CAGE_QPOS = _SP["cage_qpos"]
SP_CAGE_DOF = _SP["cage_dof"]
SP_ROLLER_QPOS = _SP["roller_qpos"]
SP_ROLLER_DOF = _SP["roller_dof"]
SP_SLICE_STATE = _SP["slice_state"]
SP_HALF_LENGTH = _SP["half_length"]
SP_END_POINT_AREA = _SP["end_point_area"]
SP_END_POINT_COUNT = _SP["end_point_count"]
SP_RIB_HALF_WIDTH = _SP["rib_half_width"]
SP_RIB_TOP_RADIUS = _SP["rib_top_radius"]
SP_RIB_MODULUS = _SP["rib_modulus"]
SP_RIB_FRICTION = _SP["rib_friction"]
SP_POCKET_HALF_LENGTH = _SP["pocket_half_length"]
SP_POCKET_END_MODULUS = _SP["pocket_end_modulus"]
SP_POCKET_END_FRICTION = _SP["pocket_end_friction"]
SP_AT_CENTRES = _SP["at_slice_centres"]
SP_AT_DROPS = _SP["at_slice_drops"]
SP_AT_LAW_INNER = _SP["at_slice_law_inner"]
SP_AT_LAW_OUTER = _SP["at_slice_law_outer"]
SP_AT_LAW_WALL = _SP["at_slice_law_wall"]
SP_AT_LAW_EDGE = _SP["at_slice_law_edge"]
SP_AT_END_POINTS = _SP["at_end_points"]
#: qpos and dof widths of a free joint.
FREE_QPOS = 7
FREE_DOF = 6

#: The spatial state's header, at its start: the roller ends' energies (stage-weighted,
#: J) and their peak normal forces at a step's first stage (N).
SPATIAL_STATE_FIELDS = (
    ("end_rib_energy", 1), ("end_cage_energy", 1), ("end_rib_peak", 1),
    ("end_cage_peak", 1),
)
_ST, SPATIAL_STATE_HEADER = field_offsets(SPATIAL_STATE_FIELDS)
ST_END_RIB_ENERGY = _ST["end_rib_energy"]
ST_END_CAGE_ENERGY = _ST["end_cage_energy"]
ST_END_RIB_PEAK = _ST["end_rib_peak"]
ST_END_CAGE_PEAK = _ST["end_cage_peak"]

#: Then one slice's state, per roller each field n times over: (name, width of one
#: slice's).
SLICE_STATE_FIELDS = (
    ("inner_memo", MEMO_SIZE),                     # the inner race's memo
    ("outer_memo", MEMO_SIZE),                     # the outer race's
    ("wall_memos", WALL_COUNT * MEMO_SIZE),        # the walls' flats a-d
    ("edge_memos", WALL_COUNT * MEMO_SIZE),        # their edge rounds
    ("edge_plastic", WALL_COUNT * EDGE_PLASTIC_SIZE),  # the rounds' plastic histories
)
_SS, SLICE_STATE_WIDTH = field_offsets(SLICE_STATE_FIELDS)
SS_INNER_MEMO = _SS["inner_memo"]
SS_OUTER_MEMO = _SS["outer_memo"]
SS_WALL_MEMOS = _SS["wall_memos"]
SS_EDGE_MEMOS = _SS["edge_memos"]
SS_EDGE_PLASTIC = _SS["edge_plastic"]


@njit(inline="always")
def spatial_at(params):
    """Start of the spatial block in the parameter array (its last entry).

    Parameters
    ----------
    params : numpy.ndarray
        The spatial kernel's parameter array (its entries in their layout's units).

    Returns
    -------
    int
        The offset.
    """
    return int(params[params.size - 1])


@njit(inline="always")
def slice_state_at(start, slices, k, field):
    """Where field ``field`` (an SS_* offset) of roller k's slices starts in the state.

    Slice i's entry follows at ``+ i *`` the field's width.

    Parameters
    ----------
    start : int
        The slices' state's start (``SP_SLICE_STATE``).
    slices : int
        n.
    k : int
        The roller.
    field : int
        The field's SS_* offset.

    Returns
    -------
    int
        The offset.
    """
    return start + SPATIAL_STATE_HEADER + slices * (SLICE_STATE_WIDTH * k + field)


def slice_state_size(roller_count: int, slices: int) -> int:
    """Entries of the spatial state.

    Its header and ``roller_count`` rollers' ``slices`` slices.

    Parameters
    ----------
    roller_count : int
        Z.
    slices : int
        n.

    Returns
    -------
    int
        The header's and Z n SLICE_STATE_WIDTH.
    """
    return SPATIAL_STATE_HEADER + roller_count * slices * SLICE_STATE_WIDTH

