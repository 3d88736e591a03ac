#include "kernels/reduction.hpp"

namespace regolith {

void reduce_to_elements(const Executor& exec, const ContactStore& contacts, const WallForces& walls,
                        std::span<Vec3> element_force, std::span<Vec3> element_torque) {
  const std::size_t n = element_force.size();
  const std::size_t wall_count = walls.active.size();
  exec.for_range(n, 2048, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e < end; ++e) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      for (ContactId p = contacts.row_start[e]; p < contacts.row_start[e + 1]; ++p) {
        f += contacts.force_on_first[p];
        t += contacts.torque_on_first[p];
      }
      for (ContactId k = contacts.column_start[e]; k < contacts.column_start[e + 1]; ++k) {
        const ContactId p = contacts.column_pairs[k];
        f -= contacts.force_on_first[p];
        t += contacts.torque_on_second[p];
      }
      for (std::size_t w = 0; w < wall_count; ++w) {
        if (!walls.active[w]) continue;
        f += walls.force[w * n + e];
        t += walls.torque[w * n + e];
      }
      element_force[e] = f;
      element_torque[e] = t;
    }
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
