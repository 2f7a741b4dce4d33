#!/usr/bin/env python3
# Writes the hand-designed tripod Direct genome used by the tests: legs 0, 2, 4 swing together,
# 1, 3, 5 in anti-phase; each s2 oscillator leads (right legs) or lags (left legs, mirrored s1 axis)
# its s1 oscillator by psi = pi/2, so a foot is lifted while it swings forward.
# Usage: make_tripod_genome.py [psi] [amplitude_gene]
import json, math, sys
legosc = [(2,3),(6,7),(10,11),(9,8),(5,4),(1,0)]
tree = [(0,1),(2,3),(4,5),(5,6),(6,7),(8,9),(10,11),(1,5),(2,6),(5,9),(6,10)]
psi = float(sys.argv[1]) if len(sys.argv)>1 else math.pi/2
amp = float(sys.argv[2]) if len(sys.argv)>2 else 1.0
phase = [0.0]*12
for leg,(a,b) in enumerate(legosc):
    g = 0.0 if leg in (0,2,4) else math.pi
    if leg < 3:
        phase[a] = g; phase[b] = g + psi
    else:
        phase[a] = g + math.pi; phase[b] = g + math.pi - psi
genes = [amp]*12 + [((phase[j]-phase[i]) % (2*math.pi))/(2*math.pi) for i,j in tree]
print(json.dumps({"encoding":"ENCODING_DIRECT","direct_genes":genes}, indent=1))
