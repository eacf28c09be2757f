"""Render the study pages of docs/validation/ (and the README's demo output) from the
stored results, so that no number on them is typed by hand.

    .venv/bin/python scripts/validation_pages.py            # write every page
    .venv/bin/python scripts/validation_pages.py --check    # exit 1 if one is stale

Each page is a Jinja2 template, docs/validation/templates/<page>.md.j2 (files starting
with "_" hold the pieces several pages share). Its numbers are
expressions over the stored results of its study in docs/figures/<study>/: the results
table (results.csv) and the study record (run.toml: the commit the results were computed
at, the command that computes them, the machine, the wall time). The README's demo output
is the stored result of `bearing-mj couple` in docs/figures/demo/, printed by the same
CoupledResult.text() the command prints it with. tests/docs/test_validation_pages.py
renders everything and compares it with the committed files.
"""

from __future__ import annotations

import argparse
import csv
import math
import re
import sys
import tomllib
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any, Callable

import jinja2

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "docs" / "figures"
VALIDATION = ROOT / "docs" / "validation"
TEMPLATES = VALIDATION / "templates"
README = ROOT / "README.md"
#: The README's regions written from a template: (template, marker name).
README_REGIONS = (("readme_demo.md.j2", "demo output"),)


def _value(text: str) -> Any:
    """A results-table cell as Python: bool, float (NaN for nan), str, or None if empty."""
    if text == "":
        return None
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return text


class Row(dict):
    """One row of a results table; its columns are also attributes."""

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


@dataclass(frozen=True)
class Study:
    """The stored results of one study: ``docs/figures/<name>/``; the columns in ``text``
    are kept as written (a sensitivity study's "value" is a label such as "0.10")."""

    name: str
    text: tuple[str, ...] = ("value",)

    @property
    def folder(self) -> Path:
        return FIGURES / self.name

    @property
    def record(self) -> dict[str, Any]:
        return tomllib.loads((self.folder / "run.toml").read_text(encoding="utf-8"))

    @property
    def rows(self) -> list[Row]:
        return _rows(self.folder / "results.csv", self.text)

    def where(self, **match: Any) -> list[Row]:
        """The rows whose columns equal ``match`` (keys with dots as in the table may be
        given with ``__`` for the dot: ``pocket__shape="V"``)."""
        match = {k.replace("__", "."): v for k, v in match.items()}
        return [r for r in self.rows if all(r.get(k) == v for k, v in match.items())]

    def point(self, **match: Any) -> Row:
        """The one row that matches; an error if none or several do."""
        found = self.where(**match)
        if len(found) != 1:
            raise LookupError(f"{self.name}: {len(found)} rows match {match}")
        return found[0]


@cache
def _rows(path: Path, text: tuple[str, ...]) -> list[Row]:
    with path.open(newline="", encoding="utf-8") as f:
        return [Row({k: v if k in text else _value(v) for k, v in row.items()})
                for row in csv.DictReader(f)]


# --- formatting: every number goes through one of these --------------------------------
def fixed(x: float, digits: int = 0) -> str:
    """``x`` with ``digits`` decimals; "–" for a missing or non-finite value."""
    if x is None or not math.isfinite(x):
        return "–"
    return f"{x:.{digits}f}"


def signed(x: float, digits: int = 3) -> str:
    """``x`` with its sign and ``digits`` decimals, the minus as a real minus sign."""
    return f"{x:+.{digits}f}".replace("-", "−")


def span(values, digits: int = 0, unit: str = "") -> str:
    """The range of ``values`` as "low–high" (one value if they agree at ``digits``)."""
    values = [v for v in values if v is not None and math.isfinite(v)]
    low, high = fixed(min(values), digits), fixed(max(values), digits)
    text = low if low == high else f"{low}–{high}"
    return f"{text} {unit}".rstrip()


# --- quantities of a results row (prefix "uncoupled_" for the room-temperature run) ---
WALLS = "abcd"
NODES = ("roller", "inner_race", "outer_race", "wall_a", "wall_b", "wall_c", "wall_d",
         "shaft_1", "shaft_2", "shaft_3", "housing_1", "housing_2", "housing_3", "oil")


def peak_force(row: Row, prefix: str = "") -> float:
    """The largest roller-pocket force over the four wall kinds (N)."""
    return max(row[f"{prefix}wall_{w}_peak_force_N"] for w in WALLS)


