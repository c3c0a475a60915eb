#pragma once
/// Three-dimensional algebraic grids (the algebraic mesh generation report): the frustum-of-a-pyramid mapping (eqs 46-47),
/// a 3D grid made by rotating a 2D grid about an axis (the spike-nosed body idea), and the 3D
/// multi-block Plot3D writer.
#include <filesystem>
#include <span>
#include <vector>

#include "segwave/grid/algebraic.hpp"

namespace segwave::grid {

struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// ni x nj x nk points, i fastest, then j, then k.
struct StructuredPoints3D {
  int ni = 0;
  int nj = 0;
  int nk = 0;
  std::vector<double> x, y, z;  ///< size ni*nj*nk each

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(ni) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(nj) * static_cast<std::size_t>(k));
  }
  Point3 at(int i, int j, int k) const { return {x[index(i, j, k)], y[index(i, j, k)], z[index(i, j, k)]}; }
};

/// Constants of eqs 46-47. The OCR is partly illegible; the form used is the one consistent with
/// the printed inverse (eq 47) and with eq 52:
///   x = X_L E(k1, xi),  y = x [tan(theta1) + Y_L E(k2, r)],  z = x [tan(theta2) + Z_L E(k3, zeta)],
///   E(k, s) = (e^{k s} - 1) / (e^k - 1)   (E = s for k = 0; eq 50),
/// for xi0 <= xi <= 1, 0 <= r, zeta <= 1: a frustum of a pyramid with its apex at the origin,
/// points concentrated according to the magnitudes and signs of k1, k2, k3.
struct FrustumMapping {
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;
  double theta1 = 0.0, theta2 = 0.0;  ///< radians: lower faces y = x tan(theta1), z = x tan(theta2)
  double x_l = 1.0, y_l = 1.0, z_l = 1.0;
  double xi0 = 0.2;  ///< truncation of the pyramid (> 0)

  /// Eq 46.
  Point3 map(double xi, double r, double zeta) const;
  /// Eq 47: (xi, r, zeta) of a physical point (x > 0).
  Point3 inverse(Point3 p) const;
};

/// Uniform computational grid xi0..1 x 0..1 x 0..1 mapped by eq 46 (ni, nj, nk >= 2).
StructuredPoints3D frustum_grid(const FrustumMapping& mapping, int ni, int nj, int nk);

/// Rotates a 2D grid (x, y with y >= 0 the distance from the axis y = 0) about the x axis:
/// (x, y cos phi, y sin phi), phi = phi_max k / (n_phi - 1), k = 0..n_phi-1. phi_max in radians
/// (2 pi closes the body; the last plane then repeats the first, as Plot3D expects).
/// Throws if a point has y < 0 (it would cross the axis) or n_phi < 2.
StructuredPoints3D rotate_about_axis(const StructuredPoints& plane, int n_phi, double phi_max);

/// 3D Plot3D, multi-block, formatted: the number of blocks, then `ni nj nk` per block, then per
/// block all x (i fastest, then j, then k), all y, all z. Throws segwave::Error on I/O failure.
void write_plot3d_3d(const std::filesystem::path& file, std::span<const StructuredPoints3D> blocks);

}  // namespace segwave::grid
