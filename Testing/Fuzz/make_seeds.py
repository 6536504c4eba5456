#!/usr/bin/env python3
"""Writes seed inputs for lboFuzzCore (see its header) into the directory given: a sphere and a
grid of about 500 points (beyond the dense eigensolver's 400), so that mutations start from clouds
that take the sparse path, and a small patch with a duplicate, for fast runs."""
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
