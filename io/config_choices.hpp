#pragma once
// The configuration's choice keys: each one's enum and its name table, the only place where the
// names of the choices are spelled. A choice is added by one enumerator and one table row.
#include <array>
#include <span>
#include <string>
#include <string_view>

#include "forcing/background_flow.hpp"
#include "forcing/body_acceleration.hpp"
#include "membrane/tether_parameters.hpp"
#include "mesh/axis.hpp"
#include "time/runge_kutta.hpp"

namespace capsflow {

enum class MembraneLaw { skalak, neo_hookean };                 // capsule.law
enum class SpontaneousCurvatureMode { reference, zero };        // capsule.spontaneous_curvature
enum class SpringBandEdge { nodes, clipped };                   // capsule.spring_band_edge
enum class ForcingType { random, sinusoidal, constant, none };  // forcing.type
enum class SolverPrecision { double_precision, mixed };         // solver.precision
enum class SphereGeometry { curved, flat };                     // solver.sphere_geometry
enum class ForceDensity { lumped, consistent };                 // solver.force_density
enum class RunStart { settled, reference };                     // run.start
enum class MembraneMesh { icosphere, isotropic };               // mesh.membrane_mesh

template <class E>
struct Choice {
  E value;
  std::string_view name;
};

// choices<E>(): the table of E, in the order the reference and the messages list them.
template <class E>
std::span<const Choice<E>> choices();

#define CAPSFLOW_CHOICES(E, ...)                        \
  template <>                                           \
  inline std::span<const Choice<E>> choices<E>() {      \
    static constexpr Choice<E> table[] = {__VA_ARGS__}; \
    return table;                                       \
  }
CAPSFLOW_CHOICES(Axis, {Axis::x, "x"}, {Axis::y, "y"}, {Axis::z, "z"})
CAPSFLOW_CHOICES(MembraneLaw, {MembraneLaw::skalak, "skalak"},
                 {MembraneLaw::neo_hookean, "neo_hookean"})
CAPSFLOW_CHOICES(SpontaneousCurvatureMode, {SpontaneousCurvatureMode::reference, "reference"},
                 {SpontaneousCurvatureMode::zero, "zero"})
CAPSFLOW_CHOICES(SpringBandEdge, {SpringBandEdge::nodes, "nodes"},
                 {SpringBandEdge::clipped, "clipped"})
CAPSFLOW_CHOICES(TetherLaw, {TetherLaw::radial, "radial"},
                 {TetherLaw::displacement, "displacement"})
CAPSFLOW_CHOICES(TetherAnchor, {TetherAnchor::surface, "surface"}, {TetherAnchor::centre, "centre"})
CAPSFLOW_CHOICES(TetherRegion, {TetherRegion::band, "band"},
                 {TetherRegion::below_plane, "below_plane"})
CAPSFLOW_CHOICES(TetherWeight, {TetherWeight::area, "area"}, {TetherWeight::node, "node"})
CAPSFLOW_CHOICES(ForcingType, {ForcingType::random, "random"},
                 {ForcingType::sinusoidal, "sinusoidal"}, {ForcingType::constant, "constant"},
                 {ForcingType::none, "none"})
CAPSFLOW_CHOICES(WithinStep, {WithinStep::interpolated, "interpolated"},
                 {WithinStep::step_mean, "step_mean"})
CAPSFLOW_CHOICES(BackgroundFlowType, {BackgroundFlowType::none, "none"},
                 {BackgroundFlowType::simple_shear, "shear"},
                 {BackgroundFlowType::planar_extension, "extension"})
CAPSFLOW_CHOICES(IntegratorType, {IntegratorType::rk2, "rk2"}, {IntegratorType::rk4, "rk4"},
                 {IntegratorType::rkc, "rkc"})
CAPSFLOW_CHOICES(SolverPrecision, {SolverPrecision::double_precision, "double"},
                 {SolverPrecision::mixed, "mixed"})
CAPSFLOW_CHOICES(SphereGeometry, {SphereGeometry::curved, "curved"}, {SphereGeometry::flat, "flat"})
CAPSFLOW_CHOICES(ForceDensity, {ForceDensity::lumped, "lumped"},
                 {ForceDensity::consistent, "consistent"})
CAPSFLOW_CHOICES(RunStart, {RunStart::settled, "settled"}, {RunStart::reference, "reference"})
CAPSFLOW_CHOICES(MembraneMesh, {MembraneMesh::icosphere, "icosphere"},
                 {MembraneMesh::isotropic, "isotropic"})
#undef CAPSFLOW_CHOICES

// "\"a\", \"b\", \"c\"": the choices as messages and the reference list them.
template <class E>
std::string choice_list() {
  std::string list;
  for (const auto& c : choices<E>())
    list += (list.empty() ? "\"" : ", \"") + std::string(c.name) + "\"";
  return list;
}

template <class E>
std::string_view choice_name(E value) {
  for (const auto& c : choices<E>())
    if (c.value == value) return c.name;
  return "?";
}

// The enumerator named `name`, or false when there is none.
template <class E>
bool find_choice(std::string_view name, E& value) {
  for (const auto& c : choices<E>())
    if (c.name == name) {
      value = c.value;
      return true;
    }
  return false;
}

}  // namespace capsflow
