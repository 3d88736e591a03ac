#include "kernels/reduction.hpp"

namespace regolith {

void reduce_to_elements(const Executor& exec, const ContactStore& contacts, const WallForces& walls,
                        std::span<Vec3> element_force, std::span<Vec3> element_torque) {
  exec.for_range(element_force.size(), 2048, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e < end; ++e) sum_element(contacts, walls, e, element_force[e], element_torque[e]);
  });
}

void reduce_to_clumps(const Executor& exec, std::span<const Vec3> element_position, std::span<const Vec3> element_force,
                      std::span<const Vec3> element_torque, std::span<const Vec3> clump_position,
                      const ClumpRanges& ranges, std::span<Vec3> clump_force, std::span<Vec3> clump_torque) {
  exec.for_range(clump_force.size(), 1024, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      const ElementId first = ranges.first_element[c];
      for (ElementId e = first; e < first + ranges.element_count[c]; ++e) {
        f += element_force[e];
        t += (element_position[e] - clump_position[c]).cross(element_force[e]) + element_torque[e];
      }
      clump_force[c] = f;
      clump_torque[c] = t;
    }
  });
}

}  // namespace regolith
