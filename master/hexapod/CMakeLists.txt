# The hexapod problem for the generic core: objectives of an evaluation result, variation of the
# five encodings' genomes (Direct genes, CPPN mutation), and the champion of a population.
add_library(evosig_hexapod STATIC
  champion.cc
  cppn_mutation.cc
  genome_variation.cc
  hexapod_objectives.cc
  unchanged_probability.cc)
target_link_libraries(evosig_hexapod PUBLIC evosig_moea evosig_genome)
