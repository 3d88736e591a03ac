// Clump shapes. A template holds a rigid set of spheres in the clump's principal
// body frame (origin at the centre of mass, axes along the principal axes of
// inertia), its mass and principal moments. Many clumps share one template: the
// paper duplicates 300 grain shapes to 600 and 3000 grains.
#pragma once

#include "engine/types.hpp"

#include <span>
#include <vector>

namespace regolith {

struct ClumpTemplate {
  std::vector<Vec3> offsets;    // sphere centres in the principal body frame, m
  std::vector<double> radii;    // m
  double mass = 0.0;            // kg
  Vec3 inertia = Vec3::Zero();  // principal moments, kg m^2 (ascending)
  /// Where the input frame's origin and axes sit relative to the principal frame:
  /// a point p given in the input frame is at input_to_body * (p - centre_of_mass_input).
  Vec3 centre_of_mass_input = Vec3::Zero();
  Quat input_to_body = Quat::Identity();

  std::size_t size() const { return radii.size(); }
  /// Largest distance of any sphere surface from the centre of mass.
  double bounding_radius() const;

  /// A template from given mass properties (for grains measured from voxels,
  /// where the spheres overlap and do not carry the mass themselves). Centres
  /// and the inertia tensor (about com) are in the input frame.
  static ClumpTemplate from_mass_properties(std::span<const Vec3> centres, std::span<const double> radii, double mass,
                                            const Vec3& com, const Mat3& inertia_about_com);

  /// A template whose mass is that of the union of the spheres at the given
  /// density: exact for non-overlapping spheres; overlapping spheres are
  /// integrated on a fine grid (resolution: 1/cells_per_radius of the smallest
  /// radius), so overlaps are not counted twice.
  static ClumpTemplate from_spheres(std::span<const Vec3> centres, std::span<const double> radii, double density,
                                    int cells_per_radius = 24);

  static ClumpTemplate sphere(double radius, double density);
};

}  // namespace regolith
