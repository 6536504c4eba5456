"""Runs lboReport and writes report.md and PNG plots into a folder.

usage: python3 report.py LBOREPORT OUTPUT_DIR [--quick]
"""
import csv
import os
import subprocess
import sys

program, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
series = os.path.join(out, "series.csv")
args = [program, "--csv", series] + (["--quick"] if "--quick" in sys.argv else [])
tables = subprocess.run(args, check=True, capture_output=True, text=True).stdout
with open(os.path.join(out, "report.md"), "w") as f:
    f.write("# LaplaceBeltrami accuracy report\n\n" + tables)

rows = list(csv.reader(open(series)))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: tables only")
    sys.exit(0)

for kind, xlabel, ylabel, name in (
        ("convergence", "points", "max relative error of eigenvalues l = 1..5", "eigenvalue_convergence.png"),
        ("reconstruction", "bases", "mean distance to the input", "reconstruction.png")):
    plt.figure(figsize=(6, 4))
    for method in sorted({r[1] for r in rows if r[0] == kind}):
        pts = [(float(r[2]), float(r[4] if kind == "convergence" else r[3])) for r in rows if r[0] == kind and r[1] == method]
        plt.loglog(*zip(*pts), marker="o", label=method)
    plt.xlabel(xlabel)
    plt.ylabel(ylabel)
    plt.grid(True, which="both", alpha=0.3)
    plt.legend(fontsize=8)
    plt.tight_layout()
    plt.savefig(os.path.join(out, name), dpi=120)
print("report written to", out)
