#!/usr/bin/python3
"""The dam break's first instants against the inviscid solution of the released column.

At t = 0+ a column of width a and height H released from rest against a wall (x = 0) on a
bed (y = 0) has the pressure of Laplace's equation with p = 0 on its free faces (x = a,
y = H), dp/dy = -rho g on the bed and dp/dx = 0 at the wall. With q = p + rho g (y - H),
q = sum_n A_n cosh(k_n x) cos(k_n y), k_n = (2n + 1) pi / (2 H), and the face x = a
accelerates along x at
    a_x(y) = sum_n 2 g tanh(k_n a) cos(k_n y) / (H k_n)
(infinite at the toe y = 0, zero at the top corner). For small t (t << sqrt(H / g)) a face
particle that started at height y has moved a_x(y) t^2 / 2: the leading order of the early
stage, whose matched expansions near the toe are in Korobkin and Yilmaz (2009), J. Eng. Math.
63. This script compares the run's face column (the particles of the largest initial x, read
from frame 0 of MOVE.MGF) with it, between 0.2 H and 0.8 H, away from the two corners.

usage: dambreak_early.py RUN_DIR [a H]   (the dam break of data/dambreak: a 0.1, H 0.2)
"""
import math
import sys

run = sys.argv[1]
a = float(sys.argv[2]) if len(sys.argv) > 2 else 0.1
H = float(sys.argv[3]) if len(sys.argv) > 3 else 0.2
g = 9.8


def ax(y, terms=20000):
    s = 0.0
    for n in range(terms):
        k = (2 * n + 1) * math.pi / (2 * H)
        s += 2 * g * math.tanh(k * a) * math.cos(k * y) / (H * k)
    return s


frames = []
cols = None
with open(run + "/MOVE.MGF") as f:
    cur = None
    for line in f:
        if line.startswith("# columns:"):
            cols = line.split()[2:]
        elif line.startswith("# frame"):
            w = line.split()
            cur = {"t": float(w[w.index("time") + 1]), "p": {}}
            frames.append(cur)
        elif not line.startswith("#") and cur is not None:
            v = line.split()
            if len(v) < len(cols):
                continue
            if int(v[cols.index("pmat")]) >= 1:
                cur["p"][int(v[0])] = (float(v[cols.index("x[m]")]), float(v[cols.index("y[m]")]))
first = frames[0]["p"]
xmax = max(x for x, _ in first.values())
face = sorted((y, i) for i, (x, y) in first.items() if x > xmax - 1e-9)
print("# face column: %d particles at x = %.5f m" % (len(face), xmax))
print("# columns: t[s] y0/H dx_sph[m] dx_theory[m] ratio")
for fr in frames[1:]:
    t = fr["t"]
    if t > 0.05 + 1e-12:
        break
    errs = []
    for y0, i in face:
        if not (0.2 * H <= y0 <= 0.8 * H):
            continue
        d = fr["p"][i][0] - first[i][0]
        th = 0.5 * ax(y0) * t * t
        errs.append((y0, d, th))
    for y0, d, th in errs[:: max(1, len(errs) // 4)]:
        print("%.3f %.2f %.3e %.3e %.3f" % (t, y0 / H, d, th, d / th))
    tot = sum(d for _, d, _ in errs) / sum(th for _, _, th in errs)
    print("# t %.3f: the face between 0.2 H and 0.8 H has moved %.3f of the inviscid displacement" % (t, tot))
