"""The gaits' feedback loops, ROS-free (time injected), on the body state the walking controller
reads in the control loop (the base state handle: position and yaw).

HeadingHold   yaw follows the integral of the commanded yaw rate (PI)
VelocityHold  the body's planar velocity follows the commanded one (integral, relative)
TurnHold      the base model's on/off turn on the spot (its rate cannot be commanded directly)
"""
import math

from my_gurdy_description.angles import normalize_angle


class HeadingHold:
    """Closed-loop heading: the body's yaw should follow the integral of the commanded yaw rate
    from when walking started; the returned yaw rate command adds a PI correction of the error,
    at most max_heading_rate: heading_gain * error plus the integral of integral_gain * error
    (itself at most max_heading_rate).

    The integral takes out the steady yaw error a proportional loop leaves: the walking wave
    yaws the body one way and the gait turns weakly against its swing wave, so with the gain
    alone the heading settled 10-27 deg off. integral_gain defaults to gain ** 2 / 4, which makes
    the loop on the yaw (an integrator of the commanded rate) critically damped.
    """

    def __init__(self, gain, max_rate, integral_gain=None):
        self.gain, self.max_rate = gain, max_rate
        self.integral_gain = gain * gain / 4.0 if integral_gain is None else integral_gain
        self.reset()

    def reset(self):
        self.reference = self.last_time = None
        self.integral, self.error = 0.0, 0.0

    def rate(self, time, yaw, wz):
        if yaw is None or self.gain == 0:
            return wz
        if self.reference is None:
            self.reference, self.last_time = yaw, time
        dt = max(0.0, time - self.last_time)
        self.reference = normalize_angle(self.reference + wz * dt)
        self.last_time = time
        # the integral of the error up to the previous call (rectangles), then this error
        limit = self.max_rate
        self.integral = max(-limit, min(limit, self.integral + self.integral_gain * self.error * dt))
        self.error = normalize_angle(self.reference - yaw)
        extra = self.gain * self.error + self.integral
        return wz + max(-limit, min(limit, extra))


class VelocityHold:
    """Closed-loop planar velocity: the body's velocity over the last `window` s (its world
    positions, seen in the body frame at the current yaw) against the commanded (vx, vy). The
    gait is sent the command times a complex factor g (a scale for the speed and a rotation for
    the course), g integrating gain * (commanded - achieved) / commanded; g starts at 1 and the
    command sent is at most max_speed (g stops growing there). Relative, so a new speed or
    direction starts from what the gait needed just before; reset() when the body stands.

    The open-loop gait slips: through ROS it reached 27-70 % of a commanded 0.03 m/s, with the
    course off by up to 55 deg."""

    def __init__(self, gain, window, max_speed, max_factor=4.0):
        self.gain, self.window, self.max_speed = gain, window, max_speed
        self.max_factor = max_factor
        self.reset()

    def reset(self):
        self.samples, self.factor, self.last_time = [], complex(1.0, 0.0), None

    def command(self, time, x, y, yaw, vx, vy):
        """(vx, vy) to send for the commanded (vx, vy) (body frame) given the base pose."""
        v = complex(vx, vy)
        if self.gain == 0 or v == 0 or x is None:
            return self._limit(v)
        samples = self.samples
        samples.append((time, x, y))
        while samples[0][0] < time - self.window:
            samples.pop(0)
        dt = 0.0 if self.last_time is None else max(0.0, time - self.last_time)
        self.last_time = time
        t0, x0, y0 = samples[0]
        span = time - t0
        if span >= 0.5 * self.window:
            achieved = complex(x - x0, y - y0) / span * complex(math.cos(yaw), -math.sin(yaw))
            factor = self.factor + self.gain * (v - achieved) / v * dt
            limit = min(self.max_factor, self.max_speed / abs(v))
            if abs(factor) > limit:
                factor *= limit / abs(factor)
            self.factor = factor
        return self._limit(self.factor * v)

    def _limit(self, u):
        if abs(u) > self.max_speed:
            u *= self.max_speed / abs(u)
        return u.real, u.imag


class TurnHold:
    """On/off yaw-rate loop: update() says whether to turn now (+1 / -1) or stand (0) so that
    the measured yaw follows the integral of the commanded rate: turn while the body lags by more
    than `band`, stand while it is more than `band` ahead. `lead` is how far (rad, in the
    commanded sense) that integral is ahead of the body, at most max_lead (a body that cannot
    keep up does not build up a debt)."""

    def __init__(self, band, max_lead):
        self.band, self.max_lead = band, max_lead
        self.reset()

    def reset(self):
        self.lead = self.last_time = self.last_yaw = self.sense = None
        self.turning = False

    def update(self, time, yaw, wz):
        if yaw is None or wz == 0:
            self.reset()
            return 0
        sense = 1 if wz > 0 else -1
        if self.lead is not None and sense != self.sense:
            self.reset()                                          # a new turn the other way
        self.sense = sense
        if self.lead is None:
            self.lead, self.last_time, self.last_yaw = 0.0, time, yaw
        turned = normalize_angle(yaw - self.last_yaw)             # small per update: no wrap issue
        self.lead = min(self.max_lead, self.lead + sense * (wz * max(0.0, time - self.last_time)
                                                            - turned))
        self.last_time, self.last_yaw = time, yaw
        if self.turning and self.lead < -self.band:
            self.turning = False
        elif not self.turning and self.lead > self.band:
            self.turning = True
        return sense if self.turning else 0
