#include "engine/simulation.hpp"

#include "engine/integrator.hpp"
#include "kernels/reduction.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

namespace regolith {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw SetupError(what);
}

// For fixed messages: no std::string is built unless the check fails (step()
// checks on every call, and a step must not allocate).
void require(bool ok, const char* what) {
  if (!ok) throw SetupError(what);
}

/// The element sums' destination, or none (an empty span) when they are not kept.
std::span<Vec3> element_sums(bool keep, std::vector<Vec3>& sums) {
  return keep ? std::span<Vec3>(sums) : std::span<Vec3>();
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

Simulation::Simulation(SimulationParams params)
    : params_(std::move(params)),
      exec_(params_.threads),
      warn_([](const std::string& m) { std::cerr << "regolith: warning: " << m << "\n"; }) {}

TemplateId Simulation::add_template(ClumpTemplate shape) {
  require(!initialized_, "add_template: the system is already initialized");
  require(shape.size() > 0 && shape.mass > 0.0 && (shape.inertia.array() > 0.0).all(),
          "add_template: a template needs spheres, a positive mass and positive principal moments");
  templates_.push_back(std::move(shape));
  return static_cast<TemplateId>(templates_.size() - 1);
}

ClumpId Simulation::add_clump(TemplateId shape, const ClumpInit& init) {
  require(!initialized_, "add_clump: the system is already initialized");
  require(shape < templates_.size(), "add_clump: unknown template " + std::to_string(shape));
  require(init.position.allFinite() && init.velocity.allFinite() && init.angular_velocity.allFinite(),
          "add_clump: non-finite position or velocity for clump " + std::to_string(clumps_.size()));
  const ClumpTemplate& t = templates_[shape];
  const auto id = static_cast<ClumpId>(clumps_.size());
  clumps_.position.push_back(init.position);
  clumps_.orientation.push_back(init.orientation.normalized());
  clumps_.velocity.push_back(init.fixed ? Vec3::Zero() : init.velocity);
  clumps_.angular_velocity.push_back(init.fixed ? Vec3::Zero() : init.angular_velocity);
  clumps_.mass.push_back(t.mass);
  clumps_.inertia.push_back(t.inertia);
  clumps_.inverse_inertia.push_back(t.inertia.cwiseInverse());
  clumps_.force.push_back(Vec3::Zero());
  clumps_.torque.push_back(Vec3::Zero());
  clumps_.fixed.push_back(init.fixed ? 1 : 0);
  clumps_.shape.push_back(shape);
  clumps_.first_element.push_back(static_cast<ElementId>(elements_.size()));
  clumps_.element_count.push_back(static_cast<std::uint32_t>(t.size()));
  clumps_.image.push_back(Image::Zero());
  const RotationMatrix r = RotationMatrix::of(clumps_.orientation.back());
  for (std::size_t k = 0; k < t.size(); ++k) {
    elements_.position.push_back((Xyz::of(init.position) + r * Xyz::of(t.offsets[k])).vec());
    elements_.radius.push_back(t.radii[k]);
    elements_.owner.push_back(id);
    elements_.body_offset.push_back(t.offsets[k]);
    elements_.force.push_back(Vec3::Zero());
    elements_.torque.push_back(Vec3::Zero());
  }
  return id;
}

std::size_t Simulation::add_wall(Wall wall) {
  require(!initialized_, "add_wall: the system is already initialized");
  require(wall.point.allFinite() && wall.normal.allFinite() && wall.normal.norm() > 0.0,
          "boundary '" + wall.name + "': point and normal must be finite, normal non-zero");
  require((wall.lo.array() <= wall.hi.array()).all(), "boundary '" + wall.name + "': lo must not exceed hi");
  wall.normal.normalize();
  walls_.push_back(std::move(wall));
  return walls_.size() - 1;
}

void Simulation::set_periodic(int axis, double lo, double hi) {
  require(!initialized_, "set_periodic: the system is already initialized");
  require(axis >= 0 && axis < 3, "set_periodic: axis must be 0, 1 or 2");
  const char* names[] = {"periodic.x", "periodic.y", "periodic.z"};
  require(std::isfinite(lo) && std::isfinite(hi) && hi > lo,
          std::string(names[axis]) + ": need min < max (got [" + num(lo) + ", " + num(hi) + "])");
  box_.periodic[axis] = true;
  box_.lo[axis] = lo;
  box_.hi[axis] = hi;
}

void Simulation::set_fixed(ClumpId clump, bool fixed) {
  clumps_.fixed.at(clump) = fixed ? 1 : 0;
  if (fixed) {
    clumps_.velocity[clump].setZero();
    clumps_.angular_velocity[clump].setZero();
  }
}

void Simulation::validate() const {
  const SimulationParams& p = params_;
  const ContactParams& c = p.contact;
  require(std::isfinite(p.time_step) && p.time_step > 0.0, "time_step must be > 0 (got " + num(p.time_step) + ")");
  require(p.gravity.allFinite(), "gravity must be finite");
  require(std::isfinite(c.kn) && c.kn > 0.0, "contact.kn must be > 0 N/m (got " + num(c.kn) + ")");
  require(std::isfinite(c.kt) && c.kt >= 0.0, "contact.kt must be >= 0 N/m (got " + num(c.kt) + ")");
  require(std::isfinite(c.cn) && c.cn >= 0.0, "contact.cn must be >= 0 kg/s (got " + num(c.cn) + ")");
  require(std::isfinite(c.ct) && c.ct >= 0.0, "contact.ct must be >= 0 kg/s (got " + num(c.ct) + ")");
  require(std::isfinite(c.friction) && c.friction >= 0.0,
          "contact.friction must be >= 0 (got " + num(c.friction) + ")");
  require(p.skin >= 0.0 && std::isfinite(p.skin), "skin must be >= 0 m (got " + num(p.skin) + ")");
  require(model_ != nullptr, "contact.model: unknown model '" + p.contact_model + "'");
  require(std::isfinite(c.rolling_friction) && c.rolling_friction >= 0.0,
          "contact.rolling_friction must be >= 0 (got " + num(c.rolling_friction) + ")");
  require(std::isfinite(c.cohesion) && c.cohesion >= 0.0,
          "contact.cohesion must be >= 0 J/m^2 (got " + num(c.cohesion) + ")");
  require(c.rolling_friction == 0.0 || model_->uses_rolling_friction,
          "contact.rolling_friction is set but contact.model '" + p.contact_model + "' has no rolling resistance");
  require(std::isfinite(c.cohesion_range) && c.cohesion_range >= 0.0 && c.cohesion_range <= 1.0,
          "contact.cohesion_range must be in [0, 1] (a fraction of R*; got " + num(c.cohesion_range) + ")");
  require(c.cohesion == 0.0 || model_->uses_cohesion,
          "contact.cohesion is set but contact.model '" + p.contact_model + "' has no cohesion");
  require(!clumps_.position.empty(), "the system has no clumps");
}

void Simulation::initialize() {
  require(!initialized_, "initialize: already initialized");
  model_ =
      params_.contact_model == "auto" ? &contact_model_for(params_.contact) : find_contact_model(params_.contact_model);
  validate();

  std::vector<ClumpTemplate> used;
  std::vector<std::uint8_t> seen(templates_.size(), 0);
  for (TemplateId t : clumps_.shape)
    if (!seen[t]) {
      seen[t] = 1;
      used.push_back(templates_[t]);
    }
  stability_ = time_step_limit(used, params_.contact);
  if (params_.time_step > params_.max_time_step_fraction * stability_.time_step)
    throw SetupError("time_step " + num(params_.time_step) + " s is above the stability limit " +
                     num(stability_.time_step) + " s set by the " + stability_.reason +
                     "; reduce time_step or soften/undamp the contact");
  if (params_.time_step > params_.warn_time_step_fraction * stability_.time_step)
    warn_("time_step " + num(params_.time_step) + " s is " + num(params_.time_step / stability_.time_step) +
          " of the single-contact stability limit (" + stability_.reason +
          "); elements with several contacts may go unstable");

  // Stored positions drift unwrapped (see rebuild_contacts) until a clump is
  // kDriftPeriods periods outside the box; then all are wrapped back. A pair's
  // image shift, the difference of its clumps' periods plus at most a thin
  // box's few, then stays far inside the byte the list stores it in. The
  // trigger reads positions only, so the wraps come at the same steps whatever
  // the skin.
  constexpr double kDriftPeriods = 32.0;
  for (int a = 0; a < 3; ++a)
    if (box_.periodic[a]) {
      drift_lo_[a] = box_.lo[a] - kDriftPeriods * box_.length(a);
      drift_hi_[a] = box_.hi[a] + kDriftPeriods * box_.length(a);
    }
  const auto [r_min, r_max] = std::minmax_element(elements_.radius.begin(), elements_.radius.end());
  skin_ = params_.skin > 0.0 ? params_.skin : 0.2 * *r_min;
  // Pairs within the cohesive neck's reach of each other pull while apart, so
  // they must be candidates too: the list's cut-off grows by the largest reach
  // (R* is at most half the largest radius). Wall contacts have no neck.
  neck_reach_ = params_.contact.cohesion > 0.0 ? params_.contact.cohesion_range * 0.5 * *r_max : 0.0;

  for (int a = 0; a < 3; ++a) {
    if (!box_.periodic[a]) continue;
    for (const ClumpTemplate& t : used)
      if (2.0 * t.bounding_radius() > box_.length(a)) {
        warn_("a clump (" + num(2.0 * t.bounding_radius()) + " m across) is larger than the periodic length " +
              num(box_.length(a)) + " m along axis " + std::to_string(a) +
              ": it cannot touch its own image (same-clump pairs are excluded)");
        break;
      }
  }

  // Element records pay where most clumps are single spheres: each costs an
  // element's placement two cache lines written, and saves its pairs' gathers
  // from six arrays. With ten spheres to a clump, the clumps' pairs are too
  // few to repay it (docs/benchmark-history.md, twenty-second round).
  if (2 * clumps_.size() >= elements_.size()) elements_.record.resize(elements_.size());
  elements_.shrink_to_fit();
  clumps_.shrink_to_fit();
  wall_slots_ = spare_wall_slots_ = WallSlotList{};
  for (bool* keeps : {&contacts_.keeps_rolling_torque, &previous_history_.keeps_rolling_torque,
                      &wall_slots_.keeps_rolling_torque, &spare_wall_slots_.keeps_rolling_torque})
    *keeps = model_->keeps_rolling_torque;
  wall_active_.assign(walls_.size(), 1);
  initialized_ = true;
  rebuild_contacts();
  check_initial_overlaps();
  compute_forces(0.0);  // no time has passed: tangential springs start unstretched
}

BodyView Simulation::body_view() const {
  return {elements_.position, elements_.radius,         elements_.owner, clumps_.position,
          clumps_.velocity,   clumps_.angular_velocity, elements_.record};
}

void Simulation::wall_passes(const BodyView& body, double dt) {
  model_->wall_pass(exec_, body, walls_, wall_active_, params_.contact, dt, wall_slots_.view());
}

void Simulation::check_initial_overlaps() const {
  const double tol = params_.max_initial_overlap;
  for (std::size_t p = 0; p < contacts_.size(); ++p) {
    const ElementId i = contacts_.first[p];
    const ElementId j = contacts_.second[p];
    const double dist = (elements_.position[j] + contacts_.image_offset(p) - elements_.position[i]).norm();
    const double overlap = elements_.radius[i] + elements_.radius[j] - dist;
    const double limit = tol * std::min(elements_.radius[i], elements_.radius[j]);
    if (overlap > limit)
      throw SetupError("initial placement: elements " + std::to_string(i) + " (clump " +
                       std::to_string(elements_.owner[i]) + ") and " + std::to_string(j) + " (clump " +
                       std::to_string(elements_.owner[j]) + ") overlap by " + num(overlap) + " m, more than " +
                       num(tol) + " of the smaller radius");
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (!walls_[w].active(time_)) continue;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      ContactGeometry g{};
      if (walls_[w].touch(elements_.position[e], elements_.radius[e], g) && g.overlap > tol * elements_.radius[e])
        throw SetupError("initial placement: element " + std::to_string(e) + " (clump " +
                         std::to_string(elements_.owner[e]) + ") overlaps boundary '" + walls_[w].name + "' by " +
                         num(g.overlap) + " m");
    }
  }
}

