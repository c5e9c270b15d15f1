"""The capsule's rest states under a steady body acceleration, by minimising its potential energy.

A rest state is a state in which evaluate() gives zero velocity: the membrane's, the springs' and
the loads' forces balance at every node (the single layer maps a force density to zero velocity
only when it is a uniform pressure) and the sphere carries no net force or torque. Those are the
stationary points of CapsuleModel.potential_energy on states of the reference volume V0, so a rest
state is found in seconds by L-BFGS (scipy) instead of a long unforced run, which creeps towards it
at the pace of the slowest mode.

Variables: membrane nodes z, scaled about the origin to volume V0 (x = s z, s = (V0 / V(z))^(1/3),
exact, so every iterate has the reference volume), the sphere centre x_r and a rotation vector w
of the sphere, q = exp(w) q_start. The gradient follows by the chain rule: dU/dz = s G - (G.z)
s / (3 V) dV/dz with G = dU/dx and dV/dz_i = N_i (SurfaceMesh.normal_integrals), and
dU/dw = J_l(w)^T dU/dphi with J_l the left Jacobian of the rotation's exponential map.

Three kinds (mode):
  "symmetric"  both coordinate mirrors whose planes hold b (for gravity along z: x -> -x and
               y -> -y; the reference mesh must have both, as the icosphere-derived spheroids do):
               the sphere unturned, on the capsule's vertical midline. The untwisted state.
  "held"       no symmetry imposed, the sphere's orientation held: the membrane may turn about the
               sphere. With the paper's parameters (long axis horizontal) the untwisted state is not
               a minimum: the membrane settles twisted by about 14.6 degrees about its axis relative
               to the sphere, the state unforced runs reach within a few time units.
  "free"       the sphere turns too: the discrete energy's minimum. Beyond the relative twist it
               turns both together by about 80 degrees more, which the continuum model does not
               prefer (the reference is axisymmetric): that part of the energy drop and the torque
               that drives it shrink under refinement (docs/notes/rest-states-and-twist.md).
Twisted states are found from a seed: twist_degrees turns the membrane about the capsule's axis at
the start (default 2 for "held" and "free"). The "held" mode is also in C++ (model/rest_state.hpp,
CapsuleModel.held_rest_state): the settled start of a run (run.start = "settled") uses that one."""

import math

import numpy as np

from . import _capsflow

_AXES = {"x": 0, "y": 1, "z": 2}


def _skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _rotation_matrix(w):
    """exp([w]x), Rodrigues."""
    theta = float(np.linalg.norm(w))
    k = _skew(w)
    if theta < 1e-8:
        return np.eye(3) + k + 0.5 * k @ k
    return np.eye(3) + math.sin(theta) / theta * k + (1 - math.cos(theta)) / theta**2 * k @ k


def _left_jacobian(w):
    """J_l(w): exp(w + d) = exp(J_l(w) d) exp(w) to first order in d."""
    theta = float(np.linalg.norm(w))
    k = _skew(w)
    if theta < 1e-6:
        return np.eye(3) + 0.5 * k + k @ k / 6.0
    return np.eye(3) + (1 - math.cos(theta)) / theta**2 * k + (theta - math.sin(theta)) / theta**3 * k @ k


def _quaternion_of(matrix):
    """(w, x, y, z) of a rotation matrix, w >= 0."""
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(matrix).as_quat()
    q = np.array([w, x, y, z])
    return q if w >= 0 else -q


def _matrix_of(q):
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()


def turn_sphere(y, rotation_vector):
    """The state y with its sphere turned about its centre by rotation_vector (angle times unit
    axis, radians): q -> exp(rotation_vector) q, the convention of the potential energy's
    "sphere_rotation" gradient. Membrane and sphere centre are left as they are."""
    out = np.array(y, dtype=float)
    out[-4:] = _quaternion_of(_rotation_matrix(np.asarray(rotation_vector, dtype=float)) @ _matrix_of(out[-4:]))
    return out


