// The sample vessel and radial gray-level drift. In a real scan the grains sit
// in a cylindrical vessel (along z) whose wall is a ring of its own gray level;
// after thresholding it would join every grain touching it. find_vessel locates
// the wall from the radial profile of the solid fraction (a thin ring solid at
// every angle and every z), so the region of interest can stop inside it.
// correct_cupping removes a radial drift of the gray level (beam hardening
// "cupping", ring artefacts) by mapping the void and solid levels of each radius
// back onto the global ones.
#pragma once

#include "preprocessing/histogram.hpp"
#include "preprocessing/volume.hpp"

namespace regolith::prep {

struct VesselFit {
  bool found = false;
  double cx = 0, cy = 0;    // axis, voxel coordinates (x, y of voxel centres)
  double inner_radius = 0;  // voxels: grains lie inside this
  double outer_radius = 0;  // voxels
  double wall_level = 0;    // mean gray level of the wall
};

/// Looks for the wall given the void and solid peak levels. Returns found =
/// false when no such ring exists (a scan cropped inside the vessel).
VesselFit find_vessel(const GrayVolume& gray, const ValleyThreshold& levels);

/// Region of interest: 1 inside radius inner_radius - margin (all voxels when
/// no vessel was found).
MaskVolume region_inside(const Dims& dims, double voxel_size, const VesselFit& vessel, double margin);

/// Radial normalisation of the gray levels inside the region of interest,
/// around the vessel axis (or the volume centre); returns the largest
/// correction applied, in gray levels.
double correct_cupping(GrayVolume& gray, const MaskVolume& roi, const VesselFit& vessel, int threshold);

}  // namespace regolith::prep
