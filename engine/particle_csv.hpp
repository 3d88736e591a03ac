// Sphere lists as CSV, the exchange format of `regolith run`: input columns
// x,y,z,radius,vx,vy,vz with optional wx,wy,wz (SI units, any column order, a
// header line required); the final state with columns
// id,x,y,z,radius,vx,vy,vz,wx,wy,wz, ids in input order.
#pragma once

#include "engine/types.hpp"

#include <filesystem>
#include <vector>

namespace regolith {

class Simulation;

struct SphereRecord {
  Vec3 position = Vec3::Zero();
  double radius = 0.0;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

/// Throws std::runtime_error naming the file, line and column on any bad input.
std::vector<SphereRecord> read_sphere_csv(const std::filesystem::path& file);

/// One row per element; for one-sphere clumps, the sphere's own state.
void write_state_csv(const std::filesystem::path& file, const Simulation& sim);

}  // namespace regolith
