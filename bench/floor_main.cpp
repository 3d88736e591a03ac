// What a plain step of B1 costs on this machine: a step written for beds of
// lone spheres and nothing else, timed beside the engine's on the same
// specimen. It is a yardstick for issue 7's targets, not a solver and not a
// lower bound (it is the loop one writes first): one thread, forces added
// straight into each sphere in list order (the sums' order then depends on the
// list, so a second thread would need atomics or colouring and would give
// other bits), no slots, no records, no clumps, no orientations, plane walls
// (three settled, two flowing), and the engine's own contact list kept for
// the whole run (it stops with an error if a sphere moves far enough for the
// list to miss a pair).
// The law is the engine's (linear_spring_dashpot_lane), so the work per
// contact is the same. It prints both kinetic energies and contact counts
// after the same steps, and exits 1 if they disagree: the two must have done
// the same physics.
//
//   regolith_floor --elements 30000 --phase settled --steps 640
//   (a settled bed of 30,000 spheres outgrows the list in about 700 steps;
//   flowing, in about 190)
#include "bench/columns.hpp"
#include "kernels/contact_law.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith::bench {
namespace {

/// A sphere's state, in the order the opening pass reads it.
struct alignas(32) SphereState {
  double x, y, z, r;
  double vx, vy, vz;
  double wx, wy, wz;
  double inverse_mass, inverse_inertia;
};

struct Load {
  double fx, fy, fz, tx, ty, tz;
};

struct FloorPair {
  std::uint32_t i, j;
  double oy;  // y offset of j's image (B1 is periodic in y only)
};

struct FloorWall {
  double px, pz, nx, nz;  // a plane x = px or z = pz with an x or z normal
};

struct FloorBed {
  std::vector<SphereState> sphere;
  std::vector<Load> load;
  std::vector<FloorPair> pair;
  std::vector<double> spring;       // 3 per pair
  std::vector<double> wall_spring;  // 3 per sphere and wall
  std::vector<FloorWall> wall;
  std::vector<double> x0, y0, z0, margin;  // where the engine's list was built, and each sphere's share of its skin
  ContactParams law;
  double gz = 0.0, dt = 0.0;
  std::size_t touching = 0;  // pairs touching in the last step
};

FloorBed floor_bed_of(const Simulation& sim) {
  const ClumpStore& c = sim.clumps();
  const ElementStore& e = sim.elements();
  const ContactStore& cs = sim.contacts();
  if (c.size() != e.size()) throw std::invalid_argument("the floor runs beds of lone spheres only");
  FloorBed b;
  b.law = sim.params().contact;
  b.gz = sim.params().gravity.z();
  b.dt = sim.params().time_step;
  const std::size_t n = e.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 &x = e.position[k], &v = c.velocity[k], &w = c.angular_velocity[k];
    b.sphere.push_back({x.x(), x.y(), x.z(), e.radius[k], v.x(), v.y(), v.z(), w.x(), w.y(), w.z(), 1.0 / c.mass[k],
                        1.0 / c.inertia[k].x()});
  }
  b.load.assign(n, Load{});
  for (std::size_t p = 0; p < cs.size(); ++p) {
    b.pair.push_back({cs.first[p], cs.second[p], cs.image_offset(p).y()});
    for (int a = 0; a < 3; ++a) b.spring.push_back(cs.tangential_spring[p][a]);
  }
  // The active walls, and where each engine wall is among them.
  std::vector<std::size_t> floor_wall(sim.walls().size(), SIZE_MAX);
  for (std::size_t k = 0; k < sim.walls().size(); ++k) {
    const Wall& w = sim.walls()[k];
    if (!w.active(sim.time())) continue;
    if (w.bounded() || w.normal.y() != 0.0 || (w.normal.x() != 0.0) == (w.normal.z() != 0.0))
      throw std::invalid_argument("the floor takes unbounded walls normal to x or z only");
    floor_wall[k] = b.wall.size();
    b.wall.push_back({w.point.x(), w.point.z(), w.normal.x(), w.normal.z()});
  }
  // The wall springs, from the engine's dense (wall-major) table of them.
  b.wall_spring.assign(3 * n * b.wall.size(), 0.0);
  const DynamicState state = sim.dynamic_state();
  for (std::size_t w = 0; w < floor_wall.size(); ++w)
    if (floor_wall[w] != SIZE_MAX)
      for (std::size_t k = 0; k < n; ++k)
        for (int a = 0; a < 3; ++a)
          b.wall_spring[3 * (k * b.wall.size() + floor_wall[w]) + a] = state.wall_spring[w * n + k][a];
  for (std::size_t k = 0; k < n; ++k) {
    b.x0.push_back(state.position_at_rebuild[k].x());
    b.y0.push_back(state.position_at_rebuild[k].y());
    b.z0.push_back(state.position_at_rebuild[k].z());
    b.margin.push_back(state.clump_margin[k]);
  }
  return b;
}