def onset_rate(row: Row, prefix: str = "") -> float:
    """Collision onsets a second, summed over the four wall kinds (Hz)."""
    return sum(row[f"{prefix}wall_{w}_collision_frequency_Hz"] for w in WALLS)


def wall_temperature(row: Row, walls: str = WALLS) -> float:
    """The mean temperature of the given pocket-wall nodes (C)."""
    return sum(row[f"temperature_wall_{w}_C"] for w in walls) / len(walls)


def hottest(row: Row) -> float:
    """The hottest node temperature (C); the oil is no node with an infinite flow."""
    return max(row[f"temperature_{n}_C"] for n in NODES
               if row.get(f"temperature_{n}_C") is not None)


def film_temperature(row: Row) -> float:
    """The film temperature of the viscosity, (2 T_r + T_i + T_o)/4 (C)."""
    return (2 * row["temperature_roller_C"] + row["temperature_inner_race_C"]
            + row["temperature_outer_race_C"]) / 4


def short_validity(text: str) -> str:
    """A results table's ``validity`` in a few words: "ok", or what left its law."""
    if text == "ok":
        return "ok"
    parts = []
    if "viscosity law" in text:
        parts.append("viscosity law")
    contacts = text.split("elastic contact law: ")[1] if "elastic contact law: " in text else ""
    parts += [c.replace("pocket wall ", "wall ").replace(" (edge)", " edge")
              for c in contacts.split(", ") if c]
    return ", ".join(parts)


def oil_share(row: Row) -> float:
    """The share of the heat that leaves with the oil (-)."""
    return row["heat_to_oil_W"] / row["total_loss_W"]


def onset_share(rows: list[Row], wall: str) -> float:
    """Wall ``wall``'s share of the collision onsets counted in the coupled windows."""
    total = sum(r[f"wall_{w}_collision_count"] for r in rows for w in WALLS)
    return sum(r[f"wall_{wall}_collision_count"] for r in rows) / total


def onsets_per_pass(row: Row) -> float:
    """Collision onsets per pocket pass: the onset rate over Z pockets times the cage's
    revolutions a second."""
    return onset_rate(row) / (_default().geometry.roller_count * row["cage_speed_rpm"] / 60)


# --- a V row beside its straight-pocket row (pocket_shape) -------------------------
def slip_gain(pair: tuple[Row, Row], prefix: str = "") -> float:
    """How much less the V pocket (pair[0]) slips than the straight one (pair[1])."""
    return pair[1][f"{prefix}cage_slip_rate"] - pair[0][f"{prefix}cage_slip_rate"]


def index_gap(pair: tuple[Row, Row]) -> float:
    """The difference of the two cages' stability indices with coupling."""
    return abs(pair[0]["cage_stability_index"] - pair[1]["cage_stability_index"])


def loss_gap(pair: tuple[Row, Row], prefix: str = "") -> float:
    """The difference of the two total losses, in per cent of the V pocket's."""
    v, straight = pair[0][f"{prefix}total_loss_W"], pair[1][f"{prefix}total_loss_W"]
    return 100 * abs(straight - v) / v


def epicyclic_percent(slip: float) -> float:
    """The cage's speed in per cent of its epicyclic (no-slip) speed."""
    return 100 * (1 - slip)


def kilo(x: float) -> float:
    return x / 1000


def milli(x: float) -> float:
    return x * 1000


def percent(x: float) -> float:
    return 100 * x


@cache
def _default():
    from bearing_mj import DEFAULT_PARAMETERS
    from bearing_mj.params import load_parameters

    return load_parameters(DEFAULT_PARAMETERS)


def running_clearance_um(speed_rpm: float, cold_um: float | None = None) -> float:
    """The default bearing's diametral clearance on its fits, spinning at ``speed_rpm``
    at room temperature (um), as every uncoupled run sees it; ``cold_um`` another cold
    clearance."""
    from bearing_mj.thermal import room_temperature_parameters

    p = _default().replace(**{"operating.speed": speed_rpm * math.pi / 30})
    if cold_um is not None:
        p = p.replace(**{"geometry.diametral_clearance": cold_um * 1e-6})
    return room_temperature_parameters(p).geometry.diametral_clearance * 1e6


