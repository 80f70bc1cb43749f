#!/usr/bin/env python3
"""Oracle values for tests/harness/select_test.cpp (SelectOracle.*): one
`select` decision on 24 leaves of 6 plants and three methods, computed here
independently of the C++ code: SciPy 1.10.1 (Debian python3-scipy) for the
Wilcoxon signed-rank test, the binomial (McNemar) test and the normal
quantiles; the cluster bootstrap written out here, drawing its clusters with a
pure-Python MT19937-64 and Lemire's bounded draw, seeded as core/random.hpp
derives seeds (derive_seed(seed, "select", trait id)), so the intervals must
match to rounding, not only in distribution.
Run: /usr/bin/python3 tests/harness/oracles/select_oracle.py > tests/harness/oracles/select_oracle.txt
The inputs are written out in full so the C++ test holds the same numbers."""
import math
import numpy as np
from scipy import stats

MASK = (1 << 64) - 1


class MT19937_64:
    """The 64-bit Mersenne Twister (Nishimura and Matsumoto 2000), as std::mt19937_64."""

    def __init__(self, seed):
        self.mt = [0] * 312
        self.mt[0] = seed & MASK
        for i in range(1, 312):
            self.mt[i] = (6364136223846793005 * (self.mt[i - 1] ^ (self.mt[i - 1] >> 62)) + i) & MASK
        self.index = 312

    def next(self):
        if self.index >= 312:
            for i in range(312):
                x = (self.mt[i] & 0xFFFFFFFF80000000) | (self.mt[(i + 1) % 312] & 0x7FFFFFFF)
                xa = x >> 1
                if x & 1:
                    xa ^= 0xB5026F5AA96619E9
                self.mt[i] = self.mt[(i + 156) % 312] ^ xa
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & MASK

    def below(self, n):
        """Uniform in [0, n), Lemire's multiply-and-reject."""
        m = self.next() * n
        low = m & MASK
        if low < n:
            threshold = ((1 << 64) - n) % n
            while low < threshold:
                m = self.next() * n
                low = m & MASK
        return m >> 64


# The C++ standard's check value: the 10000th output of a default-seeded engine.
_e = MT19937_64(5489)
for _ in range(9999):
    _e.next()
assert _e.next() == 9981545732273789042


def derive_seed(seed, a, b=""):
    h = 1469598103934665603 ^ seed
    for s in (a, b):
        for c in s.encode():
            h = ((h ^ c) * 1099511628211) & MASK
        h = ((h ^ 0xFF) * 1099511628211) & MASK
    h = (h + 0x9E3779B97F4A7C15) & MASK
    h = ((h ^ (h >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    h = ((h ^ (h >> 27)) * 0x94D049BB133111EB) & MASK
    return h ^ (h >> 31)


def show(name, xs):
    print(f"{name} = {{{', '.join(repr(float(x)) for x in xs)}}}")


# The data: 6 plants x 4 leaves; method a unbiased, b 3 mm long with a
# plant effect, c between them and failing on leaf 2 of plant 4.
rng = np.random.default_rng(20261222)
plants, leaves = 6, 4
truth = np.round(0.08 + 0.04 * rng.random(plants * leaves), 6)
plant_b = rng.normal(0.003, 0.001, plants)
est_a = np.round(truth + rng.normal(0.0, 0.0008, plants * leaves), 6)
est_b = np.round(truth + np.repeat(plant_b, leaves) + rng.normal(0.0, 0.0005, plants * leaves), 6)
est_c = np.round(truth + rng.normal(0.0007, 0.0008, plants * leaves), 6)
failed_c = 4 * leaves + 1
show("truth", truth)
show("est_a", est_a)
show("est_b", est_b)
show("est_c", est_c)
print("failed_c", failed_c)
cluster = np.repeat(np.arange(plants), leaves)
loss = {"a": np.abs(est_a - truth), "b": np.abs(est_b - truth), "c": np.abs(est_c - truth)}
ok = {"a": np.ones(plants * leaves, bool), "b": np.ones(plants * leaves, bool), "c": np.ones(plants * leaves, bool)}
ok["c"][failed_c] = False

seed, resamples = 7, 2000
draw = MT19937_64(derive_seed(seed, "select", "leaf_length"))
draws = np.array([[draw.below(plants) for _ in range(plants)] for _ in range(resamples)])

pairs = [("a", "b"), ("a", "c"), ("b", "c")]
rows = []
for x, y in pairs:
    both = ok[x] & ok[y]
    d = loss[x][both] - loss[y][both]
    cl = cluster[both]
    sums = np.array([d[cl == c].sum() for c in range(plants)])
    counts = np.array([(cl == c).sum() for c in range(plants)])
    boot = np.array([sums[r].sum() / counts[r].sum() for r in draws])
    low, high = np.percentile(boot, [2.5, 97.5])  # linear interpolation (type 7)
    means = np.array([d[cl == c].mean() for c in range(plants)])
    w = stats.wilcoxon(means, method="exact")
    x_more = sum((~ok[x][cluster == c]).sum() > (~ok[y][cluster == c]).sum() for c in range(plants))
    y_more = sum((~ok[y][cluster == c]).sum() > (~ok[x][cluster == c]).sum() for c in range(plants))
    p_fail = stats.binomtest(min(x_more, y_more), x_more + y_more, 0.5).pvalue if x_more + y_more else 1.0
    # Sample size: Holm's first step over the 3 pairs, at least the exact
    # Wilcoxon floor; equivalence by two one-sided tests at 0.025.
    m, s = means.mean(), means.std(ddof=1)
    a_family = 0.05 / len(pairs)
    floor = math.floor(math.log2(2 / a_family)) + 1
    detect = max(((stats.norm.ppf(1 - a_family / 2) + stats.norm.ppf(0.8)) * s / abs(m)) ** 2, floor)
    rope = 1e-3
    equiv = ((stats.norm.ppf(1 - 0.025) + stats.norm.ppf(0.8)) * s / (rope - abs(m))) ** 2 if abs(m) < rope else math.inf
    rows.append((x, y, len(d), d.mean(), low, high, w.pvalue, p_fail, detect, equiv))

p = np.array([r[6] for r in rows])
order = np.argsort(p, kind="stable")
adj = np.empty(len(p))
run = 0.0
for k, i in enumerate(order):
    run = max(run, min(1.0, (len(p) - k) * p[i]))
    adj[i] = run
for r, pa in zip(rows, adj):
    x, y, n, delta, low, high, pw, pf, detect, equiv = r
    print(f"pair {x} {y} n {n} delta {delta!r} ci_low {low!r} ci_high {high!r} p {pw!r} p_adjusted {pa!r} "
          f"p_failures {pf!r} detect {detect!r} equivalence {equiv!r}")
