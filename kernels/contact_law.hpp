// Contact models: what one contact does, given its geometry and the relative
// motion of the touching surfaces. A model is a small struct with a name and one
// call operator of the fixed signature below; it sees neither threads nor
// containers, so the same model runs in the pair pass, the wall pass and a unit
// test unchanged. Models are chosen by name in kernels/contact_models.hpp; the
// optional terms a model may add (rolling resistance, cohesion) live in their
// own headers beside this one.
#pragma once

#include "engine/types.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace regolith {

/// Geometry of one touching pair. `normal` is the unit vector from the centre of
/// element i to the centre of j (or to the wall); `overlap` > 0;
/// `effective_radius` is ri rj / (ri + rj) for a pair and ri against a wall.
struct ContactGeometry {
  Vec3 normal;
  double overlap;
  double effective_radius = 0.0;
};

/// Motion of j relative to i: the velocity of j's surface point at the contact
/// relative to i's, and omega_j - omega_i (a wall has omega = 0).
struct PairKinematics {
  Vec3 relative_velocity;
  Vec3 relative_angular_velocity = Vec3::Zero();
};

/// Per-contact state carried from step to step: the accumulated tangential
/// displacement (m), kept in the contact plane, and the rolling-resistance
/// spring torque on i (N m), also kept in the contact plane.
struct ContactHistory {
  Vec3 tangential_spring = Vec3::Zero();
  Vec3 rolling_torque = Vec3::Zero();
};

/// History as the lists store it, one column per quantity: the tangential
/// spring of each contact, and the rolling torque only where the model keeps
/// one (kRolling = Model::keeps_rolling_torque; the column is empty otherwise
/// and a model that keeps none is handed a zero, which the compiler drops with
/// the model inlined).
struct HistoryColumns {
  std::span<Vec3> tangential_spring;
  std::span<Vec3> rolling_torque;

  template <bool kRolling>
  ContactHistory load(std::size_t k) const {
    ContactHistory h{tangential_spring[k], Vec3::Zero()};
    if constexpr (kRolling) h.rolling_torque = rolling_torque[k];
    return h;
  }
  template <bool kRolling>
  void store(std::size_t k, const ContactHistory& h) const {
    tangential_spring[k] = h.tangential_spring;
    if constexpr (kRolling) rolling_torque[k] = h.rolling_torque;
  }
};

/// What a model returns: the force on i (j gets the opposite) and any extra
/// couple on i beyond the moment of that force about i's centre (j gets minus
/// it); rolling resistance is such a couple.
struct ContactForce {
  Vec3 force_on_i;
  Vec3 couple_on_i = Vec3::Zero();
};

/// Material parameters shared by all models; each model reads what it uses.
/// The defaults are the paper's Table 3 in SI with both extensions off.
struct ContactParams {
  double kn = 10.0;          // N/m
  double kt = 2.5;           // N/m
  double cn = 1.0e-5;        // kg/s
  double ct = 0.5e-5;        // kg/s
  double friction = 0.5095;  // Coulomb coefficient, tan(27 deg)
  /// Rolling-resistance coefficient mu_r (dimensionless): the couple is capped
  /// at mu_r R* Fn (kernels/rolling_resistance.hpp). 0: off.
  double rolling_friction = 0.0;
  /// Work of adhesion w (J/m^2 = N/m): the pull-off force is 2 pi w R*
  /// (kernels/cohesion.hpp). 0: off.
  double cohesion = 0.0;
  /// Reach of the cohesive neck beyond contact, as a fraction of R*
  /// (dimensionless): surfaces separating with a gap below cohesion_range R*
  /// are still pulled, by 2 pi w R* falling linearly to zero at that gap;
  /// approaching surfaces feel nothing (kernels/cohesion.hpp). 0: the pull acts
  /// only while they touch.
  double cohesion_range = 0.0;
};

/// Rotates a history vector into the current contact plane, keeping its length,
/// so a rotating contact neither loses nor gains what it stores.
inline Vec3 rotate_into_plane(const Vec3& v, const Vec3& n) {
  const double len2 = v.squaredNorm();
  if (len2 == 0.0) return v;
  const Vec3 in_plane = v - v.dot(n) * n;
  const double in_len2 = in_plane.squaredNorm();
  // One square root of the ratio instead of one per length.
  return in_len2 > 0.0 ? Vec3(in_plane * std::sqrt(len2 / in_len2)) : Vec3(Vec3::Zero());
}

/// The paper's contact law (Table 3): linear spring and dashpot in the normal
/// direction; incremental linear spring and dashpot in the tangential direction,
/// rotated with the contact plane and capped by Coulomb friction. Damping
/// coefficients are absolute (kg/s), as in the paper. `attraction` (N, >= 0) is
/// a cohesive pull added to the normal force; Coulomb's cap stays on the
/// repulsive spring-dashpot part. Returns that repulsive part in `repulsion`.
inline Vec3 linear_spring_dashpot_force(const ContactGeometry& g, const PairKinematics& k, const ContactParams& p,
                                        double dt, ContactHistory& h, double attraction, double& repulsion) {
  const Vec3& n = g.normal;
  const double vn = k.relative_velocity.dot(n);  // > 0: separating
  const Vec3 vt = k.relative_velocity - vn * n;

  // Positive = repulsive. Not clamped at zero: the linear dashpot then gives
  // exactly the restitution of the paper's Eq. 2.
  const double fn = p.kn * g.overlap - p.cn * vn;
  repulsion = fn;

  Vec3 s = rotate_into_plane(h.tangential_spring, n);
  s += vt * dt;

  Vec3 ft = p.kt * s + p.ct * vt;
  const double ft_max = p.friction * std::max(fn, 0.0);
  const double ft_len2 = ft.squaredNorm();
  // Squared lengths compared: a sticking contact (most of them in a packed bed)
  // needs no square root.
  if (ft_len2 > ft_max * ft_max) {
    // Sliding: cap at mu*Fn and shorten the spring to match the capped force.
    const double ft_len = std::sqrt(ft_len2);
    ft = ft_len > 0.0 ? Vec3(ft * (ft_max / ft_len)) : Vec3(Vec3::Zero());
    // With kt = 0 (a purely viscous law) there is no spring to shorten.
    s = p.kt > 0.0 ? Vec3((ft - p.ct * vt) / p.kt) : Vec3(Vec3::Zero());
  }
  h.tangential_spring = s;
  return -(fn - attraction) * n + ft;
}

