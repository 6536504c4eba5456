#!/usr/bin/env python3
"""Writes seed inputs for lboFuzzCore (see its header) into the directory given: a sphere and a
grid of about 500 points (beyond the dense eigensolver's 400), so that mutations start from clouds
that take the sparse path, a small patch with a duplicate, for fast runs, and 60 tiny flat patches
of 11 points at random places and angles with 34 neighbours: every cell's radius ball holds many
patches, whose points pass the sheet test but are not reached over the surface, so the cells are
cut a neighbour at a time for many rounds (the slow path that a fuzz run once timed out on)."""
import math
import os
import random
import struct
import sys


def points_bytes(points):
    """The points as the fuzz targets read them: int16 triples in 1/256 units, clamped."""
    return b"".join(struct.pack("<hhh", *(max(-32768, min(32767, round(c * 256))) for c in p))
                    for p in points)


def sphere(n, radius=40.0):
    """n Fibonacci points on a sphere of the given radius."""
    golden = math.pi * (3 - math.sqrt(5))
    out = []
    for i in range(n):
        z = 1 - (2 * i + 1) / n
        r = math.sqrt(1 - z * z)
        out.append((radius * r * math.cos(golden * i), radius * r * math.sin(golden * i), radius * z))
    return out


def flat_patches(seed=7, count=60, size=11):
    """`count` flat patches of `size` points, 16 units wide, at random places and angles in a
    120-unit box: the slow cell path (see the file comment)."""
    rng = random.Random(seed)
    points = []
    for _ in range(count):
        centre = [rng.uniform(-60, 60) for _ in range(3)]
        n = [rng.gauss(0, 1) for _ in range(3)]
        length = math.sqrt(sum(x * x for x in n))
        n = [x / length for x in n]
        a = (1, 0, 0) if abs(n[0]) < 0.9 else (0, 1, 0)
        u = [n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]]
        length = math.sqrt(sum(x * x for x in u))
        u = [x / length for x in u]
        w = [n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]]
        for _ in range(size):
            s, t = rng.uniform(-8, 8), rng.uniform(-8, 8)
            points.append([centre[d] + s * u[d] + t * w[d] for d in range(3)])
    return points


def write(path, k, flags, points):
    with open(path, "wb") as f:
        f.write(bytes([k, flags]) + points_bytes(points))


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    write(os.path.join(out, "sphere"), 17, 0, sphere(500))
    write(os.path.join(out, "grid"), 17, 2 | (9 << 2), [(2 * i, 2 * j, 0) for i in range(23) for j in range(22)])
    write(os.path.join(out, "small"), 8, 1, [(i, j, (i * j) % 3) for i in range(6) for j in range(5)] + [(2, 2, 1)])
    write(os.path.join(out, "clusters"), 31, 64 | (5 << 2), flat_patches())


if __name__ == "__main__":
    main()
