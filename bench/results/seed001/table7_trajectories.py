"""Splits seed 001's Table 7 (printed in ascending angle) into its 7 Morris trajectories: rows that
differ in exactly one factor are neighbours; each trajectory is a path of 7 rows, each factor
changed once. Prints them and the paper's elementary effects per trajectory."""
import csv, itertools, sys

def load(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        return head, [[float(v) for v in row] for row in r]

RANGES = [(0.2, 0.8), (0.0005, 0.0015), (0.1, 0.4), (0.1, 0.4), (0.2, 0.8), (0.2, 1.0)]

def trajectories(X):
    n = len(X)
    adj = {i: [] for i in range(n)}
    for i, j in itertools.combinations(range(n), 2):
        d = [k for k in range(6) if abs(X[i][k] - X[j][k]) > 1e-12]
        if len(d) == 1:
            adj[i].append(j); adj[j].append(i)
    seen, paths = set(), []
    for s in sorted(i for i in adj if len(adj[i]) == 1):
        if s in seen: continue
        p = [s]; seen.add(s)
        while True:
            nxt = [j for j in adj[p[-1]] if j not in seen]
            if not nxt: break
            p.append(nxt[0]); seen.add(nxt[0])
        paths.append(p)
    return paths

def effects(X, y, path):
    """(factor, coded step, elementary effect in deg per unit coded change) along a path."""
    out = []
    for a, b in zip(path, path[1:]):
        k = next(k for k in range(6) if abs(X[a][k] - X[b][k]) > 1e-12)
        lo, hi = RANGES[k]
        dx = (X[b][k] - X[a][k]) / (hi - lo)
        out.append((k, dx, (y[b] - y[a]) / dx))
    return out

if __name__ == "__main__":
    head, rows = load(sys.argv[1])
    X = [r[:6] for r in rows]; y = [r[6] for r in rows]
    for t, p in enumerate(trajectories(X)):
        print("trajectory", t, "rows (1-based, printed order):", [i + 1 for i in p])