namespace {
// A fast clump's margin lasts this many steps at the speed it has at a rebuild,
constexpr double kMarginSteps = 50.0;
// up to this many skins. Sixteen for clumps of several elements, since the clump
// search keeps a few far-reaching clumps out of its cells
// (kernels/clump_search.cpp): a grain bouncing or spinning above a settled
// column no longer forces a rebuild of everything every 20-30 steps
// (docs/benchmark-history.md, twelfth round). Two for lone spheres, whose search over
// element cells sizes every cell for the furthest reach. More steps than 50
// give every moving clump more candidate pairs and cost far more.
constexpr double kMaxMarginSkins = 16.0;
constexpr double kMaxMarginSkinsLoneSphere = 2.0;
}  // namespace

void Simulation::set_clump_margins() {
  // A clump's margin is its share of the cut-off beyond touching: a pair is a
  // candidate while its gap is below the two margins. Half the skin each, or
  // for a fast clump what it covers in kMarginSteps at its present speed (at
  // most kMaxMarginSkins skins, kMaxMarginSkinsLoneSphere for a lone sphere):
  // a few falling or bouncing grains then last as many steps as the rest, and
  // only the pairs around them grow.
  const double base = 0.5 * skin_;
  const double steps_time = kMarginSteps * params_.time_step;
  clump_margin_.resize(clumps_.size());
  exec_.for_each(clumps_.size(), 1024, [&](std::size_t c) {
    double arm = 0.0;
    for (ElementId e = clumps_.first_element[c]; e < clumps_.first_element[c] + clumps_.element_count[c]; ++e)
      arm = std::max(arm, (elements_.position[e] - clumps_.position[c]).norm());
    const double speed = clumps_.fixed[c] ? 0.0 : clumps_.velocity[c].norm() + clumps_.angular_velocity[c].norm() * arm;
    const double cap = (clumps_.element_count[c] > 1 ? kMaxMarginSkins : kMaxMarginSkinsLoneSphere) * skin_;
    clump_margin_[c] = std::clamp(speed * steps_time, base, cap);
  });
  // The search takes the cut-off as radii grown by the margins, and half the
  // neck's reach on either side.
  reach_radius_.resize(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e)
    reach_radius_[e] = elements_.radius[e] + clump_margin_[elements_.owner[e]] + 0.5 * neck_reach_;
}

