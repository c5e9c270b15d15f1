"""scripts/antithetic_pairs.py on synthetic ensembles: a walk that changes sign between the two
members of a pair cancels in the pair mean, the common drift stays."""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import antithetic_pairs as ap  # noqa: E402


def write(folder, zc, t, status="completed"):
    folder.mkdir(parents=True)
    rows = ["step,t,xc,yc,zc"] + [f"{i},{ti},{0.5 * ti},0,{z}" for i, (ti, z) in enumerate(zip(t, zc))]
    (folder / "trajectory.csv").write_text("\n".join(rows) + "\n")
    if status:
        (folder / "summary.json").write_text(f'{{"status": "{status}"}}')


def test_pair_means_cancel_the_antisymmetric_walk(tmp_path):
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 40.0, 801)
    drift = -2.0e-4
    for k in range(4):
        walk = np.cumsum(rng.normal(0.0, 1e-3, t.size))
        write(tmp_path / "plus" / f"realization_000{k}", drift * t + walk, t)
        write(tmp_path / "minus" / f"realization_000{k}", drift * t - walk, t)
    write(tmp_path / "minus" / "realization_0009", t, t)  # no partner: ignored
    write(tmp_path / "plus" / "realization_0010", t, t, status="diverged")  # not completed: ignored
    write(tmp_path / "minus" / "realization_0010", t, t)
    write(tmp_path / "plus" / "realization_0011", t, t, status=None)  # still running: ignored
    write(tmp_path / "minus" / "realization_0011", t, t)
    write(tmp_path / "null", 1.0e-5 * t, t)
    pairs, (mean, error), (all_mean, all_error) = ap.pair_statistics(
        tmp_path / "plus", tmp_path / "minus", 5.0, 40.0, baseline=tmp_path / "null")
    assert [p[0] for p in pairs] == [f"realization_000{k}" for k in range(4)]
    assert mean[2] == pytest.approx(drift - 1.0e-5, rel=1e-9)
    assert error[2] < 1e-12
    assert all_mean[2] == pytest.approx(drift - 1.0e-5, rel=1e-9)
    assert all_error[2] > 1e-6  # the walk is there in single realisations
    assert abs(mean[0]) < 1e-12  # every folder drifts at 0.5 in x, the baseline too


def test_needs_common_realisations(tmp_path):
    t = np.linspace(0.0, 1.0, 11)
    write(tmp_path / "plus" / "realization_0000", t, t)
    write(tmp_path / "minus" / "realization_0001", t, t)
    with pytest.raises(ValueError, match="no realisation"):
        ap.pair_statistics(tmp_path / "plus", tmp_path / "minus", 0.0, 1.0)
