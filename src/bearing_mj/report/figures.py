"""Paper-style figures of a sweep (Huang et al., Figs. 8-10), drawn headless with Agg.

Each function takes the sweep's curves (see :mod:`.curves`) and returns a matplotlib
:class:`~matplotlib.figure.Figure`, or None when the sweep has no data for it (the
summary says why). No pyplot: figures are made and saved without a display. The
figures drawn from the points' time series (Figs. 11-12, the cage orbits) are in
:mod:`.timeseries_figures`.
"""

from __future__ import annotations

import textwrap
from pathlib import Path
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..geometry.pocket import WALLS
from .bands import band_note, fill_band
from .curves import Curve

WALL_COLOURS = {"a": "tab:red", "b": "tab:blue", "c": "tab:orange", "d": "tab:green"}
TEMPERATURE_NODES = (("outer_race", "outer raceway"), ("inner_race", "inner raceway"),
                     ("roller", "roller"), ("wall_a", "pocket wall a"),
                     ("wall_b", "pocket wall b"), ("wall_c", "pocket wall c"),
                     ("wall_d", "pocket wall d"))
DEFORMATION_PARTS = (("outer_raceway", "outer raceway"), ("inner_raceway", "inner raceway"),
                     ("roller", "roller (radius)"), ("wall_a", "pocket wall a"),
                     ("wall_b", "pocket wall b"), ("wall_c", "pocket wall c"),
                     ("wall_d", "pocket wall d"))
AXIS_LABELS = {"speed_rpm": "inner ring speed (r/min)", "load_N": "radial load (N)"}
NODE_STYLE = {"outer_race": ("k", "-", "s"), "inner_race": ("0.45", "-", "D"),
              "roller": ("tab:purple", "-", "^"), "outer_raceway": ("k", "-", "s"),
              "inner_raceway": ("0.45", "-", "D")}
DPI = 150
#: The cage slip rate is a fraction everywhere: on the command line, in the summaries and
#: on every axis.
SLIP_LABEL = "cage slip rate (-)"
#: Width of one character of a title, in units of its font size (a generous mean).
CHAR_WIDTH = 0.56


