#!/usr/bin/env python3
"""Writes seed inputs for lboFuzzCore (see its header) into the directory given: a sphere and a
grid of about 500 points (beyond the dense eigensolver's 400), so that mutations start from clouds
that take the sparse path, a small patch with a duplicate, for fast runs, and 60 tiny flat patches
of 11 points at random places and angles with 34 neighbours: every cell's radius ball holds many
patches, whose points pass the sheet test but are not reached over the surface, so the cells are
cut a neighbour at a time for many rounds (the slow path that a fuzz run once timed out on)."""
import random
import math
import os
import struct
import sys

def write(path, k, flags, points):
    with open(path, "wb") as f:
        f.write(bytes([k, flags]))
        for p in points:
            f.write(struct.pack("<hhh", *(max(-32768, min(32767, round(c * 256))) for c in p)))

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
n = 500
golden = math.pi * (3 - math.sqrt(5))
sphere = []
for i in range(n):
    z = 1 - (2 * i + 1) / n
    r = math.sqrt(1 - z * z)
    sphere.append((40 * r * math.cos(golden * i), 40 * r * math.sin(golden * i), 40 * z))
write(os.path.join(out, "sphere"), 17, 0, sphere)
write(os.path.join(out, "grid"), 17, 2 | (9 << 2), [(2 * i, 2 * j, 0) for i in range(23) for j in range(22)])
write(os.path.join(out, "small"), 8, 1, [(i, j, (i * j) % 3) for i in range(6) for j in range(5)] + [(2, 2, 1)])
rng = random.Random(7)
clusters = []
for c in range(60):
    centre = [rng.uniform(-60, 60) for _ in range(3)]
    n = [rng.gauss(0, 1) for _ in range(3)]
    length = math.sqrt(sum(x * x for x in n))
    n = [x / length for x in n]
    a = (1, 0, 0) if abs(n[0]) < 0.9 else (0, 1, 0)
    u = [n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]]
    length = math.sqrt(sum(x * x for x in u))
    u = [x / length for x in u]
    w = [n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]]
    for i in range(11):
        s, t = rng.uniform(-8, 8), rng.uniform(-8, 8)
        clusters.append([centre[d] + s * u[d] + t * w[d] for d in range(3)])
write(os.path.join(out, "clusters"), 31, 64 | (5 << 2), clusters)