def kinematic_viscosity_cSt(temperature_C: float) -> float:
    """The default oil's kinematic viscosity (cSt) by the model's own law."""
    from bearing_mj.contact.viscosity import oil_kinematic_viscosity

    return oil_kinematic_viscosity(_default().lubricant, temperature_C) * 1e6


def palmgren_viscous_moment_Nm(f0: float, viscosity_cSt: float, speed_rpm: float,
                               pitch_diameter_mm: float) -> float:
    """Palmgren's viscous friction moment M_v = 1e-7 f0 (nu n)^(2/3) dm^3 (N mm, nu n >=
    2000; Harris & Kotzalas 2007), in N m."""
    return 1e-7 * f0 * (viscosity_cSt * speed_rpm) ** (2 / 3) * pitch_diameter_mm**3 / 1e3


# --- the uncertainty study: bands and indices of a stage (its sensitivity.csv) --------
def sensitivity(stage: str):
    """The SensitivityResults of a stage of the uncertainty study, from the long-form
    ``sensitivity.csv`` its report stored (the same object ``analyse_sweep`` made)."""
    from bearing_mj.sweep.sensitivity import OutputSensitivity, SensitivityResults

    entries: dict[tuple[str, str], dict[str, Any]] = {}
    with (FIGURES / "uncertainty" / stage / "sensitivity.csv").open(encoding="utf-8") as f:
        for row in csv.DictReader(f):
            e = entries.setdefault((row["point"], row["output"]), {"indices": {}})
            if row["parameter"]:
                e["indices"].setdefault(row["parameter"], {})[row["measure"]] = float(
                    row["value"])
            else:
                e[row["measure"]] = float(row["value"])
    found = [OutputSensitivity(point=p, output=o, samples=int(e.pop("samples")),
                               runs_used=int(e.pop("runs_used")), **e)
             for (p, o), e in entries.items()]
    measures = {m for e in found for v in e.indices.values() for m in v}
    method = "morris" if "mu_star" in measures else "saltelli" if "ST" in measures else "lhs"
    parameters = tuple(dict.fromkeys(k for e in found for k in e.indices))
    return SensitivityResults(method, parameters, (), tuple(found))


def paper_against_bands(result) -> str:
    """The paper's pocket temperatures against a coupled stage's bands (the study's own
    table, :func:`bearing_mj.report.uncertainty.paper_markdown`)."""
    from bearing_mj.report.uncertainty import paper_markdown

    return paper_markdown(result, [])


def status_counts(points: dict[str, int]) -> str:
    """``{"ok": 39, "not_settled": 1}`` as "1 not_settled, 39 ok" (statuses in order)."""
    return ", ".join(f"{n} {status}" for status, n in sorted(points.items()))


def code(text: str) -> str:
    return f"`{text}`"


def figures(name: str) -> str:
    """Links to every figure of a study's folder, from a page in docs/validation/."""
    folder = FIGURES / name
    return ", ".join(f"[{p.name}](../figures/{name}/{p.name})"
                     for p in sorted(folder.glob("*.png")))


def converged_from(rows: list[Row], key: str, columns: tuple[str, ...], bound: float):
    """The smallest ``key`` from which on every row keeps its ``columns`` within
    +-``bound`` (blank cells aside); None if none does."""
    for value in sorted({r[key] for r in rows}):
        if all(abs(r[c]) < bound for r in rows if r[key] >= value for c in columns
               if r[c] is not None):
            return value
    return None


def by_size(rows: list[Row], column: str) -> list[Row]:
    """``rows`` by the size of ``column``, largest first."""
    return sorted(rows, key=lambda r: -abs(r[column]))


def record_header(study: Study) -> str:
    """The block every study page opens with: the commit, the machine, the commands."""
    r = study.record
    cost = ""
    if "wall_time_min" in r:
        workers = f"{r['workers']} worker" + ("s" if r["workers"] != 1 else "")
        cost = f": {r['wall_time_min']:g} min of wall time on {workers}"
    lines = [f"**Study record.** Computed at commit `{r['commit']}` ({r['date']}) on a "
             f"{r['machine']} machine{cost}. Stored results: "
             f"`docs/figures/{study.name}/`.",
             "", "Regenerate the results:", "", "```sh", *r["commands"], "```", "",
             "then this page: `python scripts/validation_pages.py`."]
    return "\n".join(lines)


