"""The kernel's on-disk cache (bearing_mj.dynamics.kernel_cache): keyed on the source of
the whole package, so that a change to a contact law the kernel inlines compiles afresh;
off on request or where it cannot be written; and a kernel loaded from it computes what
the freshly compiled one does."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from bearing_mj.dynamics import kernel_cache


def test_the_hash_follows_every_module_of_the_package(tmp_path, monkeypatch):
    package = tmp_path / "bearing_mj"
    shutil.copytree(kernel_cache.PACKAGE, package,
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    monkeypatch.setattr(kernel_cache, "PACKAGE", package)
    before = kernel_cache.source_hash()
    assert kernel_cache.source_hash() == before            # deterministic
    law = package / "contact" / "starvation.py"            # a law the kernel inlines
    law.write_text(law.read_text() + "\n# a change\n")
    changed = kernel_cache.source_hash()
    assert changed != before
    (package / "contact" / "new_law.py").write_text("X = 1\n")   # a new module too
    assert kernel_cache.source_hash() != changed


def test_off_and_unwritable_mean_no_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("BEARING_MJ_CACHE_DIR", "off")
    assert kernel_cache.cache_directory() is None
    blocked = tmp_path / "file"
    blocked.write_text("not a directory")
    monkeypatch.setenv("BEARING_MJ_CACHE_DIR", str(blocked))
    assert kernel_cache.cache_directory() is None
    monkeypatch.setenv("BEARING_MJ_CACHE_DIR", str(tmp_path / "cache"))
    directory = kernel_cache.cache_directory()
    assert directory == tmp_path / "cache" / "numba" / kernel_cache.source_hash()
    assert directory.is_dir()


RUN = """
import json, time
import numpy as np
from bearing_mj import DEFAULT_PARAMETERS
from bearing_mj.params import load_parameters
from bearing_mj.dynamics import Simulation
sim = Simulation(load_parameters(DEFAULT_PARAMETERS))
t = time.perf_counter()
sim.step(50)
print(json.dumps({"first_steps_s": time.perf_counter() - t,
                  "qpos": sim.data.qpos.tolist(), "qvel": sim.data.qvel.tolist()}))
"""


def run_in_process(cache: Path) -> dict:
    env = {"BEARING_MJ_CACHE_DIR": str(cache), "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", RUN], capture_output=True, text=True,
                         env=env, timeout=600)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_a_kernel_loaded_from_the_cache_computes_what_a_fresh_compile_does(tmp_path):
    fresh = run_in_process(tmp_path / "cache")      # compiles and writes the cache
    assert any((tmp_path / "cache" / "numba").rglob("*.nbi"))
    loaded = run_in_process(tmp_path / "cache")     # loads it
    assert loaded["qpos"] == fresh["qpos"] and loaded["qvel"] == fresh["qvel"]  # bit for bit
    assert loaded["first_steps_s"] < fresh["first_steps_s"] / 3
