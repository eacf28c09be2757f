"""A spatial run beside a planar one: the spatial model of the same mounted bearing, its
kernel's arrays, a start taken from the planar state, and steps under the spatial kernel
(docs/reference/kernel.md, "The spatial kernel").

:class:`SpatialRun` is the spatial kernel's test bench and its benchmark's: it steps and
reads back; the planar :class:`..simulation.Simulation` (settling, the window, the
results, the coupling) does not run the spatial model yet.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from ...contact.end_face import foundation_modulus
from ...contact.line_contact_parameters import line_contact_parameters
from ...contact.roller_slices import slice_centres, slice_spec
from ...mjcf import build_model, names
from ...rating import crown_drop, johns_gohar_scale
from .. import layout as L
from .. import state_arrays
from ..callback import installed_kernel
from ..dofs import ROLLER_SPIN, ROLLER_X, ROLLER_Y, roller_dof
from ..kernel_parameters import law_specs
from . import layout as S
from .bodies import free_body
from .end_contacts import face_points

#: The law blocks of the planar parameters and the spatial block's slice laws.
_SLICE_LAWS = (("law_inner", "slice_law_inner"), ("law_outer", "slice_law_outer"),
               ("law_wall", "slice_law_wall"), ("law_edge", "slice_law_edge"))


def slice_drops(p, g, centres: np.ndarray, crowned: bool) -> np.ndarray:
    """The roller crown's drop at the slices' centres.

    The logarithmic profile of the parameter set's ``geometry.roller_crown_*`` (Johns &
    Gohar 1981, Fujiwara & Kawase 2007), or none.

    Parameters
    ----------
    p : BearingParameters
        The parameter set.
    g : DerivedGeometry
        Its derived geometry.
    centres : numpy.ndarray
        The slices' centres x_k from the roller's middle (m).
    crowned : bool
        False: a straight roller (no drop).

    Returns
    -------
    numpy.ndarray
        The drop P(x_k) (m).
    """
    if not crowned:
        return np.zeros_like(centres)
    c = p.geometry
    scale = johns_gohar_scale(c.roller_crown_design_load, g.roller_length, g.e_reduced_ring)
    return crown_drop(centres, g.roller_length, scale, c.roller_crown_length_ratio,
                      c.roller_crown_end_drop)


def _overlap_area(points: np.ndarray, area: float, pitch: float, inner: float,
                  outer: float) -> float:
    """The area of a roller's end face, centred on the pitch circle and parallel to the
    axis, that lies between the radii ``inner`` and ``outer`` (m^2)."""
    x, y = points[0::2], points[1::2]
    rho = np.hypot(pitch + x, y)
    return area * float(np.count_nonzero((rho >= inner) & (rho <= outer)))


def end_contact_values(planar: np.ndarray, p, g) -> tuple[dict[str, float], np.ndarray]:
    """The end contacts' scalars of the spatial block and the faces' quadrature points.

    The ribs of an NU
    bearing's outer ring beside the roller track, which is the cage's pocket length
    between its guide rails ((cage width - the rails' widths) / 2 from the middle), from
    the cage's land (outer-guided) or half a roller radius below the raceway down to the
    raceway; the pocket's ends; the foundation moduli of the face's part a centred
    roller bears on (:func:`.end_contacts.face_points`); the land's and the pocket's
    friction coefficients.

    Parameters
    ----------
    planar : numpy.ndarray
        The planar kernel's parameter array (its layout's units).
    p : BearingParameters
        The (mounted) parameter set.
    g : DerivedGeometry
        Its derived geometry.

    Returns
    -------
    tuple
        The scalars by name (m, m^2, N/m^3, -: :data:`.layout.SPATIAL_SCALARS`) and the
        face's quadrature points, (x, y) flat (m).
    """
    points, area = face_points(g.roller_radius)
    ro = float(planar[L.P_OUTER_RACEWAY_RADIUS])
    top = (float(planar[L.P_LAND_RADIUS]) if p.cage.guide == "outer"
           else ro - 0.5 * g.roller_radius)
    rib = _overlap_area(points, area, g.pitch_radius, top, ro)
    pocket_end = _overlap_area(points, area, g.pitch_radius, p.cage.inner_diameter / 2,
                               p.cage.outer_diameter / 2)
    return {"half_length": g.roller_length / 2, "end_point_area": area,
            "end_point_count": points.size // 2,
            "rib_half_width": (p.cage.width - sum(p.cage.land_rail_widths)) / 2,
            "rib_top_radius": top, "rib_modulus": foundation_modulus(g.e_reduced_ring, rib),
            "rib_friction": p.cage.land_friction_coefficient,
            "pocket_half_length": p.pocket.length / 2,
            "pocket_end_modulus": foundation_modulus(g.e_reduced_cage, pocket_end),
            "pocket_end_friction": p.pocket.friction_coefficient}, points


def spatial_parameters(planar: np.ndarray, p, g, model: mujoco.MjModel, *, slices: int,
                       locked: bool, crowned: bool, slice_state: int) -> np.ndarray:
    """The spatial kernel's parameter array.

    ``planar`` (the planar kernel's), the spatial block (:mod:`.layout`) and its start.

    Parameters
    ----------
    planar : numpy.ndarray
        The planar kernel's parameter array (its layout's units).
    p : BearingParameters
        The (mounted) parameter set.
    g : DerivedGeometry
        Its derived geometry.
    model : mujoco.MjModel
        The spatial model (its joints' addresses).
    slices : int
        Slices per roller n.
    locked : bool
        Lock skew, tilt and axial motion (a test switch).
    crowned : bool
        The crown from the parameter set; False: straight rollers.
    slice_state : int
        Where the spatial state starts in the state array.

    Returns
    -------
    numpy.ndarray
        The parameter array (m, rad, and the laws' units).
    """
    specs = law_specs(p, g, float(planar[L.P_VISCOSITY]))
    centres = slice_centres(specs["law_inner"].length, slices)
    ends, points = end_contact_values(planar, p, g)
    blocks = {"slice_centres": centres, "slice_drops": slice_drops(p, g, centres, crowned),
              "end_points": points}
    for law, block in _SLICE_LAWS:
        blocks[block] = line_contact_parameters(slice_spec(specs[law], slices))
    values = {
        "slice_count": slices, "locked": float(locked),
        "ring_qpos": model.joint(f"{names.INNER_RING}_x").qposadr[0],
        "ring_dof": model.joint(f"{names.INNER_RING}_x").dofadr[0],
        "cage_qpos": model.joint(f"{names.CAGE}_free").qposadr[0],
        "cage_dof": model.joint(f"{names.CAGE}_free").dofadr[0],
        "roller_qpos": model.joint(f"{names.roller(0)}_free").qposadr[0],
        "roller_dof": model.joint(f"{names.roller(0)}_free").dofadr[0],
        "slice_state": slice_state} | ends
    start = planar.size
    at = start + S.SPATIAL_HEADER
    parts = []
    for name in S.SPATIAL_BLOCKS:
        values[f"at_{name}"] = at
        parts.append(np.asarray(blocks[name], dtype=np.float64))
        at += parts[-1].size
    header = np.array([values[name] for name, _ in S.SPATIAL_FIELDS], dtype=np.float64)
    return np.ascontiguousarray(np.concatenate([planar, header, *parts, [float(start)]]))


def _quaternion_z(angle: float) -> list[float]:
    return [math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)]


def spatial_start(model: mujoco.MjModel, qpos: np.ndarray, qvel: np.ndarray,
                  origins: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The spatial model's qpos and qvel of a planar state.

    Every body in the bearing's middle plane, spinning about the bearing's axis.

    Parameters
    ----------
    model : mujoco.MjModel
        The spatial model.
    qpos, qvel : numpy.ndarray
        The planar coordinates and their rates (:mod:`..dofs`) (the joints' units).
    origins : numpy.ndarray
        The rollers' start centres, (Z, 2) (m).

    Returns
    -------
    tuple of numpy.ndarray
        The spatial qpos, with unit quaternions, and qvel (the joints' units).
    """
    q, v = np.zeros(model.nq), np.zeros(model.nv)
    q[:2], v[:2] = qpos[:2], qvel[:2]             # inner ring x, y; z and tilts 0
    cage = model.joint(f"{names.CAGE}_free")
    bodies = [(cage, qpos[2], qpos[3], qpos[4], qvel[2], qvel[3], qvel[4])]
    for k in range(origins.shape[0]):
        j = roller_dof(k)
        bodies.append((model.joint(f"{names.roller(k)}_free"),
                       origins[k, 0] + qpos[j + ROLLER_X], origins[k, 1] + qpos[j + ROLLER_Y],
                       qpos[j + ROLLER_SPIN], qvel[j + ROLLER_X], qvel[j + ROLLER_Y],
                       qvel[j + ROLLER_SPIN]))
    for joint, x, y, angle, vx, vy, w in bodies:
        a, d = joint.qposadr[0], joint.dofadr[0]
        q[a:a + 7] = [x, y, 0.0, *_quaternion_z(angle)]
        v[d:d + 6] = [vx, vy, 0.0, 0.0, 0.0, w]      # angular velocity in the body's frame
    return q, v


class SpatialRun:
    """The spatial model of a planar run's bearing, started from its present state.

    The planar run is a :class:`..simulation.Simulation`.

    Parameters
    ----------
    planar : Simulation
        The planar run: its mounted parameters, geometry, kernel parameters and state.
    slices : int
        Slices per roller n.
    locked : bool
        Lock skew, tilt and axial motion (the kernel's test switch).
    crowned : bool
        The rollers' crown from the parameter set; False: straight rollers.
    misalignment : float or None
        The inner ring's tilt about the x axis, across the radial load (rad); the ring's
        tilts take no force, so it stays imposed. None: the parameter set's
        ``operating.misalignment_mrad``.
    """

    def __init__(self, planar, *, slices: int, locked: bool = False, crowned: bool = True,
                 misalignment: float | None = None):
        self.params, self.geometry = planar.params, planar.geometry
        self.model = build_model(self.params, motion="spatial").model
        self.model.opt.timestep = planar.model.opt.timestep
        self.data = mujoco.MjData(self.model)
        z = self.geometry.roller_count
        self.roller_count = z
        planar_size = state_arrays.state_size(z, 1, L.R_WIDTH)
        self.state = np.zeros(planar_size + S.slice_state_size(z, slices))
        self.kernel_params = spatial_parameters(
            planar.kernel_params, self.params, self.geometry, self.model, slices=slices,
            locked=locked, crowned=crowned, slice_state=planar_size)
        self.origins = planar.roller_origins
        start = planar.current_state()
        self.data.qpos[:], self.data.qvel[:] = spatial_start(self.model, start.qpos,
                                                             start.qvel, self.origins)
        self.data.time = start.time
        self.state[L.S_MIXTURE_SPEED] = planar.state[L.S_MIXTURE_SPEED]
        tilt = self.params.operating.misalignment if misalignment is None else misalignment
        self.data.qpos[self.model.joint(f"{names.INNER_RING}_tilt_x").qposadr[0]] = tilt

    def step(self, steps: int) -> None:
        """Advance ``steps`` steps under the spatial kernel.

        Parameters
        ----------
        steps : int
            The number of steps.
        """
        with installed_kernel(self.model, self.data, self.kernel_params, self.state,
                              spatial=True):
            mujoco.mj_step(self.model, self.data, nstep=steps)

    def forces(self) -> np.ndarray:
        """The kernel's generalised forces at the present state, without a step.

        An evaluation the accounting counts as a repeat only right after a step's first
        stage, so the energies may take it: call it on a fresh run or compare the forces
        only.

        Returns
        -------
        numpy.ndarray
            qfrc (N, N m: the dofs' units).
        """
        with installed_kernel(self.model, self.data, self.kernel_params, self.state,
                              spatial=True):
            mujoco.mj_forward(self.model, self.data)
        return self.data.qfrc_applied.copy()

    def planar_view(self) -> tuple[np.ndarray, np.ndarray]:
        """The present state in the planar model's coordinates (:mod:`..dofs`).

        Each body's centre in the plane, its turn about its own axis and their rates.

        Returns
        -------
        tuple of numpy.ndarray
            The coordinates and their rates (the planar joints' units).
        """
        q, v = self.data.qpos, self.data.qvel
        pq = np.zeros(5 + 3 * self.roller_count)
        pv = np.zeros_like(pq)
        pq[:2], pv[:2] = q[:2], v[:2]
        bodies = [(names.CAGE, 2, None)] + [(names.roller(k), roller_dof(k), k)
                                           for k in range(self.roller_count)]
        for name, j, k in bodies:
            joint = self.model.joint(f"{name}_free")
            p, rotation, vel, omega = free_body(q, v, joint.qposadr[0], joint.dofadr[0])
            origin = np.zeros(2) if k is None else self.origins[k]
            pq[j:j + 2] = p[:2] - origin
            pq[j + 2] = math.atan2(rotation[1, 0], rotation[0, 0])
            pv[j:j + 2] = vel[:2]
            pv[j + 2] = omega @ rotation[:, 2]
        return pq, pv

    def attitudes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """Every roller's skew, tilt and axial position, and the cage's tilt.

        The skew is a roller's axis turned towards the circumferential direction, the
        tilt towards the radial one; the cage's tilt is its axis against the bearing's.

        Returns
        -------
        tuple
            The skews (rad), tilts (rad) and axial positions (m), each (Z,), and the
            cage's tilt (rad).
        """
        q, v = self.data.qpos, self.data.qvel
        skew, tilt, axial = (np.zeros(self.roller_count) for _ in range(3))
        for k in range(self.roller_count):
            joint = self.model.joint(f"{names.roller(k)}_free")
            p, rotation, _, _ = free_body(q, v, joint.qposadr[0], joint.dofadr[0])
            radial = np.array([p[0], p[1], 0.0]) / math.hypot(p[0], p[1])
            e = rotation[:, 2]
            skew[k] = math.asin(e @ np.array([-radial[1], radial[0], 0.0]))
            tilt[k] = math.asin(e @ radial)
            axial[k] = p[2]
        joint = self.model.joint(f"{names.CAGE}_free")
        _, rotation, _, _ = free_body(q, v, joint.qposadr[0], joint.dofadr[0])
        return skew, tilt, axial, math.acos(min(1.0, rotation[2, 2]))

    def energies(self) -> np.ndarray:
        """Energy of every source (layout.SOURCES) over the steps taken so far.

        Returns
        -------
        numpy.ndarray
            The energies (J).
        """
        return state_arrays.energies_at(self.state, self.data.time,
                                        self.model.opt.timestep)

    def end_energies(self) -> tuple[float, float]:
        """The energy the roller ends have taken on the ribs and on the pocket ends.

        Returns
        -------
        tuple of float
            On the ribs, on the pocket ends (J).
        """
        return self._spatial_pair(S.ST_END_RIB_ENERGY, S.ST_END_CAGE_ENERGY)

    def end_peaks(self) -> tuple[float, float]:
        """The largest normal force of a roller end on a rib and on a pocket end.

        Returns
        -------
        tuple of float
            On a rib, on a pocket end (N).
        """
        return self._spatial_pair(S.ST_END_RIB_PEAK, S.ST_END_CAGE_PEAK)

    def _spatial_pair(self, first: int, second: int) -> tuple[float, float]:
        """Two fields of the spatial state's header."""
        at = int(self.kernel_params[S.spatial_at(self.kernel_params) + S.SP_SLICE_STATE])
        return float(self.state[at + first]), float(self.state[at + second])

    def mechanical_energy(self) -> float:
        """Kinetic energy, gravity's potential and the radial load's.

        Returns
        -------
        float
            Their sum (J).
        """
        mujoco.mj_forward(self.model, self.data)   # the mass matrix of this state (no kernel)
        mass = np.zeros((self.model.nv, self.model.nv))
        mujoco.mj_fullM(self.model, self.data, mass)
        kinetic = 0.5 * self.data.qvel @ mass @ self.data.qvel
        gravity = -float(np.sum(self.model.body_mass * (self.data.xipos @ self.model.opt.gravity)))
        load = self.params.operating.radial_load * self.data.qpos[1]
        return kinetic + gravity + load
