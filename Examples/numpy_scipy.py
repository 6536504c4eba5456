"""A Poisson solve and a heat diffusion on a point cloud with SciPy, on the S and A of
laplacebeltrami.laplacian: the unit sphere, where both have closed forms.

usage: PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/numpy_scipy.py
           [--points N] [--time T] [--steps M]
"""
import argparse
import math
import sys

import numpy as np
import scipy.sparse.linalg as sla

import laplacebeltrami as lb

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--points", type=int, default=20000)
parser.add_argument("--time", type=float, default=0.25)
parser.add_argument("--steps", type=int, default=50)
args = parser.parse_args()

# Random points on the unit sphere (any (N, 3) array or vtkPointSet will do).
rng = np.random.default_rng(1)
points = rng.normal(size=(args.points, 3))
points /= np.linalg.norm(points, axis=1)[:, None]
z = points[:, 2]

S, A = lb.laplacian(points)          # S h = lambda A h; S weak form (PSD), A diagonal areas
area = A.diagonal()
print("%d points: S %d x %d with %d nonzeros, total area %.4f (4 pi = %.4f)"
      % (len(points), S.shape[0], S.shape[1], S.nnz, area.sum(), 4 * math.pi))

# Poisson: -Delta u = f, i.e. S u = A f (weak form). On a closed surface u is defined up to a
# constant and f must have zero mean; pin u at point 0, then take the zero-mean solution. For
# f = z (an l = 1 harmonic) the solution is u = z / 2.
f = z - (area @ z) / area.sum()
u = np.zeros(len(points))
u[1:] = sla.spsolve(S[1:, 1:].tocsc(), (A @ f)[1:])
u -= (area @ u) / area.sum()
poisson_error = math.sqrt(area @ (u - z / 2) ** 2 / (area @ (z / 2) ** 2))
print("Poisson -Delta u = z: relative L2 error against z / 2: %.2e" % poisson_error)

# Heat diffusion du/dt = Delta u: backward Euler steps (A + dt S) u_{j+1} = A u_j with one
# factorization. The total heat sum(A u) is kept exactly (S 1 = 0). A hot spot at the north pole
# is zonal; its z component (l = 1) decays as exp(-2 t), in M steps as (1 + 2 dt)^-M.
dt = args.time / args.steps
solve = sla.factorized((A + dt * S).tocsc())
spot = np.exp(-((points - [0.0, 0.0, 1.0]) ** 2).sum(axis=1) / 0.02)
heat = spot
for _ in range(args.steps):
    heat = solve(A @ heat)
drift = abs(area @ heat / (area @ spot) - 1)
decay = (area @ (heat * z)) / (area @ (spot * z))
euler = (1 + 2 * dt) ** -args.steps
print("heat, t = %g in %d steps: total heat kept to %.1e; the z component decayed by %.5f "
      "(backward Euler %.5f, exp(-2 t) %.5f)" % (args.time, args.steps, drift, decay, euler, math.exp(-2 * args.time)))

# A smoke test, not an accuracy test (Python.NumpyAPI and the core tests are): a wrong sign or
# scale of S or A gives errors of 100 % or more; measured here 0.2 % and 0.1 % at 3000 points,
# 0.03 % and 0.01 % at 20000.
ok = poisson_error < 0.05 and drift < 1e-10 and abs(decay / euler - 1) < 0.05
sys.exit(0 if ok else 1)
