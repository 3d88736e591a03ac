// Scalar, vector and index types used across regolith, with their widths in one
// place. Positions are double: contact overlaps in the paper's set-up are about
// 1e-5 of a grain diameter, below float resolution at millimetre coordinates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace regolith {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Integer periodic-image counts along x, y, z.
using Image = Eigen::Matrix<std::int32_t, 3, 1>;

using ElementId = std::uint32_t;   // one sphere
using ClumpId = std::uint32_t;     // one rigid body (a grain)
using TemplateId = std::uint32_t;  // one clump shape shared by many clumps
using ContactId = std::uint32_t;   // one candidate pair in the contact list
using CellId = std::uint32_t;      // one cell of the contact-detection grid

}  // namespace regolith
