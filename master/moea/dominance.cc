#include "master/moea/dominance.h"

#include <cassert>

namespace evosig::moea {

int DominanceFlag(const Objectives& a, const Objectives& b) {
  assert(a.size() == b.size());
  bool a_better = false, b_better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k])
      a_better = true;
    else if (b[k] > a[k])
      b_better = true;
    if (a_better && b_better) return 0;
  }
  if (a_better) return 1;
  if (b_better) return -1;
  return 0;
}

bool Dominates(const Objectives& a, const Objectives& b) { return DominanceFlag(a, b) == 1; }

}  // namespace evosig::moea
