"""Stepping the paused world for clients (ROS-free): the rules of /gazebo/step_physics.

While the simulation is paused, a request for N > 0 physics steps runs exactly N lockstep
iterations (controllers, physics, sensors, as when it runs) and then replies with the sim time
reached. Refused, with the world unchanged, while it runs, for N <= 0 and for more than
MAX_STEPS in one call.

No request holds the simulation: the server's loop runs the steps in slices of at most its
batch (FAST_BATCH steps, ~1 ms of wall time for Gurdy), and every other service is answered
between two slices. Requests queue: one sent while another runs starts when that one is done
(first come, first served). pause_physics, unpause_physics and reset_simulation cancel the
running request and every queued one: each replies success false with the steps it took
(0 for a queued one), so `pause_physics` is the way to stop a long request.
"""
import collections
import threading

MAX_STEPS = 1000000          # per call: 1000 s sim at the default 1 ms step


def refusal(paused, steps):
    """Why a step request cannot run (one line), or None when it can."""
    if isinstance(steps, bool) or not isinstance(steps, int):
        return 'steps must be a whole number, got %r' % (steps,)
    if not paused:
        return 'the simulation is running: pause it first (/gazebo/pause_physics)'
    if steps <= 0:
        return 'steps must be > 0, got %d' % steps
    if steps > MAX_STEPS:
        return 'at most %d steps per call, got %d' % (MAX_STEPS, steps)
    return None


class StepRequest:
    """One accepted request: `steps` to take, `done` so far, `cancelled` (why) or None, and
    `stamp` (the sim time in ns when it ended, for the reply)."""

    def __init__(self, steps):
        self.steps, self.done, self.cancelled, self.stamp = steps, 0, None, None
        self.finished = threading.Event()

    @property
    def success(self):
        return self.cancelled is None and self.done == self.steps

    @property
    def message(self):
        if self.cancelled is not None:
            return '%d of %d steps done: cancelled by %s' % (self.done, self.steps, self.cancelled)
        return '%d steps done' % self.done

    def wait(self, timeout):
        """True once finished (all steps taken or cancelled)."""
        return self.finished.wait(timeout)


class StepQueue:
    """The accepted requests, first come first served. submit() from a service thread; the
    loop calls next_slice(batch) and took(k) (under the server's lock); cancel() from pause,
    unpause and reset."""

    def __init__(self):
        self._lock = threading.Lock()
        self._requests = collections.deque()

    def submit(self, steps):
        request = StepRequest(steps)
        with self._lock:
            self._requests.append(request)
        return request

    def next_slice(self, batch):
        """Steps to take now for the request at the head (at most `batch`), 0 when none waits."""
        with self._lock:
            if not self._requests:
                return 0
            head = self._requests[0]
            return min(batch, head.steps - head.done)

    def took(self, k, stamp):
        """The loop took k steps for the head request, reaching sim time `stamp`; returns the
        request when that finished it."""
        with self._lock:
            head = self._requests[0]
            head.done += k
            if head.done < head.steps:
                return None
            self._requests.popleft()
        head.stamp = stamp
        head.finished.set()
        return head

    def cancel(self, why, stamp):
        """Every request (running and queued) ends now, at sim time `stamp`; returns how many
        there were."""
        with self._lock:
            requests, self._requests = list(self._requests), collections.deque()
        for request in requests:
            request.cancelled, request.stamp = why, stamp
            request.finished.set()
        return len(requests)

    def __len__(self):
        with self._lock:
            return len(self._requests)
