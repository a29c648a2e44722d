"""Wall-clock pacing of a lockstep simulation, and sim-time throttles (ROS-free)."""
import time

from ..timing import steps_near_rate

# s ahead of the wall schedule before a real-time loop sleeps: it runs in bursts of ~4 steps (a
# sleep and its wake-up cost ~20 us of CPU here, and a step after a sleep runs on cold caches:
# bench/stepping.py paced_physics measures it)
SLACK = 0.004


class Pacer:
    """Sleeps so that sim time runs at real_time_factor x wall time (0 = never sleeps).

    Tracks an absolute schedule (no drift) and sleeps only when ahead by more than `slack`
    seconds, so a 1 kHz loop costs few system calls. When it falls behind by more than `resync`
    seconds (a stall), it restarts the schedule instead of running flat out to catch up."""

    def __init__(self, time_step, real_time_factor, slack=SLACK, resync=0.1, clock=time.perf_counter,
                 sleep=time.sleep):
        self.period = time_step / real_time_factor if real_time_factor > 0 else 0.0
        self.slack, self.resync = slack, resync
        self.clock, self.sleep = clock, sleep
        self.restart()

    def restart(self):
        self.start = self.clock()
        self.steps = 0

    def burst(self, most):
        """How many steps to run back to back now: as many as a wait() after each would let run
        before one of them sleeps, i.e. those due within `slack` of now, and one more (at
        least 1, at most `most`; `most` when not paced). Then wait(steps)."""
        if not self.period:
            return most
        due = int((self.clock() + self.slack - self.start) / self.period) - self.steps + 1
        return max(1, min(most, due))

    def wait(self, steps=1):
        """Call after every `steps` steps."""
        if not self.period:
            return
        self.steps += steps
        ahead = self.start + self.steps * self.period - self.clock()
        if ahead > self.slack:
            self.sleep(ahead)
        elif ahead < -self.resync:
            self.restart()


class Throttle:
    """Is a publish due at this step? rate_hz in sim time; 0 = every step."""

    def __init__(self, rate_hz, time_step):
        self.every = steps_near_rate(rate_hz, time_step)
        self.reset()

    def reset(self):
        self.last = None

    def due(self, step):
        if self.last is None or step - self.last >= self.every or step < self.last:
            self.last = step
            return True
        return False
