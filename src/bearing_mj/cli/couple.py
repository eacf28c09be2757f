"""``bearing-mj couple``: one operating point with and without thermal-mechanical coupling.

Ctrl-C (or SIGTERM) keeps what was computed: the dynamics run in progress goes to
``uncoupled/`` (the first run) or ``coupled/`` (a later one) with status "interrupted",
and ``summary.json`` says "interrupted", the simulated time reached, the iterations done
and their log lines; the command exits with 130. (Runs finished before the one in
progress are not kept: the coupled solve returns them only at its end.)
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import click

from ..coupling import couple
from ..coupling.heat_balance import VALID
from ..coupling.results import COUPLED, SUMMARY_FILE, UNCOUPLED
from ..dynamics import DynamicsResult
from ..dynamics.validity import combine_validity
from ..thermal import ClearanceClosedError
from .exit_codes import (EXIT_INTERRUPTED, EXIT_SEIZED, sigterm_as_interrupt,
                         status_exit_code)
from .progress import progress_bar
from .simulate import checked_inputs, mujoco_log_in, without_detail


def run_coupled(params_file: Path, speed_rpm: float | None, load_n: float | None,
                duration_s: float | None, out: Path, rerun_path: Path | None = None,
                rerun_pose_rate_hz: float | None = None, settings: tuple[str, ...] = (),
                quiet: bool = False) -> int:
    params, recording = checked_inputs(params_file, settings, speed_rpm, load_n, duration_s,
                                       out, rerun_path, rerun_pose_rate_hz)
    reached = {"iteration": 0, "simulated_s": 0.0}
    lines: list[str] = []
    try:
        with sigterm_as_interrupt(), mujoco_log_in(out), progress_bar(quiet) as bar:
            def progress(iteration: int, change: float | None, simulated: float, phase: str,
                         slip: float) -> None:
                reached.update(iteration=iteration, simulated_s=simulated)
                largest = "" if change is None else f", largest dT {change:.3g} K"
                bar.show(simulated, f"iteration {iteration}{largest}: {phase}",
                         f"slip {slip:.3f}")

            def log(line: str) -> None:
                lines.append(line)
                bar.write(line)

            result = couple(params, duration=duration_s, log=log,
                            detail=rerun_path is not None, progress=progress)
    except ClearanceClosedError as exc:  # the fits and the rotation alone close it
        click.echo(f"error: the bearing seizes before any heat: {exc}", err=True)
        return EXIT_SEIZED
    except KeyboardInterrupt as stop:
        return save_interrupted(out, getattr(stop, "result", None), reached, lines)
    dataclasses.replace(result, uncoupled=without_detail(result.uncoupled),
                        coupled=without_detail(result.coupled)).save(out)
    click.echo(result.text())
    click.echo(f"wrote {out / 'summary.json'} and the dynamics results in {out}/coupled, "
               f"{out}/uncoupled")
    if rerun_path is not None:
        from ..mjcf import build_model
        from ..recording import record_coupled

        record_coupled(build_model(params), result, rerun_path, **recording)
        click.echo(f"wrote {rerun_path} (open it with: rerun {rerun_path})")
    validity = combine_validity(result.thermal.get("validity", VALID), result.coupled.validity)
    if validity != VALID:
        click.echo(f"warning: {validity}; this result is outside the model's range", err=True)
    if result.status == "seized":
        click.echo(f"warning: the bearing seizes: {result.message}", err=True)
    return status_exit_code(result.status)


def save_interrupted(out: Path, run: DynamicsResult | None, reached: dict[str, float],
                     lines: list[str]) -> int:
    """Write what an interrupted coupled solve had: the dynamics run in progress (if the
    interrupt came during one) and a summary; one line on stderr; EXIT_INTERRUPTED."""
    iteration = int(reached["iteration"])
    folder = None
    if run is not None:
        folder = UNCOUPLED if iteration == 0 else COUPLED
        without_detail(run).save(out / folder)
    summary = {"status": "interrupted",
               "message": (f"interrupted (Ctrl-C) after {iteration} coupling iterations, at "
                           f"{reached['simulated_s']:.6f} s of simulated time"),
               "simulated_time_s": reached["simulated_s"], "iterations": iteration,
               "interrupted_run": folder, "iteration_log": lines}
    tmp = out / (SUMMARY_FILE + ".tmp")
    tmp.write_text(json.dumps(summary, indent=2))
    tmp.replace(out / SUMMARY_FILE)
    where = f"{out / SUMMARY_FILE}" + (f" and {out / folder}" if folder else "")
    click.echo(f"interrupted after {iteration} coupling iterations, at "
               f"{reached['simulated_s']:.6f} s simulated: what was computed is in {where}",
               err=True)
    return EXIT_INTERRUPTED
