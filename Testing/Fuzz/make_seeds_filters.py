#!/usr/bin/env python3
"""Writes the seed inputs of lboFuzzFilters (see its header for the layout) into the directory
given. The header bytes are appended in the order the target reads them, then padded to its 96
bytes. Seeds: every filter alone and after the full Normals -> AreaElements -> Eigenvectors chain
on a 300-point sphere with two point arrays; the sphere as triangles, as an unstructured grid, as
float points; an image; a multiblock of a cloud, an image, a table, an empty slot and a nested
multiblock; a cancelled chain; and the slow cell path of the core target (60 tiny flat patches, 34
neighbours, geodesic area elements: every cell is cut a neighbour at a time for many rounds)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_seeds import flat_patches, points_bytes, sphere  # noqa: E402 (the core target's seeds)

HEADER = 96
SETTINGS = {0: 7, 1: 6, 2: 21, 3: 18, 4: 29, 5: 37, 6: 19, 7: 17, 8: 29}  # bytes before k, selection


def arrays(specs):
    """Point arrays: (type, name index, shape, values) each; 'where' 0 = point data."""
    out = [len(specs)]
    for spec in specs:
        out += [0] + list(spec)
    return out


TWO_ARRAYS = arrays([(0, 0, 0, 0x31), (2, 5, 0, 0x20)])  # "f" (double), "Tag" (int)


def filters(stages, last_selection=0, k=0, settings=None):
    out = []
    for i, f in enumerate(stages):
        out += (settings or {}).get(f, [0] * SETTINGS[f])
        out += [k, last_selection if i == len(stages) - 1 else 0]
    return out


def write(directory, name, header, points):
    assert len(header) <= HEADER, name
    with open(os.path.join(directory, name), "wb") as f:
        f.write(bytes(header + [0] * (HEADER - len(header))) + points)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    cloud = points_bytes(sphere(300))
    block = [0, 0] + TWO_ARRAYS  # kind 0 (a bare cloud): precision, special, arrays
    for f in range(9):
        write(out, "filter%d" % f, [f, 0, 0] + block + filters([f], 128), cloud)
        if f > 2:
            write(out, "chain%d" % f, [0x70 | f, 0, 0] + block + filters([0, 1, 2, f], 128), cloud)
    write(out, "triangles", [0x70 | 3, 0, 2, 0, 0] + TWO_ARRAYS + filters([0, 1, 2, 3], 128), cloud)
    write(out, "grid", [0x10 | 2, 0, 3, 0, 0, 1] + TWO_ARRAYS + filters([0, 2]), cloud)
    write(out, "float", [0x30 | 6, 0, 0, 1, 0] + TWO_ARRAYS + filters([0, 1, 6], 128), cloud)
    write(out, "image", [2, 0, 4, 0, 0, 0x3f, 0] + TWO_ARRAYS + filters([2]), b"")
    # Two blocks (a cloud, a 12 x 8 image), then a table, an empty slot and a nested cloud.
    multiblock = [13, 0, 0, 0] + TWO_ARRAYS + [4, 0, 0, 0x3b, 0, 0] + [7, 1, 0, 0, 0]
    write(out, "multiblock", [0x50 | 3, 0] + multiblock + filters([0, 2, 3]), cloud)
    write(out, "cancelled", [0x70 | 5, 128 | 3, 0] + block + filters([0, 1, 2, 5], 128), cloud)
    # The slow cell path: AreaMethod Geodesic (selector 132 picks v % 16 = 3), 34 neighbours,
    # on the core target's 60 flat patches.
    write(out, "slowcells", [1, 0, 0, 0, 0, 0] + filters([1], 0, 128 | 34, {1: [132, 3, 0, 0, 0, 0]}),
          points_bytes(flat_patches()))


if __name__ == "__main__":
    main()
