#pragma once
/// Steady linearised free-surface flow past a submerged two-dimensional body by panels with
/// the Kelvin Green function (kelvin_green.hpp): the body boundary condition is exact on the
/// body (no normal flow at the panel midpoints), the free-surface condition the linear one on
/// y = 0 with waves only downstream. Conventions: stream U in +x, gravity -y, still water
/// y = 0; circulation counter-clockwise positive; lift +y. SI units throughout, forces per
/// unit span and per unit density (m^3/s^2).
///
/// Two discretisations on the same straight panels (nodes on the exact section):
///  - LinearVortex: a continuous piecewise-linear vortex density (values at the nodes; on a
///    lifting body the trailing-edge node twice, upper and lower side), zero normal velocity at
///    the panel midpoints; lifting bodies: the Kutta condition gamma_upper + gamma_lower = 0 at
///    the trailing edge; other bodies: zero circulation (the normal-flow equations leave the
///    circulation free; the consistent system is bordered with the circulation condition). The density is the surface speed (the body's interior is at rest). Second
///    order in the panel count.
///  - SourceVortex: a constant source density per panel and, for a lifting body, one uniform
///    vortex density over the whole surface with the Kutta condition as equal tangential
///    speeds on the two trailing-edge panels (Hess & Smith; the form Giesing & Smith used
///    under a free surface). First order: the discontinuous densities on a polygon carry an
///    O(1/n) error in the body's dipole moment (and so in the train of a non-lifting body).
/// Both tend to the same limit (tests/test_linear_reference.cpp, docs/linear_reference.md).
#include <span>
#include <string>
#include <vector>

#include "segwave/grid/spec.hpp"
#include "segwave/linear/kelvin_green.hpp"

namespace segwave::linear {

/// A closed polygon: the body's surface.
struct Body {
  std::vector<grid::Point> nodes;  ///< counter-clockwise, first node not repeated; >= 8 nodes
  bool lifting = false;            ///< sharp trailing edge at nodes[0] with the Kutta condition there;
                                   ///< otherwise the circulation is zero
  double chord = 1.0;              ///< reference length of the coefficients (m)
};

/// NACA 4- or 5-digit section with the sharp trailing edge (grid::make_naca), `panels` (even,
/// >= 8) panels with the nodes at equal steps of the section's parameter (cosine spacing in x,
/// the leading edge a node), mid-chord at (0, -depth), incidence `alpha_deg` nose up about the
/// mid-chord. Lifting. Throws segwave::Error naming the bad value.
Body naca_body(const std::string& digits, double chord, double alpha_deg, double depth, int panels);

/// Circle of `radius` centred at (0, -depth), `panels` (>= 8) equal panels, nodes on the circle
/// from the bottom. Non-lifting; `chord` is the diameter.
Body circle_body(double radius, double depth, int panels);

enum class PanelMethod { LinearVortex, SourceVortex };

struct Stream {
  double speed = 1.0;     ///< U (m/s), > 0
  double gravity = 9.81;  ///< g (m/s^2), > 0
  SurfaceModel surface = SurfaceModel::Kelvin;
  double k0() const { return gravity / (speed * speed); }  ///< g / U^2 (1/m)
};

/// The body's surface values at the panel midpoints.
struct BodySurface {
  std::vector<grid::Point> midpoints;
  std::vector<double> arclength;            ///< of the midpoint from nodes[0], counter-clockwise (m)
  std::vector<double> tangential_velocity;  ///< total velocity along the counter-clockwise tangent (m/s)
  std::vector<double> cp;                   ///< 1 - (V_t / U)^2: the dynamic pressure, hydrostatic excluded
};

struct LinearSolution {
  Body body;
  Stream stream;
  PanelMethod method = PanelMethod::LinearVortex;
  std::vector<double> source;  ///< density per panel (SourceVortex); empty for LinearVortex
  std::vector<double> vortex;  ///< LinearVortex: density at the nodes 0..N (N + 1 values, node 0 twice);
                               ///< SourceVortex: empty (see uniform_vortex)
  double uniform_vortex = 0.0; ///< SourceVortex: the one vortex density (0 for a non-lifting body)
  BodySurface surface;
  double circulation = 0.0;    ///< counter-clockwise (m^2/s)
  double force_x = 0.0;        ///< pressure force / rho in +x, the dynamic pressure over the panels
  double force_y = 0.0;        ///<   (midpoint rule); force_x is the wave resistance R / rho (m^3/s^2)
  double lift_coefficient = 0.0;              ///< force_y / (U^2 c / 2)
  double drag_coefficient = 0.0;              ///< force_x / (U^2 c / 2)
  double circulation_lift_coefficient = 0.0;  ///< -2 Gamma / (U c) (Kutta-Joukowski in an unbounded stream)
  Complex kochin = 0.0;        ///< K: eta -> (2 / U) Re(K exp(-i k0 x)) far downstream (Kelvin; else 0)
  double amplitude = 0.0;      ///< of the downstream train, A = 2 |K| / U (m)
  double wavelength = 0.0;     ///< 2 pi / k0 (Kelvin; else 0) (m)
  double wave_resistance = 0.0;  ///< from the train's energy flux, R / rho = g A^2 / 4 (m^3/s^2)
};

/// Solves the panel equations (dense LU). Throws
/// segwave::Error on a bad body (clockwise, degenerate panels, above the surface) and
/// segwave::NumericalError if the solution is not finite.
LinearSolution solve_linear(const Body& body, const Stream& stream, PanelMethod method);

/// Perturbation velocity u - i v at z (outside the body, Im z <= 0 unless Unbounded).
Complex perturbation_velocity(const LinearSolution& solution, Complex z);

/// Linear free-surface elevation eta(x) = -(U / g) phi_x(x, 0) at the given stations (m).
/// Throws for an Unbounded stream.
std::vector<double> surface_elevation(const LinearSolution& solution, std::span<const double> x);

/// The downstream train alone, (2 / U) Re(K exp(-i k0 x)): eta(x) tends to it as x -> +infinity.
double train_elevation(const LinearSolution& solution, double x);

}  // namespace segwave::linear