/// One touching pair of a batch (kernels/pair_force_batch.hpp), by component:
/// the contact normal and overlap, the velocity of j's surface point relative
/// to i's, and the tangential spring, which the law replaces; the law writes
/// the force on i.
struct LaneContact {
  double nx, ny, nz, overlap;
  double vx, vy, vz;
  double sx, sy, sz;
  double fx, fy, fz;
};

/// linear_spring_dashpot_force without attraction, for one lane of a batch:
/// the same IEEE operations in the same order (Eigen sums a 3-vector's dot
/// product as (x + y) + z), with the branches as selects of values computed
/// on both sides, so that the compiler can run several pairs at once in vector
/// registers and still give the bits of the pair-by-pair law. Build flags keep
/// the compiler from fusing multiplications and additions (cmake/Arch.cmake).
inline void linear_spring_dashpot_lane(const ContactParams& p, double dt, LaneContact& c) {
  const double vn = (c.vx * c.nx + c.vy * c.ny) + c.vz * c.nz;
  const double vtx = c.vx - vn * c.nx, vty = c.vy - vn * c.ny, vtz = c.vz - vn * c.nz;
  const double fn = p.kn * c.overlap - p.cn * vn;

  // rotate_into_plane
  const double len2 = (c.sx * c.sx + c.sy * c.sy) + c.sz * c.sz;
  const double sn = (c.sx * c.nx + c.sy * c.ny) + c.sz * c.nz;
  const double ipx = c.sx - sn * c.nx, ipy = c.sy - sn * c.ny, ipz = c.sz - sn * c.nz;
  const double in_len2 = (ipx * ipx + ipy * ipy) + ipz * ipz;
  const double stretch = std::sqrt(len2 / in_len2);
  const bool keep = len2 == 0.0;
  const bool in_plane = in_len2 > 0.0;
  const double rotated_x = ipx * stretch, rotated_y = ipy * stretch, rotated_z = ipz * stretch;
  double sx = keep ? c.sx : in_plane ? rotated_x : 0.0;
  double sy = keep ? c.sy : in_plane ? rotated_y : 0.0;
  double sz = keep ? c.sz : in_plane ? rotated_z : 0.0;
  sx = sx + vtx * dt;
  sy = sy + vty * dt;
  sz = sz + vtz * dt;

  double ftx = p.kt * sx + p.ct * vtx, fty = p.kt * sy + p.ct * vty, ftz = p.kt * sz + p.ct * vtz;
  const double ft_max = p.friction * (fn < 0.0 ? 0.0 : fn);  // std::max(fn, 0.0)
  const double ft_len2 = (ftx * ftx + fty * fty) + ftz * ftz;
  const bool sliding = ft_len2 > ft_max * ft_max;
  const double ft_len = std::sqrt(ft_len2);
  const double cap = ft_max / ft_len;
  const bool capped = ft_len > 0.0;
  const double scaled_x = ftx * cap, scaled_y = fty * cap, scaled_z = ftz * cap;
  const double cx = capped ? scaled_x : 0.0, cy = capped ? scaled_y : 0.0, cz = capped ? scaled_z : 0.0;
  const bool spring = p.kt > 0.0;
  const double shortened_x = (cx - p.ct * vtx) / p.kt;
  const double shortened_y = (cy - p.ct * vty) / p.kt;
  const double shortened_z = (cz - p.ct * vtz) / p.kt;
  const double rx = spring ? shortened_x : 0.0;
  const double ry = spring ? shortened_y : 0.0;
  const double rz = spring ? shortened_z : 0.0;
  ftx = sliding ? cx : ftx;
  fty = sliding ? cy : fty;
  ftz = sliding ? cz : ftz;
  c.sx = sliding ? rx : sx;
  c.sy = sliding ? ry : sy;
  c.sz = sliding ? rz : sz;
  const double push = -fn;
  c.fx = push * c.nx + ftx;
  c.fy = push * c.ny + fty;
  c.fz = push * c.nz + ftz;
}

/// The paper's law alone: model "linear".
struct LinearSpringDashpot {
  using Params = ContactParams;
  static constexpr const char* name = "linear";
  /// Whether the model reads and writes ContactHistory::rolling_torque; every
  /// model says so, and the contact lists keep that column only when it does.
  static constexpr bool keeps_rolling_torque = false;

  ContactForce operator()(const ContactGeometry& g, const PairKinematics& k, const Params& p, double dt,
                          ContactHistory& h) const {
    double repulsion = 0.0;
    return {linear_spring_dashpot_force(g, k, p, dt, h, 0.0, repulsion), Vec3::Zero()};
  }
  /// The same law for one lane of a batch (the batched pair pass).
  static void lane(const Params& p, double dt, LaneContact& c) { linear_spring_dashpot_lane(p, dt, c); }
};

}  // namespace regolith
