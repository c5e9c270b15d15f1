#!/usr/bin/python3
"""Kernel points per target of the membrane's self-interaction (apply_self) on the stretched
icosphere and the isotropic spheroid (3:1, the spring band's ring gap 0.5), levels 3-5, from
SingleLayerOperator.last_near_field_work. Deterministic counts; prints a Markdown table.

  PYTHONPATH=build/python /usr/bin/python3 docs/notes/isotropic-mesh/near_field_points.py
"""
import numpy as np

import capsflow as cf

print("| level | mesh | nodes | kernel points / target | ball | pieces | removed |")
print("|---|---|---|---|---|---|---|")
for level in (3, 4, 5):
    for name, mesh in (("icosphere", cf.prolate_spheroid(level, 3.0, "x")),
                       ("isotropic", cf.isotropic_prolate_spheroid(level, 3.0, "x", 0.5))):
        op = cf.SingleLayerOperator(mesh)
        x = np.array(mesh.nodes)
        op.apply_self(np.stack([np.sin(x[2]), np.cos(x[0]), x[1] * x[2]]))
        w = op.last_near_field_work()
        per = {k: w[k] / w["targets"] for k in ("kernel_points", "ball_points", "piece_points",
                                                 "removed_points")}
        print(f"| {level} | {name} | {mesh.node_count:,} | {per['kernel_points']:,.0f} "
              f"| {per['ball_points']:,.0f} | {per['piece_points']:,.0f} "
              f"| {per['removed_points']:,.0f} |")