void Simulation::rebuild_contacts(bool wrap_first) {
  // Positions are not wrapped back into the periodic box at every rebuild: the
  // search bins each element into it, and pairs carry the image shift.
  // Wrapping at each rebuild would round a clump's position at a moment that
  // depends on the skin and the margins, and so make the results depend on
  // them; unwrapped, the schedule of rebuilds changes nothing but the run time
  // (wrap_into_box has a trigger of its own, and runs here when it fires).
  // The list is rebuilt in place, its history merged from a copy of the pairs
  // that carry one, keyed by the image counts the list was built with.
  keep_pairs_with_history(exec_, contacts_, elements_.owner, clumps_.image, previous_history_);
  if (wrap_first) wrap_into_box();
  set_clump_margins();
  const NeighborInput in{elements_.position, reach_radius_, elements_.owner, clumps_.image};
  build_contact_list(exec_, in, box_, 0.0, grid_, previous_history_, contacts_);
  position_at_rebuild_ = elements_.position;
  build_wall_slots();
  ++rebuilds_;
}

void Simulation::wrap_into_box() {
  for (std::size_t c = 0; c < clumps_.size(); ++c) {
    const Image w = box_.wrap_count(clumps_.position[c]);
    if (w.isZero()) continue;
    clumps_.position[c] -= box_.offset(w);
    clumps_.image[c] += w;
  }
  place_elements(exec_, clumps_, elements_);
}

