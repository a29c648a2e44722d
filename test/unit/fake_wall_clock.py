"""A wall clock for the server's pacing tests: calling it tells the time, sleep(s) advances it
by s and records s."""


class FakeClock:
    def __init__(self):
        self.t = 0.0
        self.slept = []

    def __call__(self):
        return self.t

    def sleep(self, s):
        self.slept.append(s)
        self.t += s
