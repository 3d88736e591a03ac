// The one place regolith touches oneTBB. An Executor runs index-range loops
// either serially (threads == 1, used by tests to force the serial path) or on a
// private tbb::task_arena of the requested size, so an embedding program keeps
// control of its own threads. Loops are written so that every index writes only
// its own output slot; the result is then independent of the thread count.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace regolith {

/// [begin, end) of an Executor::for_range sub-range in a loop's own index type,
/// for loops written as `for (T i = range.begin(); i != range.end(); ++i)`.
template <class T>
struct IndexRange {
  std::size_t first, last;
  T begin() const { return static_cast<T>(first); }
  T end() const { return static_cast<T>(last); }
};

/// Caps every parallel loop of the process, in every Executor, at `threads`
/// while it lives (threads <= 0: no cap). For command-line tools; an embedding
/// program sizes its Executors instead.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads)
      : control_(threads > 0 ? std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                                     static_cast<std::size_t>(threads))
                             : nullptr) {}

 private:
  std::unique_ptr<tbb::global_control> control_;
};

class Executor {
 public:
  /// threads <= 0 means all hardware threads.
  explicit Executor(int threads = 0)
      : threads_(threads > 0 ? threads : tbb::this_task_arena::max_concurrency()),
        arena_(threads_ > 1 ? std::make_unique<tbb::task_arena>(threads_) : nullptr) {}

  int threads() const { return threads_; }

  /// Calls body(begin, end) on disjoint sub-ranges covering [0, n).
  template <class Body>
  void for_range(std::size_t n, std::size_t grain, Body&& body) const {
    if (n == 0) return;
    if (!arena_ || n <= grain) {
      body(std::size_t{0}, n);
      return;
    }
    arena_->execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                        [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
  }

  /// Calls body(i) for each i in [0, n).
  template <class Body>
  void for_each(std::size_t n, std::size_t grain, Body&& body) const {
    for_range(n, grain, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) body(i);
    });
  }

  /// combine(term(0), ..., term(n-1)) in a fixed association: fixed-size chunks
  /// reduced in index order, then the chunk results in chunk order. Bitwise
  /// identical for any thread count (floating-point sums included).
  template <class T, class Term, class Combine>
  T chunked_reduce(std::size_t n, T identity, Term&& term, Combine&& combine, std::size_t chunk = 4096) const {
    const std::size_t chunks = (n + chunk - 1) / chunk;
    // The step calls this every time (the contact list's staleness) and must not
    // allocate: the partial results of the usual few chunks live on the stack.
    std::array<T, kStackChunks> few;
    std::vector<T> many;
    const std::span<T> partial =
        chunks <= kStackChunks ? std::span<T>(few.data(), chunks) : (many.resize(chunks), std::span<T>(many));
    std::fill(partial.begin(), partial.end(), identity);
    for_each(chunks, 1, [&](std::size_t c) {
      T acc = identity;
      const std::size_t end = std::min(n, (c + 1) * chunk);
      for (std::size_t i = c * chunk; i < end; ++i) acc = combine(acc, term(i));
      partial[c] = acc;
    });
    T total = identity;
    for (const T& p : partial) total = combine(total, p);
    return total;
  }

  /// chunked_reduce keeps the partial results of up to this many chunks on the stack.
  static constexpr std::size_t kStackChunks = 64;

  template <class T, class Term>
  T deterministic_sum(std::size_t n, T zero, Term&& term) const {
    return chunked_reduce(n, zero, term, [](const T& a, const T& b) { return T(a + b); });
  }

 private:
  int threads_;
  std::unique_ptr<tbb::task_arena> arena_;
};

}  // namespace regolith