bool Simulation::list_may_be_stale(const ListStaleness& moved) const {
  // With a hair of margin for the rounding of the displacements.
  const double hair = 1e-9 * skin_;
  return moved.pair_first + moved.pair_second >= -hair || moved.wall >= -hair;
}

void Simulation::build_wall_slots() {
  // Until the next rebuild every element stays within twice its clump's margin
  // of where it is now.
  build_wall_slot_list(exec_, walls_,
                       WallSlotInput{position_at_rebuild_, elements_.radius, elements_.owner, clump_margin_},
                       wall_slots_, spare_wall_slots_);
  std::swap(wall_slots_, spare_wall_slots_);
}

void Simulation::update_wall_activity() {
  WallSlotList& slots = wall_slots_;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const bool active = walls_[w].active(time_);
    if (!active && wall_active_[w])
      for (std::size_t k = 0; k < slots.size(); ++k) {
        if (slots.wall[k] != w) continue;
        slots.tangential_spring[k].setZero();
        if (slots.keeps_rolling_torque) slots.rolling_torque[k].setZero();
        slots.live[k] = 1;
      }
    wall_active_[w] = active ? 1 : 0;
  }
}

void Simulation::pair_pass(double dt, bool keep_element_sums) {
  model_->pair_pass(
      exec_, body_view(), params_.contact, dt, contacts_,
      RowSums{ClumpRanges{clumps_.first_element, clumps_.element_count}, clumps_.force, clumps_.torque,
              element_sums(keep_element_sums, elements_.force), element_sums(keep_element_sums, elements_.torque)});
}

