// A progress line for long runs on stderr: simulated time, percent, steps per
// second, kinetic energy and the estimated time left; silent when quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace regolith {

class Progress {
 public:
  Progress(double end_time, bool quiet) : end_(end_time), quiet_(quiet) {}

  void update(double time, std::uint64_t steps, double kinetic_energy, bool force = false) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (!force && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = wall > 0.0 ? static_cast<double>(steps - steps0_) / wall : 0.0;
    const double frac = end_ > 0.0 ? time / end_ : 1.0;
    const double left = frac > start_frac_ && frac < 1.0 ? wall * (1.0 - frac) / (frac - start_frac_) : 0.0;
    std::fprintf(stderr, "  t = %.4f s (%3.0f%%)  %8.0f steps/s  KE = %.3e J  ETA %4.0f s\n", time, 100.0 * frac, rate,
                 kinetic_energy, left);
  }
  void restart(double time, std::uint64_t steps) {
    start_ = last_ = Clock::now();
    steps0_ = steps;
    start_frac_ = end_ > 0.0 ? time / end_ : 0.0;
  }

 private:
  using Clock = std::chrono::steady_clock;
  double end_;
  bool quiet_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = Clock::now();
  std::uint64_t steps0_ = 0;
  double start_frac_ = 0.0;
};

}  // namespace regolith
