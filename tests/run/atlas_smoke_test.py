"""scripts/reproduce_atlas.py end to end on the smallest case (membrane level 1, the baseline
choice, two short realisations): the table has the documented columns, the baseline's ratio to
itself is 1, every score is filled in, and a rerun runs nothing.
Usage: atlas_smoke_test.py BUILD_DIR SOURCE_DIR"""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile

build, source = sys.argv[1], pathlib.Path(sys.argv[2])
script = source / "scripts" / "reproduce_atlas.py"
with tempfile.TemporaryDirectory() as work:
    table = pathlib.Path(work) / "atlas.csv"
    cmd = [sys.executable, str(script), build, str(pathlib.Path(work) / "runs"), "--choices",
           "baseline", "--level", "1", "--realizations", "2", "--t-end", "0.3", "--fit-start",
           "0.1", "--sinusoidal-t-end", "1.5", "--table", str(table)]
    first = subprocess.run(cmd, capture_output=True, text=True)
    assert first.returncode == 0, first.stdout + first.stderr
    assert "7 runs to do" in first.stdout, first.stdout
    rows = list(csv.DictReader(open(table)))
    assert list(rows[0]) == ["choice", "level", "u_z", "se", "ratio_to_baseline",
                             "stroke_order_matches", "aspect_growth", "u_axis"], rows[0]
    assert len(rows) == 1 and rows[0]["choice"] == "baseline" and rows[0]["level"] == "1", rows
    assert float(rows[0]["ratio_to_baseline"]) == 1.0, rows
    assert rows[0]["stroke_order_matches"] in ("True", "False"), rows
    for key in ("u_z", "se", "aspect_growth", "u_axis"):
        float(rows[0][key])
    details = json.loads(table.with_suffix(".json").read_text())
    assert len(details["run_code_versions"]) == 1, details["run_code_versions"]  # the build's
    entry = details["choices"][0]
    assert entry["realizations"] == 2 and entry["failure"] is None and entry["diverged"] == [], entry
    assert entry["start"] == {"a3": "held", "a4": "held"}, entry
    assert set(entry["stroke"]) == {"dz_out", "dz_back", "rigid_dz_out", "rigid_dz_back"}, entry
    again = subprocess.run(cmd, capture_output=True, text=True)
    assert again.returncode == 0 and "0 runs to do" in again.stdout, again.stdout + again.stderr
print("atlas smoke test passed")
