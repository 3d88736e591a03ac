#include "preprocessing/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace regolith::prep {
namespace {

std::vector<double> smooth(const std::vector<double>& h, double sigma) {
  if (sigma <= 0.0) return h;
  const int reach = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(2 * reach + 1);
  for (int k = -reach; k <= reach; ++k) kernel[k + reach] = std::exp(-0.5 * k * k / (sigma * sigma));
  const int n = static_cast<int>(h.size());
  std::vector<double> out(h.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    double s = 0.0, w = 0.0;
    for (int k = -reach; k <= reach; ++k) {
      const int j = i + k;
      if (j < 0 || j >= n) continue;
      s += kernel[k + reach] * h[j];
      w += kernel[k + reach];
    }
    out[i] = s / w;
  }
  return out;
}

// Local maxima that hold at least min_share of the mass within their basin
// (the span down to the neighbouring minima on each side).
std::vector<int> dominant_peaks(const std::vector<double>& h, double min_share) {
  const int n = static_cast<int>(h.size());
  double total = 0.0;
  for (double v : h) total += v;
  std::vector<int> peaks;
  for (int i = 0; i < n; ++i) {
    const double left = i > 0 ? h[i - 1] : -1.0;
    const double right = i + 1 < n ? h[i + 1] : -1.0;
    if (!(h[i] > left && h[i] >= right)) continue;
    int lo = i, hi = i;
    while (lo > 0 && h[lo - 1] <= h[lo]) --lo;
    while (hi + 1 < n && h[hi + 1] <= h[hi]) ++hi;
    double mass = 0.0;
    for (int k = lo; k <= hi; ++k) mass += h[k];
    if (mass >= min_share * total) peaks.push_back(i);
  }
  return peaks;
}

}  // namespace

Histogram gray_histogram(const GrayVolume& gray, const MaskVolume* roi) {
  Histogram h;
  h.counts.assign(gray.bits <= 8 ? 256 : 65536, 0);
  for (std::size_t i = 0; i < gray.size(); ++i) {
    if (roi && !roi->data[i]) continue;
    const std::uint16_t v = gray.data[i];
    if (v >= h.counts.size()) h.counts.resize(65536, 0);
    ++h.counts[v];
  }
  for (std::uint64_t c : h.counts) h.total += c;
  h.min_level = static_cast<int>(h.counts.size()) - 1;
  for (std::size_t k = 0; k < h.counts.size(); ++k)
    if (h.counts[k]) {
      h.min_level = std::min(h.min_level, static_cast<int>(k));
      h.max_level = static_cast<int>(k);
    }
  return h;
}

ValleyThreshold valley_threshold(const Histogram& h) {
  if (h.total == 0 || h.min_level >= h.max_level)
    throw InputError("histogram: the volume is empty or has a single gray level; no threshold exists");
  // Work on the occupied range, rebinned to at most 256 bins so the smoothing
  // scale means the same for 8- and 16-bit data.
  const int span = h.max_level - h.min_level + 1;
  const int bin = std::max(1, (span + 255) / 256);
  std::vector<double> coarse((span + bin - 1) / bin, 0.0);
  for (int k = h.min_level; k <= h.max_level; ++k) coarse[(k - h.min_level) / bin] += static_cast<double>(h.counts[k]);

  for (double sigma = 0.5; sigma <= 64.0; sigma *= 1.25) {
    const std::vector<double> s = smooth(coarse, sigma);
    const std::vector<int> peaks = dominant_peaks(s, 0.02);
    if (peaks.size() > 2) continue;
    if (peaks.size() < 2) break;
    int valley = peaks[0];
    for (int k = peaks[0]; k <= peaks[1]; ++k)
      if (s[k] < s[valley]) valley = k;
    auto level = [&](int b) { return h.min_level + b * bin + (bin - 1) / 2; };
    return {level(valley), level(peaks[0]), level(peaks[1]), sigma * bin};
  }
  throw InputError("histogram: no valley between two gray-level peaks (is there both void and solid in the volume?)");
}

int otsu_threshold(const Histogram& h) {
  if (h.total == 0 || h.min_level >= h.max_level)
    throw InputError("histogram: the volume is empty or has a single gray level; no threshold exists");
  double sum_all = 0.0;
  for (int k = h.min_level; k <= h.max_level; ++k) sum_all += static_cast<double>(k) * static_cast<double>(h.counts[k]);
  double weight_low = 0.0, sum_low = 0.0, best = -1.0;
  int best_level = h.min_level;
  const double total = static_cast<double>(h.total);
  for (int k = h.min_level; k < h.max_level; ++k) {
    weight_low += static_cast<double>(h.counts[k]);
    sum_low += static_cast<double>(k) * static_cast<double>(h.counts[k]);
    const double weight_high = total - weight_low;
    if (weight_low == 0.0 || weight_high == 0.0) continue;
    const double mean_low = sum_low / weight_low;
    const double mean_high = (sum_all - sum_low) / weight_high;
    const double between = weight_low * weight_high * (mean_low - mean_high) * (mean_low - mean_high);
    if (between > best) {
      best = between;
      best_level = k;
    }
  }
  return best_level;
}

}  // namespace regolith::prep