@cache
def demo_result():
    """The stored result of the demo's coupled solve (a CoupledResult)."""
    from bearing_mj.coupling import CoupledResult

    return CoupledResult.load(FIGURES / "demo" / "result", timeseries=False)


def demo_text() -> str:
    """The README's demo output: the stored coupled result as ``bearing-mj couple``
    prints it, with the line naming the folders it wrote."""
    return (demo_result().text() + "\nwrote runs/demo/result/summary.json and the dynamics "
            "results in runs/demo/result/coupled, runs/demo/result/uncoupled")


def environment() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES),
                             undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
                             trim_blocks=True, lstrip_blocks=True)
    quantities: dict[str, Callable[..., Any]] = {
        f.__name__: f for f in (
            fixed, signed, span, peak_force, onset_rate, wall_temperature, hottest,
            film_temperature, short_validity, oil_share, onset_share, onsets_per_pass,
            slip_gain, index_gap, loss_gap, epicyclic_percent, kilo, milli, percent,
            running_clearance_um, kinematic_viscosity_cSt, status_counts, code, figures,
            palmgren_viscous_moment_Nm)}
    env.globals.update(quantities, study=Study, record_header=record_header,
                       sensitivity=sensitivity, paper_against_bands=paper_against_bands,
                       demo_text=demo_text, demo_result=demo_result, converged_from=converged_from,
                       by_size=by_size,
                       max=max, min=min,
                       sum=sum, abs=abs, round=round)
    env.filters.update(quantities)   # also for map("peak_force", "uncoupled_")
    env.tests["containing"] = lambda text, part: part in text
    env.tests["striking"] = lambda row: onset_rate(row) > 0.0   # rollers strike walls
    env.tests["struck_hard"] = lambda row: peak_force(row) > 100.0   # N, with coupling
    return env


def pages() -> dict[Path, str]:
    """Every generated file and its text: the study pages and the README."""
    env = environment()
    out = {VALIDATION / t.name.removesuffix(".j2"): env.get_template(t.name).render()
           for t in sorted(TEMPLATES.glob("*.md.j2")) if not t.name.startswith(("readme_", "_"))}
    readme = README.read_text(encoding="utf-8")
    for template, marker in README_REGIONS:
        readme = replace_region(readme, marker, env.get_template(template).render())
    out[README] = readme
    return out


def replace_region(text: str, marker: str, body: str) -> str:
    """``text`` with the lines between ``<!-- BEGIN marker ... -->`` and
    ``<!-- END marker -->`` replaced by ``body``."""
    pattern = re.compile(rf"(<!-- BEGIN {re.escape(marker)}[^\n]*-->\n).*?(<!-- END "
                         rf"{re.escape(marker)} -->)", re.S)
    if not pattern.search(text):
        raise LookupError(f"no region '{marker}' in the README")
    return pattern.sub(lambda m: m.group(1) + body.rstrip("\n") + "\n" + m.group(2), text)


def new_record(study: str, commands: list[str], **fields: Any) -> dict[str, Any]:
    """The study record of a run made now: the commit checked out, today, this kind of
    machine, the commands that reproduce it, and ``fields`` (wall time, workers, ...)."""
    import os
    import subprocess
    from datetime import date

    commit = subprocess.run(["git", "rev-parse", "--short=7", "HEAD"], cwd=ROOT,
                            capture_output=True, text=True).stdout.strip()
    machine = f"{os.cpu_count()}-core {os.uname().machine} {os.uname().sysname}"
    return {"study": study, "commit": commit, "date": date.today().isoformat(),
            "machine": machine, **fields, "commands": commands}


def write_record(folder: Path, record: dict[str, Any]) -> None:
    """Store a study record as ``folder/run.toml``."""
    import tomli_w

    folder.mkdir(parents=True, exist_ok=True)
    (folder / "run.toml").write_bytes(tomli_w.dumps(record).encode())


def write_pages() -> list[Path]:
    """Write every generated file that differs from its rendering; return those."""
    written = []
    for path, text in pages().items():
        if not path.is_file() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
            written.append(path)
    return written


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if a file differs from its rendering")
    args = parser.parse_args()
    if not args.check:
        for path in write_pages():
            print(f"wrote {path.relative_to(ROOT)}")
        return 0
    stale = [path for path, text in pages().items()
             if not path.is_file() or path.read_text(encoding="utf-8") != text]
    for path in stale:
        print(f"stale {path.relative_to(ROOT)}")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
