"""Augmented Random Search (Mania, Guy, Recht 2018: "Simple random search provides a competitive
approach to reinforcement learning", ARS V2-t), numpy only, on a linear policy.

One iteration with weights M, normalisation (mu, sigma) and N directions delta_k (standard normal,
drawn from numpy's Generator seeded with (seed, iteration): an iteration repeats bit for bit, and
a resumed run continues exactly as the uninterrupted one):
  r+_k, r-_k = returns of M +- noise * delta_k, each pair on the same episode seed
  the b directions with the largest max(r+_k, r-_k) kept; sigma_R the std of their 2b returns
  M <- M + step_size / (b * sigma_R) * sum_k (r+_k - r-_k) delta_k
  (mu, sigma) <- the running mean and std of every observation of the iteration's rollouts
Plus `eval_episodes` rollouts of M itself (fixed seeds) for the learning curve.
"""
import numpy as np

from .policy import STD_FLOOR


class ObsStats:
    """Running sums of observations: mean and std of all seen so far."""

    def __init__(self, size, count=0.0, total=None, total_sq=None):
        self.count = float(count)
        self.total = np.zeros(size) if total is None else np.array(total, np.float64)
        self.total_sq = np.zeros(size) if total_sq is None else np.array(total_sq, np.float64)

    def add(self, count, total, total_sq):
        self.count += count
        self.total += total
        self.total_sq += total_sq

    @property
    def mean(self):
        return self.total / self.count if self.count else np.zeros_like(self.total)

    @property
    def std(self):
        if not self.count:
            return np.ones_like(self.total)
        var = np.maximum(self.total_sq / self.count - self.mean ** 2, 0.0)
        return np.maximum(np.sqrt(var), STD_FLOOR)


def episode_seed(seed, iteration, k):
    """The episode seed of direction k in an iteration (k < 0: the evaluation episodes, the same
    in every iteration)."""
    if k < 0:
        return int(np.random.SeedSequence([seed, 1 << 30, -k]).generate_state(1)[0])
    return int(np.random.SeedSequence([seed, iteration, k]).generate_state(1)[0])


def iteration_jobs(weights, stats, seed, iteration, directions, noise, eval_episodes, mask=None):
    """(deltas, jobs): the iteration's directions and its rollouts as (weights, mu, sigma, seed)
    jobs: + and - of each direction in turn, then the evaluation episodes. mask (n_observations,
    of 0 and 1, or None for all): the observations whose weights are searched; the others' stay."""
    rng = np.random.default_rng([seed, iteration])
    deltas = rng.standard_normal((directions,) + weights.shape)
    if mask is not None:
        deltas *= np.asarray(mask, np.float64)
    mu, sigma = stats.mean, stats.std
    jobs = []
    for k in range(directions):
        s = episode_seed(seed, iteration, k)
        jobs.append((weights + noise * deltas[k], mu, sigma, s))
        jobs.append((weights - noise * deltas[k], mu, sigma, s))
    for e in range(eval_episodes):
        jobs.append((weights, mu, sigma, episode_seed(seed, iteration, -1 - e)))
    return deltas, jobs


def update(weights, deltas, returns_plus, returns_minus, top, step_size):
    """The ARS step (see the module docstring); returns the new weights."""
    rp, rm = np.asarray(returns_plus), np.asarray(returns_minus)
    top = max(1, min(top, len(rp)))
    order = np.argsort(-np.maximum(rp, rm), kind='stable')[:top]
    sigma_r = np.std(np.concatenate([rp[order], rm[order]]))
    if not sigma_r > 1e-12:
        return weights
    step = np.tensordot(rp[order] - rm[order], deltas[order], axes=1)
    return weights + step_size / (top * sigma_r) * step
