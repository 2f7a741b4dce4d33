// evosig instrumentation for the authors' hexa_supg_hyperneat (bench/original/build_original_programs.sh).
// Not theirs: an observer called from their ParetoFrontConstraintSort::refresh (one added line), so
// after every NSGA-II epoch it writes the parent population: what sferes2's own logs lack (obj2 and
// the CPPN size of every parent). It reads only public accessors and changes nothing.
//   population.dat: gen index obj0 obj1 obj2 dead x y covered_distance cppn_neurons cppn_connections
// gen is sferes2's ea.gen(): 0 after the first epoch, so gen g holds the parents after g + 1
// generations of children (evosig's generation g + 1).
#ifndef EVOSIG_POPULATION_LOG_HPP_
#define EVOSIG_POPULATION_LOG_HPP_

#include <cstdio>
#include <string>

template <typename E>
void evosig_log_population(const E& ea) {
  static std::FILE* out = nullptr;
  if (!ea.dump_enabled()) return;
  if (out == nullptr) out = std::fopen((ea.res_dir() + "/population.dat").c_str(), "w");
  if (out == nullptr) return;
  for (size_t i = 0; i < ea.pop().size(); ++i) {
    auto& fit = ea.pop()[i]->fit();
    const auto& pos = fit.behavior().position;
    std::fprintf(out, "%zu %zu %.9g %.9g %.9g %d %.9g %.9g %.9g %zu %zu\n", ea.gen(), i, fit.obj(0), fit.obj(1),
                 fit.obj(2), fit.dead() ? 1 : 0, pos.size() > 0 ? pos[0] : 0.0, pos.size() > 1 ? pos[1] : 0.0,
                 fit.covered_distance(), fit.cppn_nodes(), fit.cppn_conns());
  }
  std::fflush(out);
}

#endif
