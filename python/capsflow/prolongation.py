"""A capsule state carried to the next finer membrane mesh (mesh continuation): a settled or
twisted state found at level L becomes the start of a level-(L+1) run or rest-state search, so the
fine level does not have to find its slow variables (sag, twist) from the reference shape.

The membrane meshes are nested (mesh/icosphere.cpp): level L+1 keeps level L's nodes, in order,
and adds the midpoint of every edge; triangle k of level L becomes triangles 4k .. 4k+3 of level
L+1, (t0, ab, ca), (t1, bc, ab), (t2, ca, bc), (ab, bc, ca). The coarse nodes keep their
positions, each new node goes to the midpoint of its deformed parent edge, and the membrane is
scaled about its volume centre to the fine mesh's reference volume V0 (the volume correction's
rule, so r_c stays put). The sphere's centre and orientation are carried as they are. The result
lies on the coarse state's flat triangles: its curvature, and so its bending energy, is the
coarse mesh's; a short unforced run or capsflow.rest_state(start=...) relaxes that."""
import numpy as np

from . import _capsflow


def prolong_state(coarse_config, y, fine_config):
    """The state y of coarse_config's capsule (3 N_L + 7,) on fine_config's membrane mesh, which
    must be the same capsule one membrane level finer ([capsule] equal, generated meshes; the
    sphere's level may differ: only its centre and orientation are state). Raises ValueError
    otherwise or when the meshes are not nested as mesh/icosphere.cpp builds them."""
    coarse_settings, fine_settings = coarse_config.to_dict(), fine_config.to_dict()
    if coarse_settings["capsule"] != fine_settings["capsule"]:
        raise ValueError("prolong_state: the two configurations describe different capsules ([capsule] differs)")
    coarse_mesh, fine_mesh = coarse_settings["mesh"], fine_settings["mesh"]
    if coarse_mesh["membrane_file"] or fine_mesh["membrane_file"]:
        raise ValueError("prolong_state: needs generated meshes (mesh.membrane_file = \"\")")
    if fine_mesh["membrane_level"] != coarse_mesh["membrane_level"] + 1:
        raise ValueError(f"prolong_state: mesh.membrane_level must go from L to L + 1, got "
                         f"{coarse_mesh['membrane_level']} -> {fine_mesh['membrane_level']}")
    coarse, fine = _capsflow.CapsuleModel(coarse_config), _capsflow.CapsuleModel(fine_config)
    y = np.asarray(y, dtype=float)
    if y.shape != (coarse.state_size,):
        raise ValueError(f"prolong_state: y must have {coarse.state_size} entries, got shape {y.shape}")
    n_coarse, n_fine = coarse.node_count, fine.node_count
    coarse_triangles = coarse.reference_membrane.triangles
    fine_triangles = fine.reference_membrane.triangles
    m = coarse_triangles.shape[1]
    if fine_triangles.shape[1] != 4 * m or n_fine <= n_coarse:
        raise ValueError("prolong_state: the fine mesh is not the coarse one refined (mesh/icosphere.cpp)")
    children = fine_triangles.reshape(3, m, 4)  # children[:, k, c] = fine triangle 4k + c
    if not np.array_equal(children[0, :, :3], coarse_triangles.T):
        raise ValueError("prolong_state: the fine mesh is not the coarse one refined (mesh/icosphere.cpp)")
    x = y[:3 * n_coarse].reshape(n_coarse, 3).T
    x_fine = np.empty((3, n_fine))
    x_fine[:, :n_coarse] = x
    t0, t1, t2 = coarse_triangles
    for midpoint, (a, b) in ((children[1, :, 0], (t0, t1)), (children[1, :, 1], (t1, t2)),
                             (children[1, :, 2], (t2, t0))):
        x_fine[:, midpoint] = 0.5 * (x[:, a] + x[:, b])
    surface = _capsflow.SurfaceMesh(np.ascontiguousarray(x_fine), fine_triangles, False)
    centre = surface.volume_centre()[:, None]
    x_fine = centre + (fine.reference_volume / surface.volume()) ** (1.0 / 3.0) * (x_fine - centre)
    return np.concatenate([x_fine.T.ravel(), y[3 * n_coarse:]])