def _mirror(reference_nodes, normal_axis):
    """Node permutation of the mirror x_k -> -x_k (k = normal_axis); ValueError if the mesh lacks it."""
    from scipy.spatial import cKDTree

    flip = np.ones((3, 1))
    flip[normal_axis] = -1.0
    distance, partner = cKDTree(reference_nodes.T).query((reference_nodes * flip).T)
    scale = np.abs(reference_nodes).max()
    if distance.max() > 1e-9 * scale:
        raise ValueError('mode "symmetric" needs a reference membrane symmetric under the mirror '
                         f"{'xyz'[normal_axis]} -> -{'xyz'[normal_axis]}; this mesh is not "
                         f"(largest mismatch {distance.max():.2e})")
    return flip, partner


def rest_state(config, mode="symmetric", twist_degrees=None, b=(0.0, 0.0, -1.0), tolerance=1e-5,
               max_iterations=200000, start=None):
    """A rest state of the capsule of `config` under the steady body acceleration b (default:
    gravity alone, the settled capsule). Returns a dict:
      y           the state (3N + 7,), volume V0, ready for write_initial_state / run.initial_state
      energy      U at y
      residual    largest nodal force imbalance |dU/dx_i + p dV/dx_i| (p the pressure that the
                  volume constraint exerts), relative to the largest nodal load at the start
      offset      x_r - r_c, the sphere's offset from the volume centre (its sag)
      sphere_rotation_degrees  the sphere's rotation angle
      sphere_torque  the springs' torque on the sphere (zero at a rest state; "held" leaves what
                  the held orientation takes); iterations; message
    mode: "symmetric", "held" or "free" (module docstring).
    twist_degrees: turn the membrane about the capsule's axis (through its volume centre) by this
    much at the start, to leave the symmetric stationary point; default 0 for "symmetric" (where
    only 0 is allowed) and 2 otherwise.
    start: a state to start from instead of the reference (e.g. a run's settled state), near the
    origin as the reference is: "symmetric" averages it over the mirrors through the origin.
    tolerance: the relative residual L-BFGS aims at. Its line search works on U, whose round-off
    bounds what it can resolve of the stiff (bending) modes: it reaches 2e-7 at levels 1-2, 5e-6 at
    level 3 and 1.5e-5 at level 4, where the sag is then converged to 6 digits.
    Raises ValueError for inconsistent arguments and RuntimeError if L-BFGS stops with a relative
    residual above 10 * tolerance."""
    from scipy.optimize import minimize

    model = _capsflow.CapsuleModel(config)
    if not model.has_sphere:
        raise ValueError("capsule.sphere = false: without the heavy sphere the light inner fluid makes the "
                         "capsule rise, so it has no rest state under gravity")
    settings = config.to_dict()
    axis = _AXES[settings["capsule"]["axis"]]
    b = np.asarray(b, dtype=float)
    if b.shape != (3,) or not np.isfinite(b).all():
        raise ValueError("b must be three finite numbers")
    if not np.any(b):
        raise ValueError("no load: b = 0 leaves the reference state at rest")
    if mode not in ("symmetric", "held", "free"):
        raise ValueError(f'mode must be "symmetric", "held" or "free", got {mode!r}')
    if twist_degrees is None:
        twist_degrees = 0.0 if mode == "symmetric" else 2.0
    if mode == "symmetric" and twist_degrees != 0.0:
        raise ValueError('twist_degrees needs mode "held" or "free" (a twist breaks the mirror symmetry)')
    reference = model.reference_membrane
    triangles = reference.triangles
    n = model.node_count
    v0 = model.reference_volume
    y_start = model.initial_state() if start is None else np.array(start, dtype=float)
    if y_start.shape != (model.state_size,):
        raise ValueError(f"start must be a state of size {model.state_size}, got shape {y_start.shape}")
    q_start = y_start[3 * n + 3:] / np.linalg.norm(y_start[3 * n + 3:])
    rotation_start = _matrix_of(q_start)

    mirrors = []
    if mode == "symmetric":
        normals = [k for k in range(3) if b[k] == 0.0]
        if len(normals) < 2:
            raise ValueError(f'mode "symmetric" needs b along a coordinate axis, got b = {b.tolist()}')
        mirrors = [_mirror(reference.nodes, k) for k in normals]
        free_centre = np.array([0.0 if k in normals else 1.0 for k in range(3)])

    def symmetrise(field):
        for flip, partner in mirrors:  # the mirrors commute: this is the average over their group
            field = 0.5 * (field + flip * field[:, partner])
        return field

    def unpack(v):
        """z (3, N), its surface, the scale to V0 (None for an inverted surface), the sphere
        centre and rotation vector."""
        z = v[:3 * n].reshape(3, n)
        surface = _capsflow.SurfaceMesh(np.ascontiguousarray(z), triangles, False)
        volume = surface.volume()
        scale = (v0 / volume) ** (1.0 / 3.0) if volume > 0.0 else None  # None: inside out
        return z, surface, scale, v[3 * n:3 * n + 3], v[3 * n + 3:]

    def state_of(z, scale, centre, w):
        q = _quaternion_of(_rotation_matrix(w) @ rotation_start)
        return np.concatenate([(scale * z).T.ravel(), centre, q])

    def state(v):
        z, _, scale, centre, w = unpack(v)
        return state_of(z, scale, centre, w)

    def energy_and_gradient(v):
        z, surface, scale, centre, w = unpack(v)
        if scale is None:
            # A trial step of the line search turned the surface inside out (a long first step
            # on a soft mode, e.g. a narrow spring ring): no state has that shape, so report an
            # energy above every state's and let the line search shorten the step.
            return np.inf, np.zeros_like(v)
        energy, g = model.potential_energy(state_of(z, scale, centre, w), b)
        dx = g["nodes"]
        # x = s z with s = (V0 / V(z))^(1/3): dU/dz = s G - (G.z) s / (3 V) dV/dz, dV/dz = N_i(z)
        dz = scale * dx - np.sum(dx * z) * scale / (3.0 * surface.volume()) * surface.normal_integrals()
        dc = g["sphere_centre"]
        dw = _left_jacobian(w).T @ g["sphere_rotation"]
        if mirrors:  # the two mirrors leave no rotation of the sphere and no sideways shift
            dz, dc, dw = symmetrise(dz), dc * free_centre, np.zeros(3)
        elif mode == "held":
            dw = np.zeros(3)
        return energy, np.concatenate([dz.ravel(), dc, dw])

    z0 = y_start[:3 * n].reshape(n, 3).T.copy()
    centre0 = y_start[3 * n:3 * n + 3].copy()
    if mirrors:
        z0, centre0 = symmetrise(z0), centre0 * free_centre
    if twist_degrees != 0.0:
        turn = np.zeros(3)
        turn[axis] = math.radians(twist_degrees)
        pivot = _capsflow.SurfaceMesh(np.ascontiguousarray(z0), triangles).volume_centre()[:, None]
        z0 = _rotation_matrix(turn) @ (z0 - pivot) + pivot
    v = np.concatenate([z0.ravel(), centre0, np.zeros(3)])

    load0 = np.abs(model.potential_energy(state(v), b)[1]["nodes"]).max()
    result = minimize(energy_and_gradient, v, jac=True, method="L-BFGS-B",
                      options=dict(maxiter=max_iterations, maxfun=2 * max_iterations, maxcor=30,
                                   gtol=tolerance * load0, ftol=1e-17))
    v = result.x
    if mirrors:
        z, _, _, centre, w = unpack(v)
        v = np.concatenate([symmetrise(z).ravel(), centre * free_centre, w])
    y = state(v)
    energy, g = model.potential_energy(y, b)
    surface = model.membrane_surface(y)
    volume_gradient = surface.normal_integrals()
    pressure = np.sum(g["nodes"] * volume_gradient) / np.sum(volume_gradient**2)
    residual = np.abs(g["nodes"] - pressure * volume_gradient).max() / load0
    if residual > 10 * tolerance:
        raise RuntimeError(f"rest_state: L-BFGS stopped at relative residual {residual:.1e} "
                           f"(tolerance {tolerance:.0e}) after {result.nit} iterations: {result.message}")
    q = y[3 * n + 3:]
    return dict(y=y, energy=energy, residual=residual,
                offset=y[3 * n:3 * n + 3] - surface.volume_centre(),
                sphere_rotation_degrees=math.degrees(2 * math.acos(min(1.0, abs(q[0])))),
                sphere_torque=-g["sphere_rotation"],
                iterations=int(result.nit), message=str(result.message))
