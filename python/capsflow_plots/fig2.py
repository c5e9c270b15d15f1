"""Fig. 2a and 2c of the paper from capsflow output folders.

- 2a: z_c(t) of several runs or ensembles on one axes (the paper: 3D forcing, A_z = 0 and
  A_y = A_z = 0), each with its least-squares slope over the fit window. An ensemble is drawn as its
  realisations (thin) and their mean (bold); the slope is that of the mean, which equals the mean
  of the realisations' slopes when they share their sample times. With a baseline (an unforced
  run of the same mesh, dt and settings) every curve is z_c - z_c,unforced: at coarse meshes the
  capsule is still settling during the fit window, and the difference removes that drift.
- 2c: one half period of sinusoidal x forcing, alpha = A'_x cos(2 pi t / T): the half period in
  which the sphere moves from the centre to the right (+x) and back, i.e. from an upward zero
  crossing of x_r - x_c (found in the data, after the first period where possible). Red: the actual
  change of z_c and its rate dz_c/dt; blue: the rigid-body V_z of the frozen shape (rigid_vz.csv,
  columns t, vz, in the run folder) and its time integral, so both are compared as displacements per
  quarter period and as velocities.
"""
import pathlib

import numpy as np

from . import run_data
from .style import plt, save_figure


def forcing_label(config):
    """The paper's names for the Fig. 2a cases, from the resolved [forcing] amplitude."""
    amplitude = config.get("forcing", {}).get("amplitude")
    if not amplitude or len(amplitude) != 3:
        return None
    ax, ay, az = (float(a) for a in amplitude)
    if ax == ay == az:
        return f"3D ($A$ = {ax:g})"
    if az == 0 and ax == ay:
        return f"$A_z = 0$ ($A_x = A_y$ = {ax:g})"
    if ay == az == 0:
        return f"$A_y = A_z = 0$ ($A_x$ = {ax:g})"
    return f"$A$ = ({ax:g}, {ay:g}, {az:g})"


def _case_runs(path):
    path = pathlib.Path(path)
    kind = run_data.folder_kind(path)
    if kind == "run":
        return [path]
    if kind == "ensemble":
        runs = [r for r in run_data.realization_dirs(path) if (r / "trajectory.csv").is_file()
                and run_data.read_summary(r).get("status") == "completed"]
        if not runs:
            raise ValueError(f"{path}: no completed realisation")
        return runs
    raise ValueError(f"{path} is a sweep; Fig. 2a takes runs or ensembles")


def mean_z(runs):
    """(t, z_c of each run on t, mean z_c): runs cut to the shortest, others interpolated onto the
    first run's times where their samples differ."""
    trajs = [run_data.read_trajectory(r) for r in runs]
    t_end = min(tr["t"][-1] for tr in trajs)
    t = trajs[0]["t"][trajs[0]["t"] <= t_end]
    zs = np.array([np.interp(t, tr["t"], tr["zc"]) for tr in trajs])
    return t, zs, zs.mean(axis=0)


def plot_fig2a(paths, out_prefix, labels=None, window=None, baseline=None):
    if labels and len(labels) != len(paths):
        raise ValueError(f"{len(labels)} labels for {len(paths)} folders")
    reference = run_data.read_trajectory(pathlib.Path(baseline)) if baseline else None
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    cases = []
    for i, path in enumerate(paths):
        runs = _case_runs(path)
        t, zs, z = mean_z(runs)
        if reference is not None:
            if t[-1] > reference["t"][-1] + 1e-9:
                raise ValueError(f"{baseline} ends at t = {reference['t'][-1]:g}, before {path} ({t[-1]:g})")
            z_ref = np.interp(t, reference["t"], reference["zc"])
            zs, z = zs - z_ref, z - z_ref
        case_window = window or run_data.run_fit_window(runs[0])
        fit = run_data.fit_line(t, z, case_window)
        label = (labels[i] if labels else
                 forcing_label(run_data.read_config(runs[0])) or pathlib.Path(path).name)
        colour = f"C{i}"
        if len(runs) > 1:
            for zr in zs:
                ax.plot(t, zr, color=colour, lw=0.5, alpha=0.3)
        text = label + (f", {len(runs)} runs" if len(runs) > 1 else "")
        if fit:
            text += f": slope {fit[0]:.3g}"
        ax.plot(t, z, color=colour, lw=1.6, label=text)
        if fit:
            ax.plot(t, fit[1] + fit[0] * t, "--", color=colour, lw=0.8)
        cases.append({"label": label, "path": str(path), "runs": len(runs),
                      "slope": fit[0] if fit else None, "window": tuple(case_window)})
    ax.set_xlabel("$t^*$")
    ax.set_ylabel("$z_c^* - z_{c,\\mathrm{unforced}}^*$" if baseline else "$z_c^*$")
    ax.set_title("(a) vertical position under different random forcing", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return {"cases": cases, "baseline": baseline, "files": save_figure(fig, out_prefix)}


def half_period_start(t, displacement, period):
    """The last upward zero crossing of the sphere's x displacement that leaves a full half period
    of data, preferring crossings after the first period (start-up transient)."""
    crossings = []
    for i in np.nonzero((displacement[:-1] < 0) & (displacement[1:] >= 0))[0]:
        s = -displacement[i] / (displacement[i + 1] - displacement[i])
        crossings.append(t[i] + s * (t[i + 1] - t[i]))
    usable = [c for c in crossings if c + 0.5 * period <= t[-1] + 1e-12 * period]
    settled = [c for c in usable if c >= t[0] + period]
    if not (settled or usable):
        raise ValueError("no upward zero crossing of x_r - x_c followed by a half period of data; "
                         "pass t0")
    return (settled or usable)[-1]


def _on_window(t, y, a, b):
    """Samples of y(t) on [a, b], with the end points interpolated."""
    inner = (t > a) & (t < b)
    ts = np.concatenate(([a], t[inner], [b]))
    return ts, np.interp(ts, t, y)


def _cumulative(t, v):
    return np.concatenate(([0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))))


