"""Time that stands still while paused (ROS-free, time injected).

The joint mover pauses while the fall monitor recovers the robot (<ns>/recovering): a move's
timeout must not run meanwhile, and the mover must not fight the recovery with its targets."""


class PauseTimer:
    """`time(now)` = now minus the time spent paused; `set(paused, now)` on every change."""

    def __init__(self):
        self.paused_total = 0.0
        self.since = None

    @property
    def paused(self):
        return self.since is not None

    def set(self, paused, now):
        if paused and self.since is None:
            self.since = now
        elif not paused and self.since is not None:
            self.paused_total += max(0.0, now - self.since)
            self.since = None

    def time(self, now):
        held = max(0.0, now - self.since) if self.since is not None else 0.0
        return now - self.paused_total - held
