#!/usr/bin/env python3
"""Oracle values for tests/harness/paired_stats_test.cpp, computed once with
SciPy (Debian python3-scipy 1.10.1), an implementation independent of ours.
Run: python3 tests/harness/oracles/paired_stats_oracle.py > tests/harness/oracles/paired_stats_oracle.txt
The inputs are written out in full so the C++ test holds the same numbers."""
import numpy as np
from scipy import stats

rng = np.random.default_rng(20261221)
def show(name, xs): print(f"{name} = {{{', '.join(repr(float(x)) for x in xs)}}}")

# Wilcoxon, exact (12 distinct non-zero differences).
d_exact = np.round(rng.normal(0.4, 1.0, 12), 6)
show("d_exact", d_exact)
r = stats.wilcoxon(d_exact, method="exact")
print("wilcoxon_exact statistic", repr(float(r.statistic)), "p", repr(float(r.pvalue)))
# Wilcoxon, normal approximation with ties (values rounded to 0.5) and zeros.
d_ties = np.round(rng.normal(0.3, 1.0, 40) * 2) / 2
show("d_ties", d_ties)
r = stats.wilcoxon(d_ties, method="approx")
print("wilcoxon_ties statistic", repr(float(r.statistic)), "p", repr(float(r.pvalue)))
# Wilcoxon, n = 80 (auto -> approx).
d_large = np.round(rng.normal(-0.1, 1.0, 80), 6)
show("d_large", d_large)
r = stats.wilcoxon(d_large)
print("wilcoxon_large statistic", repr(float(r.statistic)), "p", repr(float(r.pvalue)))

# Holm (step-down), written out independently.
p = np.array([0.01, 0.04, 0.03, 0.005, 0.2, 0.04])
order = np.argsort(p, kind="stable"); m = len(p); adj = np.empty(m); run = 0.0
for k, i in enumerate(order):
    run = max(run, min(1.0, (m - k) * p[i])); adj[i] = run
show("holm_p", p); show("holm_adjusted", adj)

# McNemar exact = two-sided binomial test on the discordant pairs.
print("mcnemar 3 vs 11 p", repr(float(stats.binomtest(3, 14, 0.5).pvalue)))
print("mcnemar 0 vs 6 p", repr(float(stats.binomtest(0, 6, 0.5).pvalue)))

# Samples to decide (normal quantiles).
z = stats.norm.ppf(0.975) + stats.norm.ppf(0.8)
print("detect m=0.5 s=2 n", repr(float((z * 2 / 0.5) ** 2)))
z = stats.norm.ppf(0.95) + stats.norm.ppf(0.8)
print("equivalence m=0.2 s=1 rope=0.5 n", repr(float((z * 1 / (0.5 - 0.2)) ** 2)))

# Kendall tau-b with ties.
x = [1, 2, 3, 4, 5, 6, 7, 8]; y = [2, 1, 4, 3, 6, 6, 8, 7]
print("kendall_tau_b", repr(float(stats.kendalltau(x, y).statistic)))

# Kendall's tau-b with its exact two-sided p-value (no ties: SciPy's exact
# distribution), two rankings of 5 and of 7 methods.
for name, x, y in (("kendall5", [1, 2, 3, 4, 5], [2, 1, 3, 5, 4]),
                   ("kendall7", [1, 2, 3, 4, 5, 6, 7], [3, 1, 2, 7, 5, 4, 6])):
    r = stats.kendalltau(x, y, method="exact")
    print(name, "tau", repr(float(r.statistic)), "p", repr(float(r.pvalue)))