/// The law on one contact: n from i towards j (or the wall), u the velocity of
/// j's surface relative to i's; s the spring, replaced; returns the force on i.
inline void contact(const ContactParams& law, double dt, double nx, double ny, double nz, double overlap, double ux,
                    double uy, double uz, double* s, double& fx, double& fy, double& fz) {
  LaneContact c{nx, ny, nz, overlap, ux, uy, uz, s[0], s[1], s[2], 0.0, 0.0, 0.0};
  linear_spring_dashpot_lane(law, dt, c);
  s[0] = c.sx, s[1] = c.sy, s[2] = c.sz;
  fx = c.fx, fy = c.fy, fz = c.fz;
}

void kick(FloorBed& b, double h) {
  const double gh = b.gz * h;
  for (std::size_t k = 0; k < b.sphere.size(); ++k) {
    SphereState& s = b.sphere[k];
    const Load& l = b.load[k];
    const double a = s.inverse_mass * h, t = s.inverse_inertia * h;
    s.vx += l.fx * a, s.vy += l.fy * a, s.vz += l.fz * a + gh;
    s.wx += l.tx * t, s.wy += l.ty * t, s.wz += l.tz * t;
  }
}

void forces(FloorBed& b) {
  const double dt = b.dt;
  for (std::size_t k = 0; k < b.sphere.size(); ++k) {
    SphereState& s = b.sphere[k];
    s.x += s.vx * dt, s.y += s.vy * dt, s.z += s.vz * dt;
    b.load[k] = Load{};
  }
  const SphereState* sp = b.sphere.data();
  Load* load = b.load.data();
  std::size_t touching = 0;
  for (std::size_t p = 0; p < b.pair.size(); ++p) {
    const FloorPair& q = b.pair[p];
    const SphereState &a = sp[q.i], &c = sp[q.j];
    const double dx = c.x - a.x, dy = (c.y + q.oy) - a.y, dz = c.z - a.z;
    const double dist2 = dx * dx + dy * dy + dz * dz, touch = a.r + c.r;
    double* spring = &b.spring[3 * p];
    if (dist2 >= touch * touch) {
      spring[0] = spring[1] = spring[2] = 0.0;
      continue;
    }
    ++touching;
    const double dist = std::sqrt(dist2), inverse = 1.0 / dist;
    const double nx = dx * inverse, ny = dy * inverse, nz = dz * inverse, overlap = touch - dist;
    const double li = a.r - 0.5 * overlap, lj = -(c.r - 0.5 * overlap);  // levers along n
    // v + w x (l n) on each side.
    const double ux = (c.vx + lj * (c.wy * nz - c.wz * ny)) - (a.vx + li * (a.wy * nz - a.wz * ny));
    const double uy = (c.vy + lj * (c.wz * nx - c.wx * nz)) - (a.vy + li * (a.wz * nx - a.wx * nz));
    const double uz = (c.vz + lj * (c.wx * ny - c.wy * nx)) - (a.vz + li * (a.wx * ny - a.wy * nx));
    double fx, fy, fz;
    contact(b.law, dt, nx, ny, nz, overlap, ux, uy, uz, spring, fx, fy, fz);
    // Torque on i: li n x F; on j: lj n x (-F).
    const double tx = ny * fz - nz * fy, ty = nz * fx - nx * fz, tz = nx * fy - ny * fx;
    Load &la = load[q.i], &lc = load[q.j];
    la.fx += fx, la.fy += fy, la.fz += fz, la.tx += li * tx, la.ty += li * ty, la.tz += li * tz;
    lc.fx -= fx, lc.fy -= fy, lc.fz -= fz, lc.tx -= lj * tx, lc.ty -= lj * ty, lc.tz -= lj * tz;
  }
  b.touching = touching;
  const std::size_t walls = b.wall.size();
  for (std::size_t k = 0; k < b.sphere.size(); ++k) {
    const SphereState& s = sp[k];
    for (std::size_t w = 0; w < walls; ++w) {
      const FloorWall& wall = b.wall[w];
      const double height = (s.x - wall.px) * wall.nx + (s.z - wall.pz) * wall.nz;
      double* spring = &b.wall_spring[3 * (k * walls + w)];
      if (height >= s.r) {
        spring[0] = spring[1] = spring[2] = 0.0;
        continue;
      }
      const double nx = -wall.nx, nz = -wall.nz, overlap = s.r - height, l = s.r - 0.5 * overlap;
      // Minus the sphere's surface velocity v + w x (l n), n = (nx, 0, nz).
      const double ux = -(s.vx + l * (s.wy * nz)), uy = -(s.vy + l * (s.wz * nx - s.wx * nz)),
                   uz = -(s.vz - l * (s.wy * nx));
      double fx, fy, fz;
      contact(b.law, b.dt, nx, 0.0, nz, overlap, ux, uy, uz, spring, fx, fy, fz);
      Load& ls = load[k];
      ls.fx += fx, ls.fy += fy, ls.fz += fz;
      ls.tx += l * (-nz * fy), ls.ty += l * (nz * fx - nx * fz), ls.tz += l * (nx * fy);
    }
  }
}

