// Synthetic micro-CT phantoms with exact ground truth, the test data of the
// segmentation pipeline (no real CT scan can be downloaded here). make_phantom
// deposits angular grains (convex polyhedra: the hull of random points on an
// ellipsoid whose axis ratios follow Table 1 of Matsushima et al. 2009 for FJS-1)
// and some non-convex necked grains (two convex lobes) one by one into a
// cylindrical vessel until it is full, so the grains rest on each other with many
// contacts, then images the packing as an 8-bit CT volume: partial volume at
// every boundary, the vessel wall at its own gray level, Gaussian blur and noise,
// optional cupping and ring artefacts. The truth labels say which grain holds
// each voxel centre; the grain table gives what a perfect segmentation measures.
// The same spec and seed give the same phantom whatever the number of threads
// (the random sequence is mt19937_64's, fixed by the C++ standard).
#pragma once

#include "preprocessing/volume.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace regolith::prep {

struct PhantomSpec {
  Dims dims{160, 160, 160};
  double voxel_size = 2.0e-6;              // m
  double mean_diameter_vox = 20.0;         // mean equivalent diameter of the grains, voxels
  double diameter_cv = 0.25;               // coefficient of variation of the diameters (lognormal)
  std::size_t max_grains = 0;              // grains in the field of view; 0: fill the vessel
  double necked_fraction = 0.1;            // share of non-convex grains: two convex lobes joined by a neck
  bool vessel = true;                      // cylindrical vessel along z (else the grains fill the box)
  double vessel_inner_radius_frac = 0.46;  // inner radius, as a fraction of min(nx, ny)
  double vessel_thickness_vox = 4.0;
  double gray_void = 40, gray_solid = 120, gray_vessel = 85;  // 8-bit levels
  double blur_sigma_vox = 0.7;                                // Gaussian point-spread function, voxels; 0 = off
  double noise_sd = 6.0;                                      // Gaussian noise, gray levels; 0 = off
  // Radial gray-level drift: every level is multiplied by 1 - cupping * (1 - (r/R)^2),
  // r the distance from the vessel axis, R the vessel's inner radius (half the smaller
  // side without a vessel), r clamped to R: the centre is darker by the factor
  // 1 - cupping, the vessel and beyond are unchanged. 0 = off.
  double cupping = 0.0;
  // Concentric ring artefacts around the vessel axis: about a quarter of the 1-voxel
  // radius bins r in [k, k+1) carry an offset of +-(0.5..1) * ring_amplitude gray
  // levels (the same for every voxel of the bin), the others none. 0 = off.
  double ring_amplitude = 0.0;
  // Partial volume: each voxel's solid fraction is integrated exactly along x and with
  // supersample x supersample sample lines across y and z; 1 = binary (voxel centre).
  int supersample = 3;
  std::uint64_t seed = 1;
};

struct PhantomGrain {
  std::uint32_t label = 0;                // its value in Phantom::truth
  double equivalent_diameter_vox = 0.0;   // sphere of the same voxel count
  double b_over_a = 0.0, c_over_b = 0.0;  // axes of the equivalent ellipsoid of the voxels
  bool necked = false;                    // non-convex: two lobes joined by a neck
  bool touches_border = false;            // has a voxel on a face of the volume (cut by the field of view)
  std::size_t voxels = 0;
};

struct Phantom {
  GrayVolume gray;                   // 8-bit CT image (bits = 8)
  LabelVolume truth;                 // 1..N: the grain holding the voxel centre; 0: void or vessel
  std::vector<PhantomGrain> grains;  // grains[k].label == k + 1, in order of deposition (bottom up)
};

/// Axis and radii of the vessel wall in voxel units (voxel (x, y, z) has its
/// centre at (x + 0.5, y + 0.5, z + 0.5)). Grains keep their voxel centres at
/// least one voxel inside inner_radius.
struct PhantomVessel {
  double cx = 0, cy = 0, inner_radius = 0, outer_radius = 0;
};
PhantomVessel phantom_vessel(const PhantomSpec& spec);

/// Builds the phantom (about a second for 160^3 with 300 grains). Throws
/// std::invalid_argument for a spec that cannot be built (empty dims, a
/// non-positive diameter, a vessel with no room inside, supersample < 1).
Phantom make_phantom(const PhantomSpec& spec);

/// The imaging half of make_phantom, for any solid-fraction field (0..1 per
/// voxel, grains only): adds the vessel wall (if spec.vessel), maps fractions
/// to gray levels, blurs, applies cupping, rings and noise, rounds to 8 bits.
GrayVolume image_phantom(const PhantomSpec& spec, Volume<float> solid_fraction);

/// The grain table of a label volume: for each label 1..max, its voxel count,
/// equivalent diameter, b/a and c/b from the eigenvalues l1 >= l2 >= l3 of the
/// covariance of its voxel centres (a = sqrt(5 l1), etc.; a ratio with a zero
/// denominator is 0) and whether it touches a face of the volume. necked is
/// left false.
std::vector<PhantomGrain> measure_phantom_grains(const LabelVolume& labels);

}  // namespace regolith::prep
