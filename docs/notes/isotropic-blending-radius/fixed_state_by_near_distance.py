#!/usr/bin/python3
"""The capsule's velocity at the fixed deformed state of fixed_state_velocity.py for
solver.near_distance 3, 2.5 and 2, levels 2-5, both membrane meshes. Writes JSON keyed
"mesh near_distance level": [sphere velocity, membrane mean velocity].

  PYTHONPATH=build/python /usr/bin/python3 \\
      docs/notes/isotropic-blending-radius/fixed_state_by_near_distance.py OUT.json
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "isotropic-mesh"))
from fixed_state_velocity import velocity  # noqa: E402


def main():
    out = {}
    for mesh in ("isotropic", "icosphere"):
        for near_distance in (3.0, 2.5, 2.0):
            for level in (2, 3, 4, 5):
                row = velocity(level, mesh, f"[solver]\nnear_distance = {near_distance}\n")
                sphere, membrane = row["sphere_velocity"], row["membrane_mean_velocity"]
                print(mesh, near_distance, level, np.round(sphere, 8), np.round(membrane, 8),
                      flush=True)
                out[f"{mesh} {near_distance} {level}"] = [sphere, membrane]
    with open(sys.argv[1], "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main()
