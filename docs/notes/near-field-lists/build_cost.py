#!/usr/bin/python3
"""What one build of apply_self's Verlet lists costs: apply_self on the level-4 isotropic spheroid,
alternating between two geometries beyond the lists' skin (a rebuild at every call) and between
two within it (no rebuild); medians of 5 rounds of 10 calls, ms per call.

  OMP_NUM_THREADS=1 PYTHONPATH=build/python /usr/bin/python3 \\
      docs/notes/near-field-lists/build_cost.py
"""
import time

import numpy as np

import capsflow as cf


def main():
    mesh = cf.isotropic_prolate_spheroid(4, 3.0, "z")
    x = np.array(mesh.nodes)
    f = np.stack([np.sin(2 * x[2]), x[0] * x[1], 1 + x[2] ** 2])
    op = cf.SingleLayerOperator(mesh)
    stretched, nudged = 1.05 * x, x + 1e-7 * np.sin(x)

    def per_call(pair):
        rounds = []
        for _ in range(5):
            start = time.perf_counter()
            for nodes in pair * 5:
                op.apply_self(f, nodes=nodes)
            rounds.append((time.perf_counter() - start) / 10)
        return 1e3 * float(np.median(rounds))

    op.apply_self(f, nodes=x)
    op.apply_self(f, nodes=stretched)
    rebuilding, reusing = per_call([x, stretched]), per_call([x, nudged])
    print(f"rebuild at every call {rebuilding:.1f} ms, lists reused {reusing:.1f} ms, "
          f"one build about {rebuilding - reusing:.1f} ms")


if __name__ == "__main__":
    main()
