"""Run one operating point: start, settle to a steady cage slip, measure a window.

Steady state, ``solver.settle = "plain"`` (docs/MODEL.md section 7): the mean cage slip
over the last span of ``solver.steady_check_revolutions`` cage revolutions differs from
that over the span before it by less than ``solver.steady_slip_tolerance``. With
``"fast"`` (default) the slow modes are root-found instead (:mod:`.settling`), and the
plain criterion takes over only if that search ends unsettled. The run then measures
``solver.window_revolutions`` cage revolutions. A run that reaches
``solver.max_duration`` first is measured anyway and reported as "not_settled"; a run
whose state becomes non-finite, or whose surfaces overlap beyond a physical bound, or
that MuJoCo resets (checked after every chunk: its bad position, velocity or acceleration
warnings, the time, and one kernel call per integrator stage of every step), stops and
is reported as "diverged" with the time, the body and the quantity, keeping what was
computed (after a reset, the state at the start of the chunk). Ctrl-C during a run raises
:class:`RunInterrupted`, which carries the result so far (status "interrupted").
"""

from __future__ import annotations

import dataclasses
import math
import time as wallclock
from dataclasses import dataclass, field
from typing import Callable

import mujoco
import numpy as np

from ..geometry.pocket import WALLS
from ..mjcf import BearingModel, build_model
from ..mjcf import names
from ..params import BearingParameters
from ..quasistatic.kinematics import cage_slip_ratio
from . import layout as L
from .callback import installed_kernel
from .energy import body_dof_masses, kinetic_energy, potential_energy
from .initial_state import (StartState, kinematic_start, paper_ideal_cage_speed,
                            quasi_static_start)
from .kernel_parameters import kernel_parameters
from .resets import ChunkStart, report_reset
from .results import DynamicsResult, WallStatistics
from .settling import FastSettling, shift_slow_modes, spin_rate_slope
from .validity import contact_validity, edge_walls, peak_contact_pressures

#: Steps per mj_step call (one Python round trip per chunk): 1 ms at 2 us.
DEFAULT_CHUNK_STEPS = 500

INITIAL_STATES = ("kinematic", "quasi-static")

Progress = Callable[[float, str, float], None]  # (simulated time s, phase, running slip)

