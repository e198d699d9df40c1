"""Can generated motions be told from real ones? A nearest-neighbour two-sample test.

Both samples are pooled and each point is classified by the label of its nearest other point
(leave-one-out 1-nearest-neighbour, Euclidean); the accuracy is the share classified right.
If the samples come from one distribution a point's nearest neighbour is any other point
with equal odds, so the expected accuracy (the chance level) is
(n_a (n_a - 1) + n_b (n_b - 1)) / (n (n - 1)): just under 50 % for equal sizes. Near 100 %
the samples are told apart; well below chance each generated point sits next to a real one
(copies). The p-value and the 95 % range of accuracies under "same distribution" come from
permuting the labels over the fixed neighbour graph.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class TwoSampleResult:
    accuracy: float
    chance: float  # expected accuracy when both samples come from one distribution
    p_value: float  # share of label permutations at least as accurate (one-sided)
    null_low: float  # 2.5th percentile of the permutation accuracies
    null_high: float  # 97.5th percentile
    sizes: tuple[int, int]
    permutations: int

    def to_dict(self) -> dict:
        d = asdict(self)
        d["sizes"] = list(self.sizes)
        return d


def chance_accuracy(n_a: int, n_b: int) -> float:
    """Expected leave-one-out 1-NN accuracy when labels carry no information."""
    n = n_a + n_b
    return (n_a * (n_a - 1) + n_b * (n_b - 1)) / (n * (n - 1))


def nearest_neighbour_test(a: np.ndarray, b: np.ndarray, permutations: int = 1000,
                           seed: int = 0) -> TwoSampleResult:
    """Leave-one-out 1-NN two-sample test of samples a (n_a, d) and b (n_b, d)."""
    a, b = np.atleast_2d(a).astype(float), np.atleast_2d(b).astype(float)
    if len(a) < 2 or len(b) < 2 or a.shape[1] != b.shape[1]:
        raise ValueError(f"two-sample test needs two samples of >= 2 points of one dimension; "
                         f"got {a.shape} and {b.shape}")
    x = np.vstack([a, b])
    labels = np.repeat([0, 1], [len(a), len(b)])
    sq = np.sum(x ** 2, axis=1)
    distance = sq[:, None] + sq[None, :] - 2.0 * x @ x.T
    np.fill_diagonal(distance, np.inf)
    nearest = np.argmin(distance, axis=1)
    accuracy = float(np.mean(labels[nearest] == labels))
    rng = np.random.default_rng(seed)
    null = np.empty(permutations)
    for k in range(permutations):
        shuffled = rng.permutation(labels)
        null[k] = np.mean(shuffled[nearest] == shuffled)
    return TwoSampleResult(
        accuracy=accuracy, chance=chance_accuracy(len(a), len(b)),
        p_value=float((1 + np.sum(null >= accuracy)) / (1 + permutations)),
        null_low=float(np.percentile(null, 2.5)), null_high=float(np.percentile(null, 97.5)),
        sizes=(len(a), len(b)), permutations=permutations)