/// Whether the engine's list still holds every pair that can touch: the
/// engine's own rule, the two largest (displacement - margin) summing below 0.
bool list_holds(const FloorBed& b) {
  double first = -std::numeric_limits<double>::infinity(), second = first;
  for (std::size_t k = 0; k < b.sphere.size(); ++k) {
    const SphereState& s = b.sphere[k];
    const double d = std::sqrt((s.x - b.x0[k]) * (s.x - b.x0[k]) + (s.y - b.y0[k]) * (s.y - b.y0[k]) +
                               (s.z - b.z0[k]) * (s.z - b.z0[k])) -
                     b.margin[k];
    if (d > first) {
      second = first;
      first = d;
    } else {
      second = std::max(second, d);
    }
  }
  return first + second < 0.0;
}

double kinetic_energy(const FloorBed& b) {
  double e = 0.0;
  for (const SphereState& s : b.sphere)
    e += 0.5 * (s.vx * s.vx + s.vy * s.vy + s.vz * s.vz) / s.inverse_mass +
         0.5 * (s.wx * s.wx + s.wy * s.wy + s.wz * s.wz) / s.inverse_inertia;
  return e;
}

int run(int argc, char** argv) {
  std::map<std::string, std::string> o{{"elements", "30000"}, {"phase", "settled"}, {"steps", "2000"}};
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string key = argv[k];
    if (key.rfind("--", 0) != 0 || !o.count(key.substr(2))) throw std::invalid_argument("unknown option " + key);
    o[key.substr(2)] = argv[k + 1];
  }
  ColumnSpec spec;
  spec.elements = std::stoul(o["elements"]);
  spec.phase = parse_phase(o["phase"]);
  spec.threads = 1;
  const std::size_t steps = std::stoul(o["steps"]);
  Column col = make_column(spec);
  Simulation& sim = *col.sim;
  FloorBed bed = floor_bed_of(sim);
  const std::size_t n = bed.sphere.size();
  // The engine's forces of its last step are where its next step starts from.
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 &f = sim.clumps().force[k], &t = sim.clumps().torque[k];
    bed.load[k] = {f.x(), f.y(), f.z(), t.x(), t.y(), t.z()};
  }

  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < steps; ++s) {
    kick(bed, 0.5 * bed.dt);
    forces(bed);
    kick(bed, 0.5 * bed.dt);
    // Every 64 steps (a sphere of B1 moves far less than its margin in 64).
    if ((s + 1) % 64 == 0 && !list_holds(bed))
      throw std::runtime_error("after " + std::to_string(s + 1) +
                               " steps the spheres had moved beyond the list's skin: fewer --steps");
  }
  const double floor_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!list_holds(bed)) throw std::runtime_error("the spheres moved beyond the list's skin: fewer --steps");
  const auto t1 = std::chrono::steady_clock::now();
  sim.step(steps);
  const double engine_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const double es = static_cast<double>(n) * static_cast<double>(steps);
  const double floor_energy = kinetic_energy(bed), engine_energy = sim.kinetic_energy();
  const double energy_gap = std::abs(floor_energy - engine_energy) / engine_energy;
  std::printf(
      "{\"elements\": %zu, \"phase\": \"%s\", \"steps\": %zu, \"candidate_pairs\": %zu, "
      "\"floor_ns_per_element_step\": %.2f, \"engine_ns_per_element_step\": %.2f, "
      "\"floor_kinetic_energy\": %.9g, \"engine_kinetic_energy\": %.9g, \"kinetic_energy_gap\": %.2e, "
      "\"floor_contacts_per_element\": %.4f, \"engine_contacts_per_element\": %.4f}\n",
      n, o["phase"].c_str(), steps, bed.pair.size(), 1e9 * floor_s / es, 1e9 * engine_s / es, floor_energy,
      engine_energy, energy_gap, 2.0 * static_cast<double>(bed.touching) / static_cast<double>(n),
      2.0 * static_cast<double>(sim.touching_pairs()) / static_cast<double>(n));
  // The yardstick counts only if it did the engine's physics: the two differ
  // in the order of their sums alone, which over a few hundred steps moves
  // the kinetic energy by parts in 10^8 or less.
  if (!(energy_gap < 1e-6) || bed.touching != sim.touching_pairs()) {
    std::fprintf(stderr,
                 "regolith_floor: the floor and the engine disagree (kinetic energy %.3e apart, %zu against %zu "
                 "touching pairs)\n",
                 energy_gap, bed.touching, sim.touching_pairs());
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace regolith::bench

int main(int argc, char** argv) {
  try {
    return regolith::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith_floor: %s\n", e.what());
    return 1;
  }
}
