#!/usr/bin/python3
"""The reference NSGA-II for docs/evolution.md: DEAP's NSGA-II example (examples/ga/nsga2.py,
selNSGA2 + selTournamentDCD + cxSimulatedBinaryBounded + mutPolynomialBounded) at the budget of
evosig-nsga2-bench: an initial population of --pop, then --gens generations of --pop children.

Prints the final non-dominated front (minimised objectives, one point per line) and
"hypervolume H" for the reference point 1.1 on every objective, like evosig-nsga2-bench.
Run it with /usr/bin/python3 (the interpreter that has DEAP).
"""
import argparse
import math
import random

from deap import base, benchmarks, creator, tools
from deap.tools._hypervolume import hv


def dtlz2_3(x):
    return benchmarks.dtlz2(x, 3)


PROBLEMS = {
    "zdt1": (benchmarks.zdt1, 30, 2),
    "zdt2": (benchmarks.zdt2, 30, 2),
    "zdt3": (benchmarks.zdt3, 30, 2),
    "dtlz2": (dtlz2_3, 12, 3),
}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--problem", default="zdt1", choices=sorted(PROBLEMS))
    parser.add_argument("--pop", type=int, default=100)
    parser.add_argument("--gens", type=int, default=250)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    evaluate, ndim, nobj = PROBLEMS[args.problem]
    random.seed(args.seed)
    creator.create("FitnessMin", base.Fitness, weights=(-1.0,) * nobj)
    creator.create("Individual", list, fitness=creator.FitnessMin)
    toolbox = base.Toolbox()
    toolbox.register("attr_float", random.uniform, 0.0, 1.0)
    toolbox.register("individual", tools.initRepeat, creator.Individual, toolbox.attr_float, ndim)
    toolbox.register("population", tools.initRepeat, list, toolbox.individual)
    toolbox.register("evaluate", evaluate)
    toolbox.register("mate", tools.cxSimulatedBinaryBounded, low=0.0, up=1.0, eta=20.0)
    toolbox.register("mutate", tools.mutPolynomialBounded, low=0.0, up=1.0, eta=20.0, indpb=1.0 / ndim)
    toolbox.register("select", tools.selNSGA2)
    cxpb = 0.9

    pop = toolbox.population(n=args.pop)
    for ind in pop:
        ind.fitness.values = toolbox.evaluate(ind)
    pop = toolbox.select(pop, len(pop))  # assigns the crowding distances
    for _ in range(args.gens):
        offspring = [toolbox.clone(ind) for ind in tools.selTournamentDCD(pop, len(pop))]
        for ind1, ind2 in zip(offspring[::2], offspring[1::2]):
            if random.random() <= cxpb:
                toolbox.mate(ind1, ind2)
            toolbox.mutate(ind1)
            toolbox.mutate(ind2)
            del ind1.fitness.values, ind2.fitness.values
        for ind in offspring:
            ind.fitness.values = toolbox.evaluate(ind)
        pop = toolbox.select(pop + offspring, args.pop)

    front = tools.sortNondominated(pop, len(pop), first_front_only=True)[0]
    points = [list(ind.fitness.values) for ind in front]
    for p in points:
        print(" ".join(repr(v) for v in p))
    inside = [p for p in points if all(v < 1.1 for v in p)]
    volume = hv.hypervolume(inside, [1.1] * nobj) if inside else 0.0
    print("hypervolume %.10f" % volume)


if __name__ == "__main__":
    main()