def _figure(ncols: int, nrows: int = 1, width: float = 5.2, height: float = 4.0) -> Figure:
    fig = Figure(figsize=(width * ncols, height * nrows), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def suptitle(fig: Figure, text: str, fontsize: float = 12.0) -> None:
    """The figure's title, each of its lines wrapped to the figure's width.

    Parameters
    ----------
    fig : Figure
        The figure.
    text : str
        The title; its own line breaks are kept.
    fontsize : float
        Font size (in points, matplotlib's font unit).
    """
    width = int(fig.get_figwidth() * 72 / (CHAR_WIDTH * fontsize))
    lines = [textwrap.fill(line, width) for line in text.split("\n")]
    fig.suptitle("\n".join(lines), fontsize=fontsize)


def save(fig: Figure, path: Path, metadata: dict[str, str] | None = None) -> Path:
    """Save ``fig`` as PNG at :data:`DPI` (atomically), with PNG text ``metadata``.

    Parameters
    ----------
    fig : Figure
        The figure.
    path : Path
        The PNG file, replaced whole.
    metadata : dict of str to str, optional
        PNG text chunks (key -> text).

    Returns
    -------
    Path
        ``path``.
    """
    tmp = path.with_name(path.stem + ".tmp.png")
    fig.savefig(tmp, dpi=DPI, metadata=metadata)
    tmp.replace(path)
    return path


def _panels(speed: Curve | None, load: Curve | None) -> list[tuple[str, Curve]]:
    return [(letter, c) for letter, c in zip("ab", [c for c in (speed, load) if c is not None])]


def _style(ax, curve: Curve, ylabel: str, letter: str) -> None:
    ax.set_xlabel(AXIS_LABELS[curve.variable])
    ax.set_ylabel(ylabel)
    ax.set_title(f"({letter}) {curve.fixed_text()}", fontsize=10)
    ax.grid(True, alpha=0.3)


def node_figure(speed: Curve | None, load: Curve | None, prefix: str,
                parts: tuple[tuple[str, str], ...], ylabel: str, title: str) -> Figure | None:
    """Coupled-solution values of nodes (temperatures, deformations) along the curves.

    Parameters
    ----------
    speed, load : Curve or None
        The speed curve and the load curve (either may be missing); one panel each.
    prefix : str
        ``"temperature_"`` (columns ``temperature_<key>_C``) or ``"deformation_"``
        (columns ``deformation_<key>_um``).
    parts : tuple of (str, str)
        (key, legend label) of each node drawn.
    ylabel, title : str
        The y-axis label and the figure's title.

    Returns
    -------
    Figure or None
        None when neither curve has a coupled point.
    """
    panels = [(k, c) for k, c in _panels(speed, load) if c.has_coupled]
    if not panels:
        return None
    fig = _figure(len(panels))
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (letter, curve) in zip(axes, panels):
        for key, label in parts:
            column = f"{prefix}{key}{'_C' if prefix == 'temperature_' else '_um'}"
            y = curve.with_coupling(column)
            if np.all(np.isnan(y)):
                continue
            colour, line, marker = NODE_STYLE.get(
                key, (WALL_COLOURS.get(key[-1], "tab:gray"), "--", "o"))
            ax.plot(curve.x, y, color=colour, ls=line, marker=marker, ms=4, label=label)
            fill_band(ax, curve, column, True, colour)
        _style(ax, curve, ylabel, letter)
    axes[0].legend(fontsize=8)
    suptitle(fig, title + band_note([c for _, c in panels]))
    return fig


def temperature_figure(speed: Curve | None, load: Curve | None) -> Figure | None:
    """Fig. 8: component temperatures against speed and load (coupled solution).

    Parameters
    ----------
    speed, load : Curve or None
        The speed curve and the load curve (either may be missing).

    Returns
    -------
    Figure or None
        None when neither curve has a coupled point.
    """
    return node_figure(speed, load, "temperature_", TEMPERATURE_NODES, "temperature (°C)",
                       "Temperatures of the bearing components (thermal-mechanical coupling)")


def deformation_figure(speed: Curve | None, load: Curve | None) -> Figure | None:
    """Fig. 9: thermal deformations against speed and load (coupled solution).

    Parameters
    ----------
    speed, load : Curve or None
        The speed curve and the load curve (either may be missing).

    Returns
    -------
    Figure or None
        None when neither curve has a coupled point.
    """
    return node_figure(speed, load, "deformation_", DEFORMATION_PARTS,
                       "thermal deformation (µm)",
                       "Thermal deformation of the bearing components (radial growth; "
                       "pocket walls along their normals)")


def slip_figure(speed_curves: list[Curve], load_curves: list[Curve]) -> Figure | None:
    """Fig. 10: cage slip rate against speed and load, with and without coupling.

    Parameters
    ----------
    speed_curves, load_curves : list of Curve
        Every curve along speed and every curve along load; each group is one column.

    Returns
    -------
    Figure or None
        None when there is no curve.
    """
    panels = [(letter, group) for letter, group in
              zip("ab", [g for g in (speed_curves, load_curves) if g])]
    if not panels:
        return None
    fig = _figure(len(panels))
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (letter, group) in zip(axes, panels):
        for i, curve in enumerate(group):
            extra = _extra_label(curve)
            colour = f"C{i}"
            without = curve.without_coupling("cage_slip_rate")
            if not np.all(np.isnan(without)):
                ax.plot(curve.x, without, color=colour, ls="--", marker="o", mfc="white", ms=5,
                        label="without coupling" + extra)
                fill_band(ax, curve, "cage_slip_rate", False, colour)
            if curve.has_coupled:
                ax.plot(curve.x, curve.with_coupling("cage_slip_rate"), color=colour,
                        ls="-", marker="o", ms=5, label="with coupling" + extra)
                fill_band(ax, curve, "cage_slip_rate", True, colour)
        _style(ax, group[0], SLIP_LABEL, letter)
        if len(group) > 1:
            ax.set_title(f"({letter}) {_fixed_without_others(group[0])}", fontsize=10)
        ax.legend(fontsize=8)
    suptitle(fig, "Cage slip rate with and without thermal-mechanical coupling"
                 + band_note([c for _, group in panels for c in group]))
    return fig


def collision_figure(speed: Curve | None, load: Curve | None) -> Figure | None:
    """Peak roller-pocket force and collision frequency per wall along the curves.

    Parameters
    ----------
    speed, load : Curve or None
        The speed curve and the load curve (either may be missing); one column each.

    Returns
    -------
    Figure or None
        None without a curve.
    """
    panels = _panels(speed, load)
    if not panels:
        return None
    fig = _figure(len(panels), nrows=2, height=3.6)
    axes = fig.subplots(2, len(panels), squeeze=False)
    for col, (letter, curve) in enumerate(panels):
        for row, (quantity, ylabel) in enumerate((("peak_force_N", "peak pocket-wall force (N)"),
                                                  ("collision_frequency_Hz",
                                                   "collision frequency (Hz)"))):
            ax = axes[row][col]
            for w in WALLS:
                column = f"wall_{w}_{quantity}"
                without = curve.without_coupling(column)
                if not np.all(np.isnan(without)):
                    ax.plot(curve.x, without, color=WALL_COLOURS[w], ls="--", marker="o",
                            mfc="white", ms=4, label=f"wall {w}, without coupling")
                    fill_band(ax, curve, column, False, WALL_COLOURS[w])
                if curve.has_coupled:
                    ax.plot(curve.x, curve.with_coupling(column), color=WALL_COLOURS[w],
                            ls="-", marker="o", ms=4, label=f"wall {w}, with coupling")
                    fill_band(ax, curve, column, True, WALL_COLOURS[w])
            _style(ax, curve, ylabel, letter if row == 0 else chr(ord(letter) + 2))
    axes[0][0].legend(fontsize=7, ncol=2)
    suptitle(fig, "Roller-pocket collisions over the measurement window, all pockets"
                 + band_note([c for _, c in panels]))
    return fig


def _extra_label(curve: Curve) -> str:
    others = [(k, v) for k, v in curve.fixed.items() if k not in ("speed_rpm", "load_N")]
    return "".join(f", {k} = {v}" for k, v in others)


def _fixed_without_others(curve: Curve) -> str:
    return Curve(curve.variable, {k: v for k, v in curve.fixed.items()
                                  if k in ("speed_rpm", "load_N")}).fixed_text()


def cage_stability_figure(speed_curves: list[Curve], load_curves: list[Curve]
                          ) -> Figure | None:
    """Whirl ratio and stability index against speed and load, with and without coupling.

    Parameters
    ----------
    speed_curves, load_curves : list of Curve
        Every curve along speed and every curve along load; each group is one column.

    Returns
    -------
    Figure or None
        None when there is no curve.
    """
    groups = [g for g in (speed_curves, load_curves) if g]
    if not groups:
        return None
    fig = _figure(len(groups), nrows=2, height=3.6)
    axes = fig.subplots(2, len(groups), squeeze=False)
    quantities = (("cage_whirl_ratio", "whirl speed / cage speed (-)"),
                  ("cage_stability_index", "cage stability index (-)"))
    for col, group in enumerate(groups):
        for row, (column, ylabel) in enumerate(quantities):
            ax = axes[row][col]
            for i, curve in enumerate(group):
                extra = _extra_label(curve)
                without = curve.without_coupling(column)
                if not np.all(np.isnan(without)):
                    ax.plot(curve.x, without, color=f"C{i}", ls="--", marker="o", mfc="white",
                            ms=5, label="without coupling" + extra)
                if curve.has_coupled:
                    ax.plot(curve.x, curve.with_coupling(column), color=f"C{i}", ls="-",
                            marker="o", ms=5, label="with coupling" + extra)
            _style(ax, group[0], ylabel, "abcd"[row * len(groups) + col])
            ax.set_title(f"({'abcd'[row * len(groups) + col]}) "
                         f"{_fixed_without_others(group[0])}", fontsize=10)
        if axes[0][col].get_legend_handles_labels()[0]:   # no curve: no legend
            axes[0][col].legend(fontsize=7)
    suptitle(fig, "Cage whirl ratio and stability index")
    return fig
