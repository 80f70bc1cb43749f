#!/usr/bin/env python3
"""The twin's calibration measurements (results/maize-sim-to-real/README.md):
per leaf, points per cm² of true one-sided leaf area, the median nearest-
neighbour spacing, and the roughness (RMS distance of each point's 16 nearest
neighbours to their own best plane, median over the leaf's points); and the
spread of the real set's repeated hand measurements. A one-off measurement of
the data with NumPy/SciPy (Debian python3-scipy 1.10.1), not project code.
Run: /usr/bin/python3 results/maize-sim-to-real/calibrate.py REAL_DATASET TWIN_DATASET > calibrate.txt
REAL_DATASET: scripts/maize_polycam_dataset.sh's output; TWIN_DATASET:
same-design/synthetic/data (scripts/maize_sim_to_real.sh writes it)."""
import csv, os, sys
import numpy as np
from scipy.spatial import cKDTree

def points(path, label):
    if path.endswith(".txt"):
        a = np.loadtxt(path)
        return a[a[:, 3] == label, :3]
    raw = open(path, "rb").read()
    head = raw[: raw.index(b"end_header\n") + 11]
    assert b"property int label" in head and b"binary_little_endian" in head, path
    dt = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("nx", "<f4"), ("ny", "<f4"), ("nz", "<f4"),
                   ("r", "u1"), ("g", "u1"), ("b", "u1"), ("label", "<i4")])
    a = np.frombuffer(raw[len(head):], dtype=dt)
    return np.stack([a["x"], a["y"], a["z"]], 1).astype(float)[a["label"] == label]

cache = {}
def leaf_stats(dataset):
    out = []
    for row in csv.DictReader(open(os.path.join(dataset, "manifest.csv"))):
        if row["level"] != "leaf" or not row.get("leaf_area"):
            continue
        path = row["path"] if os.path.isabs(row["path"]) else os.path.join(dataset, row["path"])
        p = points(path, int(row["label"]))
        area_cm2 = float(row["leaf_area"]) * 1e4
        d, i = cKDTree(p).query(p, k=16)
        c = p[i] - p[i].mean(1, keepdims=True)
        ev = np.linalg.eigvalsh(np.einsum("nki,nkj->nij", c, c) / 16)
        out.append((len(p) / area_cm2, np.median(d[:, 1]) * 1e3, np.median(np.sqrt(np.maximum(ev[:, 0], 0))) * 1e3))
    return np.array(out)

for name, ds in (("real", sys.argv[1]), ("twin", sys.argv[2])):
    s = leaf_stats(ds)
    print(f"{name}: {len(s)} leaves; points per cm2 median {np.median(s[:, 0]):.2f} (range {s[:, 0].min():.2f}-"
          f"{s[:, 0].max():.2f}); spacing median {np.median(s[:, 1]):.2f} mm; roughness median {np.median(s[:, 2]):.2f} mm")

# The real truth: 3-4 hand measurements per leaf (leaf_area.csv beside the scans).
src = os.path.dirname(next(r["path"] for r in csv.DictReader(open(os.path.join(sys.argv[1], "manifest.csv")))))
reps = {}
for r in csv.DictReader(open(os.path.join(src, "leaf_area.csv"))):
    reps.setdefault((r["date"], r["plant_num"], r["leaf_num"]), []).append(float(r["area"]))
cv = [np.std(v, ddof=1) / np.mean(v) * 100 for v in reps.values() if len(v) > 1]
print(f"hand measurements: {len(reps)} leaves, {min(map(len, reps.values()))}-{max(map(len, reps.values()))} repeats; "
      f"coefficient of variation of the repeats median {np.median(cv):.1f} % (range {min(cv):.1f}-{max(cv):.1f} %)")