class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped :meth:`Simulation.run`; ``result`` is what it had computed: the
    window's rows so far (none while settling), status "interrupted", the time reached in
    its message."""

    def __init__(self, result: DynamicsResult):
        super().__init__(result.message)
        self.result = result


@dataclass
class _Window:
    start_time: float
    start_angle: float
    start_energy: np.ndarray
    start_mechanical: float
    rows: list = field(default_factory=list)


class Simulation:
    """One bearing at one operating point in MuJoCo with the bearing_mj kernel.

    Parameters
    ----------
    params : BearingParameters
        The bearing and operating point.
    bearing : BearingModel, optional
        A model already built from ``params`` (saves rebuilding the meshes).
    viscosity : float, optional
        Oil viscosity in the contacts (Pa s); default at the oil inlet temperature.
    wall_offsets : ndarray, optional
        Pocket wall plane offsets (m), e.g. after thermal deformation.
    detail : bool
        Record, at every step of the window, every pocket's four wall forces and
        contact-regime flags and all coordinates (for recordings; 8 Z + nq more columns).
    initial : {"kinematic", "quasi-static"}
        Start with the inner ring centred (default), or at the dry Palmgren load
        distribution. At 24000 r/min the rollers' hydrodynamic films carry the ring near
        the centre, so the dry distribution (ring dropped by half the clearance) starts
        further from the dynamic equilibrium (docs/MODEL.md section 7).
    """

    #: Slip tolerance the fast settle's root-find ends at (None: the parameters'
    #: ``solver.steady_slip_tolerance``); the plain settle that takes over if it does not
    #: get there keeps the parameters' (coupling.solver tightens it for warm starts).
    fast_settle_tolerance: float | None = None
    #: Whether the start state's roller spins come from a running bearing near this
    #: one's steady state (a warm start of the coupling loop): the fast settle then keeps
    #: them running from its first probe (its second phase) instead of first setting
    #: them to the frozen state's balance. The running rollers' mean spin settles away
    #: from any frozen-state balance, and re-balancing restarts a slow mode of orbit and
    #: spin from there (docs/MODEL.md section 7).
    keep_spins: bool = False

    def __init__(self, params: BearingParameters, *, bearing: BearingModel | None = None,
                 viscosity: float | None = None, wall_offsets: np.ndarray | None = None,
                 chunk_steps: int = DEFAULT_CHUNK_STEPS, initial: str = "kinematic",
                 detail: bool = False):
        self.params = params
        self.bearing = bearing or build_model(params)
        self.model = self.bearing.model
        self.data = mujoco.MjData(self.model)
        self.geometry = self.bearing.geometry
        self.chunk_steps = int(chunk_steps)
        self.kernel_params = kernel_parameters(params, self.geometry, viscosity=viscosity,
                                               wall_offsets=wall_offsets)
        z = self.geometry.roller_count
        self.record_width = (L.detail_width(z, self.model.nq) if detail else L.R_WIDTH)
        self.record_columns = (L.detail_columns(z, self.model.nq) if detail
                               else L.RECORD_COLUMNS)
        self.state = np.zeros(L.state_size(z, self.chunk_steps, self.record_width))
        self.state[L.S_RECORD_ROWS] = self.chunk_steps
        self.state[L.S_RECORD_WIDTH] = self.record_width
        self._reset_message = ""
        self.dof_masses = body_dof_masses(self.model)
        self.y_dofs = np.array([self.model.joint(n).dofadr[0] for n in
                                [f"{names.INNER_RING}_y", f"{names.CAGE}_y"]
                                + [f"{names.roller(k)}_y" for k in range(z)]])
        self.ideal_cage_speed = paper_ideal_cage_speed(params)
        angles = self.geometry.pocket_angles
        self.roller_origins = self.geometry.pitch_radius * np.column_stack(
            [np.cos(angles), np.sin(angles)])
        if initial not in INITIAL_STATES:
            raise ValueError(f"initial must be one of {INITIAL_STATES}, not {initial!r}")
        self.set_start(quasi_static_start(params, self.geometry) if initial == "quasi-static"
                       else kinematic_start(params, self.geometry))

    # --- state -------------------------------------------------------------------------
    def set_start(self, start: StartState) -> None:
        """Put the model into ``start`` (positions, velocities, time), moved onto this
        bearing's pitch circle if it came from another (:meth:`StartState.on_pitch_radius`)."""
        if start.qpos.shape != (self.model.nq,):
            raise ValueError(f"start state has {start.qpos.size} coordinates, the model "
                             f"{self.model.nq}")
        start = start.on_pitch_radius(self.geometry.pitch_radius, self.geometry.pocket_angles)
        self.data.qpos[:] = start.qpos
        self.data.qvel[:] = start.qvel
        self.data.time = start.time
        self.state[L.S_CALLS] = 0.0
        self.state[L.S_STAGE] = 0.0  # the next call starts a step

    def current_state(self) -> StartState:
        """The present state, to warm-start another run from."""
        return StartState(self.data.qpos.copy(), self.data.qvel.copy(), float(self.data.time),
                          self.geometry.pitch_radius)

    def energies(self) -> np.ndarray:
        """Energy of every source (layout.SOURCES) over the steps taken so far (J)."""
        return L.energies_at(self.state, self.data.time, self.params.solver.timestep)

    def mechanical_energy(self) -> float:
        """Kinetic + gravity + radial-load potential energy (J)."""
        return (kinetic_energy(self.data.qvel, self.dof_masses)
                + potential_energy(self.data.qpos, self.dof_masses,
                                   self.params.operating.radial_load, self.y_dofs))

    # --- stepping ----------------------------------------------------------------------
    def step(self, steps: int, record: bool = False) -> np.ndarray:
        """Advance ``steps`` steps (in chunks); return the record rows when ``record``."""
        rows = []
        with installed_kernel(self.model, self.data, self.kernel_params, self.state):
            done = 0
            while done < steps:
                n = min(self.chunk_steps, steps - done)
                self.state[L.S_RECORD_ON] = 1.0 if record else 0.0
                self.state[L.S_RECORD_ROW] = 0.0
                start = ChunkStart.of(self.data, self.state)
                mujoco.mj_step(self.model, self.data, nstep=n)
                done += n
                if record:
                    rows.append(self._records())
                self._check_reset(start, n)
                if self.diverged():
                    break
        return np.concatenate(rows) if rows else np.zeros((0, self.record_width))

    def _records(self) -> np.ndarray:
        at = L.record_at(self.geometry.roller_count)
        w = self.record_width
        n = int(self.state[L.S_RECORD_ROW])
        return self.state[at:at + n * w].reshape(n, w).copy()

    def _check_reset(self, start: ChunkStart, steps: int) -> None:
        """A reset by MuJoCo in the last chunk is a divergence: report it and go back to
        the chunk's start (:mod:`.resets`)."""
        message = report_reset(start, steps, self.data, self.state,
                               self.params.solver.timestep,
                               int(self.kernel_params[L.P_STAGE_COUNT]))
        if message is not None:
            self._reset_message = message
            start.restore(self.data)

    def diverged(self) -> bool:
        return self.state[L.S_DIVERGED] != 0.0 or not np.all(np.isfinite(self.data.qpos))

    def divergence_message(self) -> str:
        code = self.state[L.S_DIVERGED]
        t = self.state[L.S_DIVERGED_TIME]
        body_index = int(self.state[L.S_DIVERGED_BODY])
        body = names.roller(body_index) if body_index >= 0 else "inner ring or cage"
        value = self.state[L.S_DIVERGED_VALUE]
        if code == L.DIVERGED_RESET:
            return self._reset_message
        if code == L.DIVERGED_PENETRATION:
            limit = self.kernel_params[L.P_PENETRATION_LIMIT]
            return (f"diverged at t = {t:.6f} s: {body} overlaps a surface by "
                    f"{-value * 1e6:.1f} um (limit {limit * 1e6:.0f} um)")
        if code == L.DIVERGED_NON_FINITE:
            return (f"diverged at t = {t:.6f} s: {body} has a non-finite position or "
                    f"velocity (coordinate {int(value)})")
        return f"diverged at t = {self.data.time:.6f} s: non-finite state"

    # --- a whole run -------------------------------------------------------------------
    def run(self, duration: float | None = None, progress: Progress | None = None
            ) -> DynamicsResult:
        """Settle and measure (``duration`` None), or run ``duration`` s measuring all of it.

        Raises :class:`RunInterrupted` (a KeyboardInterrupt) on Ctrl-C, with the result so far.
        """
        started = wallclock.perf_counter()
        t0 = self.data.time
        self._so_far = (None, [], None)   # (window, slip history, settle time) for Ctrl-C
        try:
            return self._run(duration, progress, started)
        except KeyboardInterrupt:
            window, history, settle_time = self._so_far
            message = (f"interrupted at t = {self.data.time:.6f} s (Ctrl-C); the results "
                       "are those computed until then")
            raise RunInterrupted(self._result(window, history, settle_time, "interrupted",
                                              message, self._steps_since(t0), started)
                                 ) from None

    def _run(self, duration: float | None, progress: Progress | None, started: float
             ) -> DynamicsResult:
        p = self.params
        dt = p.solver.timestep
        history: list[tuple[float, float]] = self._so_far[1]
        settle_time = None
        status, message = "ok", "settled and measured"
        t0 = self.data.time
        steps = 0

        if duration is None:
            limit = p.solver.max_duration
            if p.solver.settle == "fast":
                settle_time = self._settle_fast(history, progress)
                if self.diverged():
                    return self._result(None, history, settle_time, "diverged",
                                        self.divergence_message(), self._steps_since(t0),
                                        started)
            if settle_time is None:
                settle_time = self._settle_plain(t0 + limit, history, progress)
                if self.diverged():
                    return self._result(None, history, settle_time, "diverged",
                                        self.divergence_message(), self._steps_since(t0),
                                        started)
            steps = self._steps_since(t0)
            self._so_far = (None, history, settle_time)
            if settle_time is None:
                status = "not_settled"
                message = (f"the cage slip did not settle within {limit:.3f} s "
                           f"(solver.max_duration_s); the window is measured anyway")
            revolution = 2 * math.pi / max(abs(self.data.qvel[4]), 1e-9)
            block_steps = max(int(math.ceil(revolution / dt)), 1)
            blocks = WindowBlocks(self, math.ceil(p.solver.window_min_revolutions - 1e-9),
                                  math.ceil(p.solver.window_revolutions - 1e-9))
        else:
            block_steps = int(round(duration / dt))
            blocks = None
            message = f"ran {duration:g} s from the start state, all of it measured"

        window = _Window(self.data.time, self.data.qpos[4],
                         self.energies(),
                         self.mechanical_energy())
        self._reset_statistics()
        self._so_far = (window, history, settle_time)
        while True:
            done = 0
            while done < block_steps:
                n = min(self.chunk_steps, block_steps - done)
                window.rows.append(self.step(n, record=True))
                done += n
                steps += n
                if progress:
                    progress(self.data.time, "measuring", history[-1][1] if history else 0.0)
                if self.diverged():
                    return self._result(window, history, settle_time, "diverged",
                                        self.divergence_message(), steps, started)
            if blocks is None or blocks.close_block():
                break
        result = self._result(window, history, settle_time, status, message, steps, started)
        if blocks is not None:
            result = dataclasses.replace(result, **blocks.errors())
        return result

    def _steps_since(self, t0: float) -> int:
        return int(round((self.data.time - t0) / self.params.solver.timestep))

    def _running_slip(self, angles: list[tuple[float, float]], span: float) -> float | None:
        """Slip of the mean cage speed over the last ``span`` s of ``angles`` (t, angle)."""
        t_now, a_now = angles[-1]
        older = [(t, a) for t, a in angles if t <= t_now - span + 1e-12]
        if not older:
            return None
        t_then, a_then = older[-1]
        return cage_slip_ratio((a_now - a_then) / (t_now - t_then), self.ideal_cage_speed)

    def _settle_plain(self, until: float, history: list, progress: Progress | None
                      ) -> float | None:
        """Run chunks until the running slip of the last check span differs from the one
        before by less than the tolerance; the settle time, None at ``until``."""
        p = self.params.solver
        t0 = self.data.time
        angles = [(t0, self.data.qpos[4])]
        while self.data.time < until - 0.5 * p.timestep:
            self.step(self.chunk_steps)
            angles.append((self.data.time, self.data.qpos[4]))
            if self.diverged():
                return None
            revolution = 2 * math.pi / max(abs(self.data.qvel[4]), 1e-9)
            span = p.steady_check_revolutions * revolution
            slip_now = self._running_slip(angles, min(span, self.data.time - t0))
            history.append((self.data.time, slip_now if slip_now is not None else 0.0))
            if progress:
                progress(self.data.time, "settling", history[-1][1])
            if self.data.time - t0 >= 2 * span:
                s_last = self._running_slip(angles, span)
                t_e = angles[-1][0] - span
                s_prev = self._running_slip([a for a in angles if a[0] <= t_e + 1e-12], span)
                if s_prev is not None and abs(s_last - s_prev) < p.steady_slip_tolerance:
                    return self.data.time
        return None

    def _settle_fast(self, history: list, progress: Progress | None) -> float | None:
        """Root-find the slow modes (:mod:`.settling`); the settle time, or None when the
        search ends without settling (the plain settling then goes on from there)."""
        if self.ideal_cage_speed <= 0.0:   # no orbit to root-find
            return None
        search = FastSettling()
        tolerance = (self.fast_settle_tolerance if self.fast_settle_tolerance is not None
                     else self.params.solver.steady_slip_tolerance)
        g = self.geometry
        spin_per_orbit = g.outer_raceway_radius / g.roller_radius
        running = self.keep_spins   # second phase: the spins run, their mean by Newton
        for _ in range(search.max_probes):
            probe = search.probe(self, balance=not running)
            if probe is None:
                return None
            slip = cage_slip_ratio(probe.speed, self.ideal_cage_speed)
            history.append((self.data.time, slip))
            if progress:
                progress(self.data.time, "settling (fast)", slip)
            shift = search.next_shift(self.ideal_cage_speed)
            spin = search.next_spin_shift(probe, spin_rate_slope(self)) if running else 0.0
            shift_slow_modes(self.data.qpos, self.data.qvel, self.roller_origins, shift, spin)
            if not running:
                running = search.settled(search.coarse * tolerance, self.ideal_cage_speed)
                if running:
                    search.freeze_slope()
            elif search.settled(tolerance, self.ideal_cage_speed, spin_per_orbit):
                self.step(int(round(search.relax / self.params.solver.timestep)))
                return None if self.diverged() else self.data.time
        return None

    def _reset_statistics(self) -> None:
        s = self.state
        s[L.S_STATS_ON] = 1.0
        s[L.S_STATS_SAMPLES] = 0.0
        s[L.S_COLLISIONS:L.S_SCRATCH] = 0.0
        z = self.geometry.roller_count
        rollers = s[L.S_HEADER:L.record_at(z)].reshape(z, L.ROLLER_WIDTH)
        rollers[:, L.K_FLAGS:L.K_FLAGS + 4] = 0.0

    def _result(self, window: _Window | None, history, settle_time, status, message,
                steps, started) -> DynamicsResult:
        p = self.params
        s = self.state
        rows = (np.concatenate(window.rows) if window and window.rows
                else np.zeros((0, self.record_width)))
        timeseries = ({c: rows[:, i] for i, c in enumerate(self.record_columns)}
                      if len(rows) else {})
        if window is None or len(rows) == 0 or self.data.time <= window.start_time:
            nan = float("nan")
            walls = {w: WallStatistics(nan, nan, 0, nan) for w in WALLS}
            return DynamicsResult(
                status=status, message=message, speed_rpm=p.operating.speed * 30 / math.pi,
                load_N=p.operating.radial_load, settle_time_s=settle_time,
                window_start_s=nan, window_end_s=nan, cage_slip_rate=nan, cage_speed_rpm=nan,
                ideal_cage_speed_rpm=self.ideal_cage_speed * 30 / math.pi, walls=walls,
                losses_W={}, drive_power_W=nan, power_balance_error=nan, steps=steps,
                wall_time_s=wallclock.perf_counter() - started, slip_history=history,
                timeseries=timeseries,
                guide_radial_clearance_um=self.geometry.guide_radial_clearance * 1e6)
        span = self.data.time - window.start_time
        cage_speed = (self.data.qpos[4] - window.start_angle) / span
        energy = self.energies() - window.start_energy
        drive = energy[L.E_DRIVE]
        dissipated = float(np.sum(energy[1:]))
        mechanical = self.mechanical_energy() - window.start_mechanical
        scale = max(abs(drive), abs(dissipated))
        balance = (drive - mechanical - dissipated) / scale if scale > 0 else 0.0
        walls = {}
        for i, w in enumerate(WALLS):
            samples = s[L.S_CONTACT_SAMPLES + i]
            count = int(s[L.S_COLLISIONS + i])
            walls[w] = WallStatistics(
                peak_force_N=float(s[L.S_PEAK_FORCE + i]),
                mean_force_N=float(s[L.S_CONTACT_FORCE_SUM + i] / samples) if samples else 0.0,
                collision_count=count, collision_frequency_Hz=count / span)
        races = {name: float(np.max(timeseries[f"{name}_max"])) for name in
                 ("inner_race", "outer_race")}
        on_edge = edge_walls(p, self.geometry)
        pressures = peak_contact_pressures(p, self.geometry,
                                           {w: v.peak_force_N for w, v in walls.items()}, races,
                                           on_edge)
        return DynamicsResult(
            status=status, message=message, speed_rpm=p.operating.speed * 30 / math.pi,
            load_N=p.operating.radial_load, settle_time_s=settle_time,
            window_start_s=window.start_time, window_end_s=float(self.data.time),
            cage_slip_rate=(cage_slip_ratio(cage_speed, self.ideal_cage_speed)
                            if self.ideal_cage_speed > 0 else float("nan")),
            cage_speed_rpm=cage_speed * 30 / math.pi,
            ideal_cage_speed_rpm=self.ideal_cage_speed * 30 / math.pi, walls=walls,
            losses_W={name: float(e / span) for name, e in zip(L.SOURCES[1:], energy[1:])},
            drive_power_W=float(drive / span), power_balance_error=float(balance),
            steps=steps, wall_time_s=wallclock.perf_counter() - started,
            slip_history=history, timeseries=timeseries,
            guide_radial_clearance_um=self.geometry.guide_radial_clearance * 1e6,
            peak_contact_pressure_MPa={k: v / 1e6 for k, v in pressures.items()},
            validity=contact_validity(p, pressures, on_edge))


