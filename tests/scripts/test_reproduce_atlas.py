"""scripts/reproduce_atlas.py's scoring on synthetic numbers: the paired ratio cancels the noise
two choices share, and the stroke-order test is the paper's Fig. 2c reading."""
import math
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import reproduce_atlas as atlas  # noqa: E402


def test_paired_ratio_of_proportional_responses_is_exact():
    noise = {f"realization_{k:04d}": n for k, n in enumerate([1.3, 0.7, 1.1, 0.9])}
    base = {k: -2e-4 * n for k, n in noise.items()}
    choice = {k: 2.5 * v for k, v in base.items()}
    choice["realization_0009"] = 1.0  # not in the baseline: ignored
    ratio, se = atlas.paired_ratio(choice, base)
    assert ratio == pytest.approx(2.5, rel=1e-12)
    assert se < 1e-12  # the shared noise cancels


def test_paired_ratio_error_is_the_delta_method():
    base = {"a": -1.0, "b": -2.0, "c": -3.0}
    choice = {"a": -2.0, "b": -3.0, "c": -7.0}
    ratio, se = atlas.paired_ratio(choice, base)
    assert ratio == pytest.approx(2.0)
    spread = np.array([-2, -3, -7]) / -4.0 - np.array([-1, -2, -3]) / -2.0
    assert se == pytest.approx(2.0 * spread.std(ddof=1) / math.sqrt(3))
    assert atlas.paired_ratio({"a": 1.0}, {"a": 2.0}) == (None, None)


def test_stroke_order_of_the_paper_and_its_opposite():
    paper = dict(dz_out=-3e-4, dz_back=-2e-5, rigid_dz_out=-2e-4, rigid_dz_back=4e-5)
    assert atlas.paper_stroke_order(**paper)
    ours = dict(dz_out=-1e-4, dz_back=-5e-5, rigid_dz_out=1.7e-4, rigid_dz_back=-4e-5)
    assert not atlas.paper_stroke_order(**ours)
    equal_strokes = dict(paper, rigid_dz_back=2e-4)
    assert not atlas.paper_stroke_order(**equal_strokes)


def test_markdown_row_carries_every_feature_and_the_failures():
    scored = {"choice": "band_0.25", "level": 2, "failure": None, "start": {"a3": "held"},
              "u_z": -6.9e-4, "se": 3e-5, "ratio_to_baseline": 2.5, "ratio_se": 0.1,
              "stroke_order_matches": False,
              "stroke": {"rigid_dz_out": 7e-4, "rigid_dz_back": -1.6e-4},
              "aspect_growth": 0.9, "aspect_growth_se": 0.05, "u_axis": 2e-4, "u_axis_se": 4e-4,
              "realizations": 4, "diverged": []}
    unfinished = dict(scored, choice="every_node", u_z=None, se=None, ratio_to_baseline=None,
                      stroke_order_matches=None, aspect_growth=None, realizations=0,
                      diverged=["az0_a3/realization_0001: the sphere reached the membrane"])
    failed = dict(scored, choice="c_0.1_band_0.25", failure="no rest state: a1/a2 = 3: inverted")
    table = atlas.markdown([scored, unfinished, failed]).splitlines()
    assert len(table) == 5
    row = [c.strip() for c in table[2].strip("|").split("|")]
    assert row == ["band_0.25", "2", "held", "4", "-6.90e-04 +- 3.0e-05", "2.50 +- 0.10", "0.150",
                   "no (+7.0e-04, -1.6e-04)", "0.90 +- 0.05", "+2.0e-04 +- 4.0e-04"]
    assert [c.strip() for c in table[3].strip("|").split("|")][3:8] == ["0 (1 diverged)", "", "",
                                                                        "", ""]
    assert "no rest state" in table[4]
