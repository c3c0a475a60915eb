#pragma once
/// Green functions of steady two-dimensional flow under a linearised free surface in deep
/// water, and their integrals over straight panels.
///
/// Conventions: stream U in +x, gravity in -y, still water y = 0, fluid y < 0. The
/// perturbation potential phi satisfies phi_xx + k0 phi_y = 0 on y = 0 (k0 = g / U^2) and the
/// radiation condition (waves only downstream, x -> +infinity). Velocities are complex,
/// f = u - i v = dw/dz, z = x + i y. For a singularity at c (Im c < 0), with
/// s = -i k0 (z - conj c) (Re s < 0 in the fluid) and F the Kelvin wave function
/// (exp_integral.hpp):
///   source of flux m:       f = m / (2 pi) [1/(z - c) - 1/(z - conj c)] - i k0 m / pi F(s)
///   vortex Gamma (ccw > 0): f = -i Gamma / (2 pi) [1/(z - c) + 1/(z - conj c)] + k0 Gamma / pi F(s)
/// Far downstream F -> -2 pi i exp(s), the train: a source gives eta = (2 m / U) exp(-k0 h)
/// cos(k0 (x - x_c)), a vortex eta = (2 Gamma / U) exp(-k0 h) sin(k0 (x - x_c)) with the
/// linear elevation eta = -(U / g) phi_x on y = 0 (Bernoulli; with the kinematic condition
/// U eta_x = phi_y it gives the free-surface condition above). k0 -> 0 leaves the images of
/// a zero-potential surface (phi = 0), k0 -> infinity those of a rigid lid (phi_y = 0).
#include <complex>

namespace segwave::linear {

using Complex = std::complex<double>;

/// What bounds the fluid above.
enum class SurfaceModel {
  Kelvin,         ///< the linearised free surface (needs k0 > 0)
  Unbounded,      ///< no surface: the whole plane is fluid
  RigidLid,       ///< phi_y = 0 on y = 0 (image source +m, image vortex -Gamma): k0 -> infinity
  ZeroPotential,  ///< phi = 0 on y = 0 (image source -m, image vortex +Gamma): k0 -> 0
};

struct Surface {
  SurfaceModel model = SurfaceModel::Kelvin;
  double k0 = 0.0;  ///< g / U^2 (1/length); used by Kelvin only
};

/// Complex velocity u - i v at z of a point source of unit flux at c. Requires Im c < 0 and
/// z != c (and Im z <= 0) unless the model is Unbounded; throws segwave::Error otherwise.
Complex source_velocity(const Surface& surface, Complex c, Complex z);
/// Complex velocity at z of a point vortex of unit circulation (counter-clockwise) at c.
Complex vortex_velocity(const Surface& surface, Complex c, Complex z);

/// Velocities at z induced by densities on the straight panel a -> b (length L, arc length l
/// from a), each per unit density: a constant source density, and a vortex density that
/// varies linearly from 1 at a to 0 at b (`vortex_a`) or from 0 to 1 (`vortex_b`); a
/// constant vortex density is their sum. All parts are integrated in closed form except the
/// wave part of a panel far from the field point's image (|k0 L / 2| <= 0.2 |s| at the
/// panel's middle), which is a Taylor series about the middles of pieces of the panel with
/// |k0 L / 2| <= 1 (one evaluation of F each, its derivatives from F' = F - 1/s).
struct PanelVelocity {
  Complex source;
  Complex vortex_a;
  Complex vortex_b;
};

/// `own_midpoint`: z is the panel's own midpoint, and the velocity is the limit from the
/// right of a -> b (the fluid side of a counter-clockwise body): the source's normal part is
/// +1/2, the vortex's tangential part the local density / 2. Otherwise z must not lie on
/// the panel. The panel must lie in y < 0 unless the model is Unbounded.
PanelVelocity panel_velocity(const Surface& surface, Complex a, Complex b, Complex z, bool own_midpoint);

/// The amplitude factor of the downstream train of the panel's densities (source sigma,
/// vortex gamma_a at a to gamma_b at b, linear): K = integral of (sigma + i gamma(l))
/// exp(i k0 conj(zeta(l))) dl over the panel. The train of a set of panels with K summed is
/// eta = (2 / U) Re(K exp(-i k0 x)) far downstream, amplitude 2 |K| / U.
Complex panel_kochin(double k0, Complex a, Complex b, double sigma, double gamma_a, double gamma_b);

}  // namespace segwave::linear
