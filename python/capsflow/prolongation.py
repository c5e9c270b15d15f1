"""A capsule state carried to the next finer membrane mesh (mesh continuation): a settled or
twisted state found at level L becomes the start of a level-(L+1) run or rest-state search, so the
fine level does not have to find its slow variables (sag, twist) from the reference shape.

The map is the C++ core's (model/mesh_continuation.hpp, which the settled start uses from level 5
on): coarse nodes kept, each new node on the midpoint of its deformed parent edge, the membrane
scaled about its volume centre to the fine reference volume V0, the sphere carried. The result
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
    return coarse.prolonged_state(y, fine)
