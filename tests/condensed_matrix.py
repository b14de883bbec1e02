# SPDX-License-Identifier: Apache-2.0
"""condensed_matrix.py — a condensed ring's stiffness matrix file for `<ring condensed=…>` tests.

  python3 tests/condensed_matrix.py NB PATH

writes to PATH a 96-node ring (a ring of springs, k = 1e5 (1 + 0.6 cos 12θ) N/mm to ground, 2e5
N/mm between neighbours; nodes every 3.75°) and, with NB > 0, a `bolts NB` block: NB bolts
between the nodes, each node's force shared linearly by the two bolts on either side.  Shared by
test_condensed_bolts.sh and test_matrix_rings.sh.
"""
import math
import sys


def matrix(nb, path):
    n = 96
    th = [360.0 * j / n for j in range(n)]
    k = [1e5 * (1 + 0.6 * math.cos(math.radians(12 * t))) for t in th]
    rows = []
    for i in range(n):
        r = [0.0] * n
        r[i] = k[i] + 2 * 2e5
        r[(i + 1) % n] -= 2e5
        r[(i - 1) % n] -= 2e5
        rows.append(r)
    out = ["nodes %d" % n, " ".join("%.6f" % t for t in th)] + [" ".join("%.9g" % v for v in r) for r in rows]
    if nb:
        step = 360.0 / nb
        ang = [step / 2 + step * b for b in range(nb)]
        infl = [[0.0] * n for _ in range(nb)]
        for j, t in enumerate(th):
            x = (t - step / 2) / step  # position between bolts
            lo = math.floor(x)
            u = x - lo
            infl[lo % nb][j] += 1 - u
            infl[(lo + 1) % nb][j] += u
        out += ["bolts %d" % nb, " ".join("%.6f" % a for a in ang)] + [" ".join("%.9g" % v for v in r) for r in infl]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    matrix(int(sys.argv[1]), sys.argv[2])
