#pragma once
// The options of the springs that tie the membrane to the rigid sphere (docs/model.md §3): which
// reference nodes are attached and how stiff each one is (membrane/tether_layout.hpp), and what
// each spring is (membrane/tether_springs.hpp). The paper leaves all of them open (docs/model.md
// §7); the defaults are the radial springs on the middle half of the long axis, weighted by the
// nodal area. Header only and free of Eigen, so the configuration's choice table
// (io/config_choices.hpp) names these enums.
namespace capsflow {

// The spring between node i and its anchor p_i = c + R(q) b_i.
enum class TetherLaw {
  radial,        // (ks A_i / 2)(|x_i - p_i| - l0_i)^2: resists stretching at first order only
  displacement,  // (ks A_i / 2)|(x_i - p_i) - R(q)(X_i - P_i)|^2: resists every displacement
};
// Where the anchors sit in the sphere.
enum class TetherAnchor {
  surface,  // b_i: the radial projection of the reference node onto the reference sphere
  centre,   // b_i = 0
};
// Which reference nodes are attached.
enum class TetherRegion {
  band,         // |xi| <= band a1 along the major axis, from the sphere's reference centre
  below_plane,  // Z_i - C_z <= cut_height a_z (a_z: the reference membrane's extent along z)
};
// Each attached node's share of the total stiffness.
enum class TetherWeight {
  area,  // ks A_i (A_i the reference nodal area; or its clipped or tapered part of the band)
  node,  // ks (sum of the attached A_i) / (number attached): the same total, equal per node
};

struct TetherParameters {
  double stiffness;   // ks: force per area per length
  double band = 0.5;  // region band: attach nodes with |xi| <= band * a1 along the major axis
  // false: node i inside the band gets ks A_i (the rule above, docs/model.md §3); true: every node
  // gets ks W_i, W_i its hat function's integral over the band (membrane/band_weights.hpp), so
  // nodes just outside carry their share and the band's edge sits where it is at any refinement
  bool clip_to_band = false;
  // > 0: the stiffness falls smoothly across the edge instead of stepping, ks A_i s(|xi|) with
  // s = 1 for |xi| <= (band - taper/2) a1, 0 for |xi| >= (band + taper/2) a1 and a cosine ramp
  // between: a load the mesh resolves once h << taper a1, where the step is a discontinuity. (It
  // was the suspect for the migration's slow mesh convergence and is not:
  // docs/notes/spring-band-edge-rule.md.) Needs taper <= 2 band and clip_to_band false.
  double taper = 0.0;
  TetherLaw law = TetherLaw::radial;
  TetherAnchor anchor = TetherAnchor::surface;
  TetherRegion region = TetherRegion::band;
  // region below_plane: the plane's height above the sphere's reference centre in units of a_z,
  // in [-1, 1] (-1: the lowest nodes only, 0: the lower half, 1: every node)
  double cut_height = 0.0;
  // node needs the node rule's whole areas (clip_to_band false, taper 0): equal shares of a
  // clipped or tapered edge would undo what they weigh
  TetherWeight weight = TetherWeight::area;
};

}  // namespace capsflow
