"""Fig. 3a-d of the paper: the ensemble migration velocity u_z versus a swept parameter.

One panel per sweep folder (`capsflow sweep`, analysed with `capsflow analyze`): the mean over the
point's completed realisations with its standard error (filled, joined) and the median with the
quartiles as bars (open). The x axis is the swept key (forcing.amplitude -> A, capsule.bond_number ->
Bo, capsule.aspect_ratio -> a1/a2, forcing.tau -> tau); a sweep over two keys (the paper's Fig. 3d:
tau for A = 2, 5, 10) gives one curve per value of the other key, forcing.amplitude by default.
Keys swept in lockstep with the x key ([together] in the sweep file) label no curve.
"""
import pathlib

import numpy as np

from . import run_data
from .style import AMPLITUDE_COLOURS, parameter_label, plt, save_figure

PANEL_LETTERS = {"forcing.amplitude": "a", "capsule.bond_number": "b",
                 "capsule.aspect_ratio": "c", "forcing.tau": "d"}


def choose_keys(keys, x_key=None):
    """(x key, other keys): the given x key, the only key, else the last of the paper's Fig. 3
    parameters other than the amplitude (so Fig. 3d's tau, or the Bond number that a time step
    follows), else the amplitude, else the last key."""
    keys = list(keys)
    if x_key:
        if x_key not in keys:
            raise ValueError(f"swept keys are {', '.join(keys)}; '{x_key}' is not one of them")
    elif len(keys) == 1:
        x_key = keys[0]
    else:
        panels = [k for k in keys if k in PANEL_LETTERS and k != "forcing.amplitude"]
        x_key = panels[-1] if panels else ("forcing.amplitude" if "forcing.amplitude" in keys else keys[-1])
    return x_key, [k for k in keys if k != x_key]


def _follows(points, x_key, key):
    """True when key has one value per value of x_key (a [together] partner such as the time step
    that goes with each Bond number): it then labels no curve of its own."""
    seen = {}
    for p in points:
        if seen.setdefault(p["parameters"][x_key], p["parameters"][key]) != p["parameters"][key]:
            return False
    return True


def sweep_curves(sweep_dir, x_key=None, component="u_z", window=None):
    """Per curve (one per value of the non-x keys): x and the point statistics, sorted by x."""
    points = run_data.read_sweep(sweep_dir, window)
    if not points:
        raise ValueError(f"{sweep_dir}: sweep without points")
    x_key, other_keys = choose_keys(points[0]["parameters"], x_key)
    group_keys = [k for k in other_keys if not _follows(points, x_key, k)]
    groups = {}
    for p in points:
        stats = p["ensemble"]["statistics"].get(component)
        if not stats:
            continue
        group = tuple(run_data.parameter_value(p["parameters"][k]) for k in group_keys)
        groups.setdefault(group, []).append((run_data.parameter_value(p["parameters"][x_key]), stats))
    curves = []
    for group, rows in sorted(groups.items()):
        rows.sort(key=lambda r: r[0])
        curve = {"group": dict(zip(group_keys, group)), "x": np.array([r[0] for r in rows])}
        for name in ("mean", "standard_error", "median", "q1", "q3", "n"):
            curve[name] = np.array([r[1][name] for r in rows], float)
        curves.append(curve)
    if not curves:
        raise ValueError(f"{sweep_dir}: no point has {component} statistics (run capsflow analyze?)")
    return {"sweep": str(sweep_dir), "x_key": x_key, "group_keys": group_keys, "curves": curves}


def _curve_label(curve):
    if not curve["group"]:
        return None
    return ", ".join(f"{parameter_label(k)} = {v:g}" for k, v in curve["group"].items())


def _curve_colour(curve, i):
    amplitude = curve["group"].get("forcing.amplitude")
    return AMPLITUDE_COLOURS.get(amplitude, f"C{i}") if amplitude is not None else f"C{i}"


def draw_panel(ax, panel, component="u_z", logx=None):
    x_all = np.concatenate([c["x"] for c in panel["curves"]])
    if logx is None:
        logx = bool(np.all(x_all > 0) and x_all.max() >= 20 * x_all.min())
    for i, curve in enumerate(panel["curves"]):
        colour = _curve_colour(curve, i)
        label = _curve_label(curve)
        ax.errorbar(curve["x"], curve["mean"], yerr=curve["standard_error"], fmt="o-", color=colour,
                    ms=5, capsize=3, label=(label + ": " if label else "") + "mean $\\pm$ s.e.")
        ax.errorbar(curve["x"], curve["median"],
                    yerr=[curve["median"] - curve["q1"], curve["q3"] - curve["median"]], fmt="s",
                    mfc="none", color=colour, ms=5, capsize=2, elinewidth=0.8, alpha=0.7,
                    label=(label + ": " if label else "") + "median, quartiles")
    if logx:
        ax.set_xscale("log")
    ax.axhline(0.0, color="0.7", lw=0.8, zorder=0)
    ax.set_xlabel(parameter_label(panel["x_key"]))
    ax.set_ylabel(f"${component}^*$")
    n = int(min(c["n"].min() for c in panel["curves"]))
    letter = PANEL_LETTERS.get(panel["x_key"], "")
    ax.set_title(f"({letter}) {pathlib.Path(panel['sweep']).name}: >= {n} realisations per point"
                 if letter else f"{pathlib.Path(panel['sweep']).name}", fontsize=8)
    ax.legend(fontsize=7)


def plot_fig3(sweep_dirs, out_prefix, x_key=None, component="u_z", window=None, logx=None):
    if isinstance(sweep_dirs, (str, pathlib.Path)):
        sweep_dirs = [sweep_dirs]
    panels = [sweep_curves(d, x_key, component, window) for d in sweep_dirs]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 3.8), squeeze=False)
    for ax, panel in zip(axes[0], panels):
        draw_panel(ax, panel, component, logx)
    fig.tight_layout()
    return {"panels": panels, "files": save_figure(fig, out_prefix)}
