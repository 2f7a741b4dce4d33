#include "master/analysis/signature_metrics.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/util/contact_bits.h"

namespace evosig::analysis {
namespace {

void RequireBits(std::string_view packed, std::size_t entries, const char* which) {
  if (packed.size() < util::PackedBytes(entries))
    throw std::invalid_argument(std::string("GaitDiversity: ") + which + " has " + std::to_string(packed.size() * 8) +
                                " bits, need " + std::to_string(entries));
}

// Shannon entropy of a histogram plus Roulston's term (symbols_seen - ... computed by the caller).
struct Histogram {
  double entropy = 0.0;  // raw, nats
  int symbols_seen = 0;  // S: symbols with non-zero probability
};

template <std::size_t K>
Histogram FromCounts(const std::array<std::size_t, K>& counts, std::size_t n) {
  Histogram h;
  for (std::size_t c : counts) {
    if (c == 0) continue;
    ++h.symbols_seen;
    const double p = static_cast<double>(c) / static_cast<double>(n);
    h.entropy -= p * std::log(p);
  }
  return h;
}

Histogram BitHistogram(std::string_view packed, std::size_t entries) {
  std::array<std::size_t, 2> counts{};
  for (std::size_t k = 0; k < entries; ++k) ++counts[util::GetBit(packed, k)];
  return FromCounts(counts, entries);
}

Histogram PairHistogram(std::string_view a, std::string_view b, std::size_t entries) {
  std::array<std::size_t, 4> counts{};
  for (std::size_t k = 0; k < entries; ++k) ++counts[2 * util::GetBit(a, k) + util::GetBit(b, k)];
  return FromCounts(counts, entries);
}

double Correction(int symbols, std::size_t entries) {
  return static_cast<double>(symbols) / (2.0 * static_cast<double>(entries));
}

}  // namespace

double PerformanceChange(double parent, double mutant) {
  if (!std::isfinite(parent) || !std::isfinite(mutant)) return -kSaturatedPerformanceChange;
  if (parent == 0.0) {
    if (mutant == 0.0) return 0.0;
    return mutant > 0.0 ? kSaturatedPerformanceChange : -kSaturatedPerformanceChange;
  }
  const double change = (mutant - parent) / std::fabs(parent);
  // A tiny |P| can still overflow the ratio; keep it finite and within the saturation bound.
  if (change > kSaturatedPerformanceChange) return kSaturatedPerformanceChange;
  if (change < -kSaturatedPerformanceChange) return -kSaturatedPerformanceChange;
  return change;
}

double CorrectedEntropy(std::string_view packed, std::size_t entries) {
  if (entries == 0) return 0.0;
  RequireBits(packed, entries, "vector");
  const Histogram h = BitHistogram(packed, entries);
  return h.entropy + Correction(h.symbols_seen - 1, entries);
}

double CorrectedJointEntropy(std::string_view a, std::string_view b, std::size_t entries) {
  if (entries == 0) return 0.0;
  RequireBits(a, entries, "first vector");
  RequireBits(b, entries, "second vector");
  const Histogram ha = BitHistogram(a, entries);
  const Histogram hb = BitHistogram(b, entries);
  const Histogram joint = PairHistogram(a, b, entries);
  return joint.entropy + Correction(ha.symbols_seen + hb.symbols_seen - joint.symbols_seen - 1, entries);
}

double GaitDiversity(std::string_view a, std::string_view b, std::size_t entries) {
  RequireBits(a, entries, "first vector");
  RequireBits(b, entries, "second vector");
  if (entries == 0) return 0.0;
  const double ha = CorrectedEntropy(a, entries);
  const double hb = CorrectedEntropy(b, entries);
  const double h_max = std::max(ha, hb);
  if (h_max == 0.0) {
    // Both constant: equal gaits carry no diversity, different constant gaits are fully diverse.
    return util::GetBit(a, 0) == util::GetBit(b, 0) ? 0.0 : 1.0;
  }
  const double mutual_information = ha + hb - CorrectedJointEntropy(a, b, entries);
  return 1.0 - mutual_information / h_max;
}

}  // namespace evosig::analysis