void Simulation::compute_contact_forces(double elapsed) {
  // The records as the state is now (a step's placement writes them, but not
  // every caller comes straight from one).
  fill_element_records(exec_, clumps_, elements_);
  pair_pass(elapsed, true);
  update_wall_activity();
  wall_passes(body_view(), elapsed);
}

void Simulation::compute_forces(double elapsed) {
  compute_contact_forces(elapsed);
  reduce_to_clumps_fused(exec_, contacts_, wall_forces(), elements_.position, clumps_.position,
                         ClumpRanges{clumps_.first_element, clumps_.element_count}, elements_.force, elements_.torque,
                         clumps_.force, clumps_.torque, [](std::size_t) {});
}

template <class Model>
bool Simulation::finish_step(double dt, bool keep_element_sums) {
  // Only for the model this simulation runs.
  if (model_->wall_pass != &wall_force_pass<Model>) return false;
  const BodyView body = body_view();
  const Model model{};
  const WallSlots slots = wall_slots_.view();
  const Vec3 gravity = params_.gravity;
  reduce_to_clumps_fused(
      exec_, contacts_, wall_forces(), elements_.position, clumps_.position,
      ClumpRanges{clumps_.first_element, clumps_.element_count}, element_sums(keep_element_sums, elements_.force),
      element_sums(keep_element_sums, elements_.torque), clumps_.force, clumps_.torque,
      [&](std::size_t c) { half_kick_clump(clumps_, c, gravity, 0.5 * dt); },
      [&](std::size_t e, Vec3& f, Vec3& t) {
        // The wall pass in place: element e against each active wall it has a
        // slot for, the slot written as wall_force_pass would, and added in
        // wall order as add_element_walls would. A slot known to be zero, of
        // an element still apart from its wall, is left alone: adding its zeros
        // would not change f or t (they start at +0 and so never hold -0), and
        // rewriting them costs memory traffic.
        for (std::uint32_t k = slots.start[e]; k < slots.start[e + 1]; ++k) {
          const Wall& wall = walls_[slots.wall[k]];
          if (!wall_active_[slots.wall[k]]) continue;
          ContactGeometry g;
          if (!slots.live[k] && !wall.touch(body.element_position[e], body.element_radius[e], g)) continue;
          slots.live[k] = wall_contact(model, body, wall, params_.contact, dt, e, slots, k) ? 1 : 0;
          f += slots.force[k];
          t += slots.torque[k];
        }
      });
  return true;
}

