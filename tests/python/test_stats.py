"""stewartlab.stats against closed forms, SciPy on known samples, and synthetic data whose answer
is known."""
import math
import os
import sys
import unittest

import numpy as np
import pandas as pd

sys.path.insert(0, os.path.join(os.environ.get("STEWARTLAB_SOURCE_DIR", "../.."), "python"))
from stewartlab import stats  # noqa: E402


def wilson_closed_form(k, n, z=1.959963984540054):
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return centre - half, centre + half


class WilsonTest(unittest.TestCase):
    def test_matches_the_closed_form(self):
        for k, n in [(0, 10), (3, 10), (10, 10), (37, 200), (1, 1)]:
            low, high = stats.wilson_interval(k, n)
            want_low, want_high = wilson_closed_form(k, n)
            self.assertAlmostEqual(low, want_low, places=10)
            self.assertAlmostEqual(high, want_high, places=10)

    def test_no_trials_is_no_rate(self):
        self.assertTrue(all(math.isnan(x) for x in stats.wilson_interval(0, 0)))


class ExactIntervalTest(unittest.TestCase):
    def test_ends_in_closed_form(self):
        # No failure of n: the upper end is the p with (1 - p)^n = 0.025; all failed: the lower
        # end is the p with p^n = 0.025.
        for n in (1, 4, 12, 200):
            low, high = stats.exact_interval(0, n)
            self.assertEqual(low, 0.0)
            self.assertAlmostEqual(high, 1 - 0.025 ** (1 / n), places=10)
            low, high = stats.exact_interval(n, n)
            self.assertAlmostEqual(low, 0.025 ** (1 / n), places=10)
            self.assertEqual(high, 1.0)

    def test_binomial_tails_at_the_ends_are_two_and_a_half_percent(self):
        from scipy.stats import binom
        for k, n in [(3, 10), (37, 200), (1, 2)]:
            low, high = stats.exact_interval(k, n)
            self.assertAlmostEqual(binom.sf(k - 1, n, low), 0.025, places=9)  # P(X >= k | low)
            self.assertAlmostEqual(binom.cdf(k, n, high), 0.025, places=9)    # P(X <= k | high)

    def test_no_trials_is_no_rate(self):
        self.assertTrue(all(math.isnan(x) for x in stats.exact_interval(0, 0)))


class DescribeTest(unittest.TestCase):
    def test_percentiles_of_a_known_sample_ignore_failures(self):
        values = np.concatenate([np.arange(1.0, 102.0), [np.nan, np.inf]])  # 1..101
        d = stats.describe(values)
        self.assertEqual(d["n"], 101)
        self.assertEqual(d["median"], 51.0)
        self.assertEqual(d["q25"], 26.0)
        self.assertEqual(d["q75"], 76.0)
        self.assertEqual(d["p05"], 6.0)
        self.assertEqual(d["p95"], 96.0)


class PairedComparisonTest(unittest.TestCase):
    def test_win_rate_and_dropped_pairs(self):
        reference = np.array([1.0, 2.0, 3.0, 4.0, np.nan])
        law = np.array([0.5, 3.0, 1.0, 2.0, 1.0])
        c = stats.paired_comparison(law, reference, n_resamples=999)
        self.assertEqual(c["pairs"], 4)
        self.assertEqual(c["pairs_dropped"], 1)
        self.assertAlmostEqual(c["win_rate"], 0.75)
        self.assertEqual((c["win_low"], c["win_high"]), stats.wilson_interval(3, 4))
        self.assertAlmostEqual(c["ratio_median"], np.median([0.5, 1.5, 1 / 3, 0.5]))

    def test_reproducible_from_the_seed(self):
        rng = np.random.default_rng(3)
        ref = rng.lognormal(size=40)
        law = ref * rng.lognormal(-0.5, 0.3, size=40)
        a = stats.paired_comparison(law, ref, seed=11, n_resamples=999)
        b = stats.paired_comparison(law, ref, seed=11, n_resamples=999)
        self.assertEqual(a, b)
        self.assertLess(a["wilcoxon_p"], 1e-6)  # the law is clearly better
        self.assertLess(a["ratio_high"], 1.0)

    def test_bootstrap_interval_covers_the_true_median_at_its_rate(self):
        # Ratios drawn from a log-normal whose median is exp(mu): a 95 % interval should cover it
        # in about 95 % of repetitions (percentile bootstrap is a little liberal at n = 60).
        rng = np.random.default_rng(2024)
        mu, repetitions, covered = -0.3, 200, 0
        for r in range(repetitions):
            ref = np.ones(60)
            law = rng.lognormal(mu, 0.5, size=60)
            c = stats.paired_comparison(law, ref, seed=r, n_resamples=999)
            covered += c["ratio_low"] <= math.exp(mu) <= c["ratio_high"]
        self.assertGreaterEqual(covered / repetitions, 0.88)
        self.assertLessEqual(covered / repetitions, 0.99)


class SensitivityTest(unittest.TestCase):
    def test_prcc_recovers_a_known_monotone_dependence(self):
        rng = np.random.default_rng(7)
        n = 400
        params = pd.DataFrame({"friction": rng.uniform(800, 1200, n),
                               "payload": rng.uniform(0, 300, n),
                               "noise": rng.uniform(0.5, 2.0, n),
                               "fixed": np.full(n, 1.0)})
        # Strongly monotone (non-linear) in friction, weakly in payload, not at all in noise.
        metric = np.exp(params["friction"] / 100) * (1 + 0.002 * params["payload"]) \
            * rng.lognormal(0, 0.05, n)
        table = stats.sensitivity(params, metric)
        self.assertEqual(list(table.index[:2]), ["friction", "payload"])
        self.assertGreater(table.loc["friction", "prcc"], 0.95)
        self.assertGreater(table.loc["payload", "prcc"], 0.5)
        self.assertLess(abs(table.loc["noise", "prcc"]), 0.15)
        self.assertTrue(math.isnan(table.loc["fixed", "prcc"]))
        self.assertGreater(table.loc["friction", "spearman"], 0.9)


class EcdfTest(unittest.TestCase):
    def test_steps_of_one_over_n(self):
        x, p = stats.ecdf([3.0, 1.0, np.nan, 2.0])
        self.assertEqual(list(x), [1.0, 2.0, 3.0])
        self.assertEqual(list(p), [1 / 3, 2 / 3, 1.0])


class ParetoFrontTest(unittest.TestCase):
    def test_non_dominated_points(self):
        # (1, 5) (2, 3) (4, 1) trade off; (3, 4) is beaten by (2, 3); a tie on both costs keeps
        # both; a NaN is never on the front.
        a = [1.0, 2.0, 3.0, 4.0, 2.0, np.nan]
        b = [5.0, 3.0, 4.0, 1.0, 3.0, 0.0]
        self.assertEqual(list(stats.pareto_front(a, b)), [True, True, False, True, True, False])

    def test_against_brute_force_on_random_points(self):
        rng = np.random.default_rng(3)
        a, b = rng.random(40), rng.random(40)
        front = stats.pareto_front(a, b)
        for i in range(40):
            beaten = any(a[j] <= a[i] and b[j] <= b[i] and (a[j] < a[i] or b[j] < b[i])
                         for j in range(40))
            self.assertEqual(front[i], not beaten)

    def test_sensitivity_without_finite_metric(self):
        table = stats.sensitivity(pd.DataFrame({"x": [1.0, 2.0, 3.0, 4.0]}), [np.nan] * 4)
        self.assertTrue(math.isnan(table.loc["x", "spearman"]))


if __name__ == "__main__":
    unittest.main()