class WindowBlocks:
    """The measurement window as whole cage revolutions (blocks), and when it may end.

    After each block the window-mean cage slip and drive power and their standard
    errors are estimated from the block means (batch means: std / sqrt(n) over the n
    blocks). The window ends at the first block from ``shortest`` on at which both are
    known to ``solver.window_slip_error`` and ``solver.window_power_error`` (relative),
    and at ``longest`` blocks whatever they are (docs/MODEL.md section 7).
    """

    def __init__(self, sim: "Simulation", shortest: int, longest: int):
        self.sim = sim
        self.shortest = shortest
        self.longest = max(longest, shortest)
        self.slips: list[float] = []
        self.powers: list[float] = []
        self._mark = self._now()

    def _now(self) -> tuple[float, float, float]:
        sim = self.sim
        return sim.data.time, float(sim.data.qpos[4]), float(sim.energies()[L.E_DRIVE])

    def close_block(self) -> bool:
        """Take the block just run; whether the window ends here."""
        (t0, a0, e0), now = self._mark, self._now()
        self._mark = now
        span = now[0] - t0
        ideal = self.sim.ideal_cage_speed
        self.slips.append(cage_slip_ratio((now[1] - a0) / span, ideal) if ideal > 0
                          else math.nan)
        self.powers.append((now[2] - e0) / span)
        n = len(self.slips)
        if n >= self.longest:
            return True
        if n < self.shortest:
            return False
        slip_error, power_error = self._standard_errors()
        s = self.sim.params.solver
        return slip_error <= s.window_slip_error and power_error <= s.window_power_error

    def _standard_errors(self) -> tuple[float, float]:
        n = len(self.slips)
        if n < 2:
            return math.nan, math.nan
        slip = float(np.std(self.slips, ddof=1)) / math.sqrt(n)
        mean_power = abs(float(np.mean(self.powers)))
        power = (float(np.std(self.powers, ddof=1)) / math.sqrt(n) / mean_power
                 if mean_power > 0 else math.inf)
        return slip, power

    def errors(self) -> dict[str, float]:
        """The window's block count and its standard errors, as DynamicsResult fields."""
        slip, power = self._standard_errors()
        return {"window_revolutions": len(self.slips), "cage_slip_stderr": slip,
                "drive_power_stderr": power}


def simulate(params: BearingParameters, duration: float | None = None,
             progress: Progress | None = None, start: StartState | None = None
             ) -> tuple[DynamicsResult, StartState]:
    """Run ``params``'s operating point; return the result and the final state."""
    sim = Simulation(params)
    if start is not None:
        sim.set_start(start)
    result = sim.run(duration, progress)
    return result, sim.current_state()
