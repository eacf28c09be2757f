"""Shared fixtures: the default parameter set, edited copies of its TOML file, sweep files;
and the order the two test processes compile in (the install's tests first, the checkout's
kernel compiled by one process while the others wait for it).

A suite started in the background by a shell without job control (``scripts/test.sh &``)
inherits SIGINT ignored, and so would every command the interrupt tests start: Python's
own Ctrl-C handler is put back, so that those tests test the code, not how the suite
was launched."""

from __future__ import annotations

import fcntl
import signal
import tomllib
from pathlib import Path
from typing import Any

import pytest
import tomli_w

from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.params import BearingParameters, load_parameters

from tests.helpers import DELETE, edited_table
from tests.installed import install, kernel_run

if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def default_params() -> BearingParameters:
    """The paper's bearing as models/paper_v_pocket.toml gives it, not mounted: the set a
    run simulates is :func:`bearing_mj.dynamics.simulation.mounted` of it (its fits and
    the cage's growth by its rotation at room temperature)."""
    return load_parameters(DEFAULT_PARAMETERS)


@pytest.fixture(scope="session")
def default_table() -> dict[str, Any]:
    return tomllib.loads(DEFAULT_PARAMETERS.read_text())


@pytest.fixture
def params_file(tmp_path: Path, default_table: dict[str, Any]):
    """Write the default TOML with changes, return the file's path."""

    def write(changes: dict[str, Any] | None = None, name: str = "edited.toml") -> Path:
        path = tmp_path / name
        path.write_text(tomli_w.dumps(edited_table(default_table, changes or {})))
        return path

    return write


#: The file whose tests build and compile the install (tests/installed.py).
INSTALL_TESTS = "test_install.py"


def pytest_collection_modifyitems(items) -> None:
    """The install's tests first, then the files with the most tests (the order
    scripts/test.sh's ``--no-loadscope-reorder`` hands the files out in): the first
    process builds the wheel and compiles the install's kernel while the second compiles
    the checkout's."""
    count: dict = {}
    for item in items:
        count[item.path] = count.get(item.path, 0) + 1
    items.sort(key=lambda item: (item.path.name != INSTALL_TESTS, -count[item.path]))


#: Whether this test process has loaded the checkout's kernel.
_kernel_loaded = False


@pytest.fixture(autouse=True)
def kernel_compiled_once(request, worker_id, tmp_path_factory) -> None:
    """In a run of several test processes, each loads the checkout's kernel before its first
    test (an install test excepted) under a lock the processes share: the first compiles it
    into the kernel cache (minutes of CPU on a fresh checkout), the others wait and load it,
    instead of each compiling the same kernel at once."""
    global _kernel_loaded
    if _kernel_loaded or worker_id == "master" or request.node.path.name == INSTALL_TESTS:
        return
    from bearing_mj.dynamics import Simulation

    lock = tmp_path_factory.getbasetemp().parent / "kernel.lock"
    with lock.open("a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            Simulation(request.getfixturevalue("default_params"),
                       bearing=request.getfixturevalue("default_bearing")).step(1)
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
    _kernel_loaded = True


@pytest.fixture(scope="session")
def installed(tmp_path_factory) -> dict[str, Any]:
    """The checkout's wheel installed into a fresh venv (tests/installed.py), and its first
    kernel run, which compiled the kernel into the install's own cache."""
    paths = install(tmp_path_factory.mktemp("install"))
    return paths | {"fresh_kernel_run": kernel_run(paths)}


@pytest.fixture(scope="session")
def default_bearing(default_params):
    """The model a run of the default set simulates, mounted at room temperature
    (``Simulation(default_params).bearing``), built once."""
    from bearing_mj.dynamics.simulation import mounted
    from bearing_mj.mjcf import build_model

    return build_model(mounted(default_params, "room_temperature"))


@pytest.fixture
def write_sweep(tmp_path: Path):
    """Write a sweep table as ``tmp_path/<name>.toml``; return its path."""

    def write(table: dict[str, Any], name: str = "sweep") -> Path:
        path = tmp_path / f"{name}.toml"
        path.write_text(tomli_w.dumps(table))
        return path

    return write
