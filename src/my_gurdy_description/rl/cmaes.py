"""CMA-ES (Hansen's covariance matrix adaptation evolution strategy, through the maintained `cma`
package) on the searched weights of a linear policy.

One iteration (a generation): `popsize` candidate weight vectors drawn from the search
distribution, every one scored by the mean return of the same `episodes` episodes (seeds drawn
from (seed, iteration): the candidates of a generation differ only by their weights); the
distribution's mean, step size and covariance then move towards the better candidates. The
policy is the distribution's mean. The observations enter unnormalised (mean 0, std 1 in the
policy file): the inputs the recipe searches (the bias, the clock, the scaled command and its
parts) are of order 1 already, and a fixed scale keeps a candidate's meaning from one generation
to the next.

The search's state (the `cma` object and numpy's global generator, which `cma` draws from) is
kept as a pickle beside the policy file (FILE.cma.pickle): --resume continues from it exactly as
the uninterrupted run would have gone on.
"""
import os
import pickle

import numpy as np

from .ars import episode_seed


class CmaSearch:
    """CMA-ES over the entries of a (n_actions, n_observations) weight matrix that `mask`
    (n_observations of 0/1, None: all) selects, starting from `base` (default 0); the other
    entries keep base's values. `stage`: what the search is of (the trainer's schedule)."""

    def __init__(self, shape, mask, sigma, seed, popsize=None, base=None, stage=None):
        import cma
        self.shape = tuple(shape)
        mask = np.ones(self.shape[1]) if mask is None else np.asarray(mask)
        self.index = np.argwhere(np.broadcast_to(mask > 0, self.shape))
        self.base = np.zeros(self.shape) if base is None else np.array(base, np.float64)
        self.stage = stage
        options = {'seed': int(seed) + 1, 'verbose': -9}      # cma reads seed 0 as "random"
        if popsize:
            options['popsize'] = int(popsize)
        x0 = self.base[self.index[:, 0], self.index[:, 1]]
        self.es = cma.CMAEvolutionStrategy(x0, float(sigma), options)
        self.random_state = np.random.get_state()
        self.candidates = None
        self.iteration = 0

    @property
    def popsize(self):
        return self.es.popsize

    def weights(self, x=None):
        """The weight matrix of a candidate vector (default: the distribution's mean)."""
        w = self.base.copy()
        w[self.index[:, 0], self.index[:, 1]] = self.es.mean if x is None else x
        return w

    def iteration_jobs(self, seed, iteration, episodes, eval_episodes, commands=None):
        """The generation's rollouts as (weights, mu, sigma, seed, command) jobs: every candidate
        on each of the `episodes` seeds in turn (with commands[e] held, or None: the env's own
        draw), then `eval_episodes` of the mean (the same seeds in every generation, as ARS's
        evaluation, with the env's draw)."""
        np.random.set_state(self.random_state)
        self.candidates = self.es.ask()
        self.random_state = np.random.get_state()
        zero, one = np.zeros(self.shape[1]), np.ones(self.shape[1])
        seeds = [episode_seed(seed, iteration, e) for e in range(episodes)]
        commands = commands or [None] * episodes
        jobs = [(self.weights(x), zero, one, s, c) for x in self.candidates
                for s, c in zip(seeds, commands)]
        jobs += [(self.weights(), zero, one, episode_seed(seed, iteration, -1 - e), None)
                 for e in range(eval_episodes)]
        return jobs

    def update(self, returns):
        """Tell the search the candidates' returns (popsize x episodes, in job order)."""
        r = np.asarray(returns, np.float64).reshape(len(self.candidates), -1).mean(axis=1)
        self.es.tell(self.candidates, list(-r))
        self.candidates = None
        return r

    def save(self, path):
        tmp = path + '.tmp'
        with open(tmp, 'wb') as f:
            pickle.dump({'es': self.es, 'random_state': self.random_state, 'shape': self.shape,
                         'index': self.index, 'iteration': self.iteration, 'base': self.base,
                         'stage': self.stage}, f, pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)

    @classmethod
    def load(cls, path):
        with open(path, 'rb') as f:
            state = pickle.load(f)
        search = cls.__new__(cls)
        search.es, search.random_state = state['es'], state['random_state']
        search.shape, search.index = tuple(state['shape']), state['index']
        search.iteration, search.base = state['iteration'], state['base']
        search.stage = state['stage']
        search.candidates = None
        return search