def plot_fig2c(run_dir, out_prefix, t0=None, period=None, rigid_csv=None):
    run_dir = pathlib.Path(run_dir)
    traj = run_data.read_trajectory(run_dir)
    config = run_data.read_config(run_dir)
    forcing = config.get("forcing", {})
    period = period or forcing.get("period")
    if not period:
        raise ValueError(f"{run_dir}: no forcing.period in config.toml; pass the period")
    if forcing and forcing.get("type") not in (None, "sinusoidal"):
        raise ValueError(f"{run_dir}: forcing.type is '{forcing.get('type')}', Fig. 2c needs 'sinusoidal'")
    t = traj["t"]
    displacement = traj["xr"] - traj["xc"]
    t0 = half_period_start(t, displacement, period) if t0 is None else float(t0)
    t_quarter, t_half = t0 + 0.25 * period, t0 + 0.5 * period
    if t0 < t[0] or t_half > t[-1] + 1e-12 * period:
        raise ValueError(f"{run_dir}: half period [{t0:g}, {t_half:g}] outside the data")

    ts, z = _on_window(t, traj["zc"], t0, t_half)
    z_at = lambda s: float(np.interp(s, t, traj["zc"]))  # noqa: E731
    result = {"t0": t0, "period": float(period), "window": (t0, t_half),
              "dz_first_quarter": z_at(t_quarter) - z_at(t0),
              "dz_second_quarter": z_at(t_half) - z_at(t_quarter),
              "rigid_dz_first_quarter": None, "rigid_dz_second_quarter": None}
    _, vz_actual = _on_window(t, np.gradient(traj["zc"], t), t0, t_half)
    phase = (ts - t0) / period

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(5.5, 5.5))
    top.plot(phase, z - z[0], color="tab:red", lw=1.6, label=r"$z_c^*(t) - z_c^*(t_0)$ (simulation)")
    bottom.plot(phase, vz_actual, color="tab:red", lw=1.6, label="$dz_c^*/dt$ (simulation)")
    rigid_csv = pathlib.Path(rigid_csv) if rigid_csv else run_dir / "rigid_vz.csv"
    if rigid_csv.is_file():
        rigid = run_data.read_xy_csv(rigid_csv, ("t", "vz"))
        order = np.argsort(rigid["t"])
        rt, rv = rigid["t"][order], rigid["vz"][order]
        if rt[0] > t0 or rt[-1] < t_half:
            raise ValueError(f"{rigid_csv}: covers [{rt[0]:g}, {rt[-1]:g}], not the half period "
                             f"[{t0:g}, {t_half:g}]")
        rts, rvs = _on_window(rt, rv, t0, t_half)
        rz = _cumulative(rts, rvs)
        rz_quarter = float(np.interp(t_quarter, rts, rz))
        result["rigid_dz_first_quarter"] = rz_quarter
        result["rigid_dz_second_quarter"] = float(rz[-1]) - rz_quarter
        top.plot((rts - t0) / period, rz, color="tab:blue", lw=1.4, ls="--",
                 label=r"$\int V_z^*\,dt$ (rigid body, frozen shape)")
        bottom.plot((rts - t0) / period, rvs, color="tab:blue", lw=1.4, label="$V_z^*$ (rigid body)")
        note = ""
    else:
        note = " (no rigid_vz.csv: rigid-body V_z not shown)"
    ts_d, d = _on_window(t, displacement, t0, t_half)
    twin = top.twinx()
    twin.plot((ts_d - t0) / period, d, color="0.5", lw=0.8, ls=":")
    twin.set_ylabel("$x_r^* - x_c^*$ (dotted)", fontsize=8, color="0.4")
    for ax in (top, bottom):
        ax.axvline(0.25, color="0.6", lw=0.8)
        ax.legend(fontsize=7, loc="best")
    bottom.axhline(0.0, color="0.7", lw=0.8)
    top.set_ylabel("change of $z^*$")
    bottom.set_ylabel("vertical velocity")
    bottom.set_xlabel(f"$(t^* - t_0)/T^*$, $t_0$ = {t0:.4g}, $T^*$ = {period:g}")
    top.set_title(f"(c) {run_dir.name}: half period of sinusoidal x forcing{note}", fontsize=8)
    fig.tight_layout()
    result["files"] = save_figure(fig, out_prefix)
    return result
