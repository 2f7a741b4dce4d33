#include "master/moea/hypervolume.h"

#include <algorithm>
#include <stdexcept>

namespace evosig::moea {
namespace {

using Point = std::vector<double>;

// Points sorted by their first coordinate ascending: each adds the strip between its second
// coordinate and the lowest second coordinate seen so far.
double Sweep2d(std::vector<const Point*> points, std::span<const double> reference) {
  std::sort(points.begin(), points.end(),
            [](const Point* a, const Point* b) { return (*a)[0] != (*b)[0] ? (*a)[0] < (*b)[0] : (*a)[1] < (*b)[1]; });
  double volume = 0.0, lowest = reference[1];
  for (const Point* p : points) {
    if ((*p)[1] >= lowest) continue;
    volume += (reference[0] - (*p)[0]) * (lowest - (*p)[1]);
    lowest = (*p)[1];
  }
  return volume;
}

double Recurse(std::vector<const Point*> points, std::span<const double> reference, std::size_t dims) {
  if (points.empty()) return 0.0;
  if (dims == 1) {
    double best = reference[0];
    for (const Point* p : points) best = std::min(best, (*p)[0]);
    return reference[0] - best;
  }
  if (dims == 2) return Sweep2d(std::move(points), reference);
  const std::size_t last = dims - 1;
  std::sort(points.begin(), points.end(), [last](const Point* a, const Point* b) { return (*a)[last] < (*b)[last]; });
  // Between consecutive last-coordinate values the cross-section is the (d-1)-dimensional
  // hypervolume of the points at or below the slice.
  double volume = 0.0;
  std::vector<const Point*> below;
  for (std::size_t i = 0; i < points.size(); ++i) {
    below.push_back(points[i]);
    const double top = i + 1 < points.size() ? (*points[i + 1])[last] : reference[last];
    const double height = top - (*points[i])[last];
    if (height > 0.0) volume += Recurse(below, reference, dims - 1) * height;
  }
  return volume;
}

}  // namespace

double Hypervolume(std::span<const std::vector<double>> points, std::span<const double> reference) {
  const std::size_t dims = reference.size();
  if (dims == 0) throw std::invalid_argument("hypervolume needs at least one objective");
  std::vector<const Point*> inside;
  for (const Point& p : points) {
    if (p.size() != dims) throw std::invalid_argument("hypervolume point of the wrong dimension");
    bool dominates_reference = true;
    for (std::size_t k = 0; k < dims; ++k) dominates_reference &= p[k] < reference[k];
    if (dominates_reference) inside.push_back(&p);
  }
  return Recurse(std::move(inside), reference, dims);
}

}  // namespace evosig::moea