void Simulation::step(std::size_t count) {
  require(initialized_, "step: call initialize() first");
  const double dt = params_.time_step;
  const Vec3 gravity = params_.gravity;
  // Four clock reads a step (five with a rebuild), about 30 ns each (docs/benchmark-history.md, ninth round),
  // against about 1 ms for a step of case C.
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  const auto lap = [&last](double& part) {
    const Clock::time_point now = Clock::now();
    part += std::chrono::duration<double>(now - last).count();
    last = now;
  };
  for (std::size_t k = 0; k < count; ++k) {
    // Half kick, drift and element placement in one pass over clumps; the same
    // arithmetic per clump as the separate passes, so the same bits.
    const ListStaleness moved = kick_drift_place(exec_, clumps_, elements_, gravity, 0.5 * dt, dt, position_at_rebuild_,
                                                 clump_margin_, DriftLimits{drift_lo_, drift_hi_});
    time_ = static_cast<double>(steps_ + 1) * dt;
    lap(timings_.integrate);
    const bool drifted_far = moved.beyond >= 0.0;
    if (drifted_far || list_may_be_stale(moved)) {
      rebuild_contacts(drifted_far);
      lap(timings_.rebuild);
    }
    // Element sums are written on the call's last step only: the clump sums
    // take them from registers, and only a caller reads them.
    const bool keep_sums = k + 1 == count;
    pair_pass(dt, keep_sums);
    update_wall_activity();
    lap(timings_.pairs);
    // Wall contacts, sums to elements and clumps and the closing half kick in
    // one pass over clumps for the built-in models; otherwise the wall passes,
    // then the sums and the kick.
    const bool fused = finish_step<LinearSpringDashpot>(dt, keep_sums) ||
                       finish_step<LinearWithTerms<true, false>>(dt, keep_sums) ||
                       finish_step<LinearWithTerms<false, true>>(dt, keep_sums) ||
                       finish_step<LinearWithTerms<true, true>>(dt, keep_sums);
    if (!fused) {
      wall_passes(body_view(), dt);
      reduce_to_clumps_fused(exec_, contacts_, wall_forces(), elements_.position, clumps_.position,
                             ClumpRanges{clumps_.first_element, clumps_.element_count},
                             element_sums(keep_sums, elements_.force), element_sums(keep_sums, elements_.torque),
                             clumps_.force, clumps_.torque,
                             [&](std::size_t c) { half_kick_clump(clumps_, c, gravity, 0.5 * dt); });
    }
    ++steps_;
    lap(timings_.finish);
    ++timings_.steps;
  }
}

double Simulation::translational_kinetic_energy(ClumpId c) const {
  return 0.5 * clumps_.mass[c] * clumps_.velocity[c].squaredNorm();
}

// A body with equal moments needs no orientation for either: a centred
// sphere's is not kept up to date (centred_sphere, engine/integrator.hpp).
double Simulation::rotational_kinetic_energy(ClumpId c) const {
  const Vec3& inertia = clumps_.inertia[c];
  if (isotropic(inertia)) return 0.5 * inertia.x() * clumps_.angular_velocity[c].squaredNorm();
  const Vec3 w_body = clumps_.orientation[c].conjugate() * clumps_.angular_velocity[c];
  return 0.5 * w_body.dot(inertia.cwiseProduct(w_body));
}

Vec3 Simulation::angular_momentum(ClumpId c) const {
  const Vec3& inertia = clumps_.inertia[c];
  if (isotropic(inertia)) return inertia.x() * clumps_.angular_velocity[c];
  const Vec3 w_body = clumps_.orientation[c].conjugate() * clumps_.angular_velocity[c];
  return clumps_.orientation[c] * inertia.cwiseProduct(w_body);
}

double Simulation::kinetic_energy() const {
  return exec_.deterministic_sum(clumps_.size(), 0.0, [&](std::size_t c) {
    const auto id = static_cast<ClumpId>(c);
    return translational_kinetic_energy(id) + rotational_kinetic_energy(id);
  });
}

std::size_t Simulation::touching_pairs() const {
  std::size_t count = 0;
  for (std::size_t p = 0; p < contacts_.size(); ++p) count += contacts_.force_on_first[p].squaredNorm() > 0.0;
  return count;
}

}  // namespace regolith
