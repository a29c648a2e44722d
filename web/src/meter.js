// Frame rate and how far behind the simulation the drawn picture is, over a measuring window.
// Latency of a drawn frame: the wall time it is drawn minus the wall time at which the server
// read the state it shows (both from this machine's clock).

export function wallNow() {
  return (performance.timeOrigin + performance.now()) / 1000;
}

export class Meter {
  constructor() { this.reset(); }

  reset() {
    this.start = wallNow();
    this.frames = 0;
    this.states = 0;
    this.latencies = [];
  }

  frame(stateWall) {
    this.frames += 1;
    if (stateWall !== undefined) this.latencies.push(wallNow() - stateWall);
  }

  state() { this.states += 1; }

  report() {
    const seconds = Math.max(wallNow() - this.start, 1e-6);
    const ms = this.latencies.map((s) => s * 1000).sort((a, b) => a - b);
    const pick = (q) => (ms.length ? ms[Math.min(ms.length - 1, Math.floor(q * ms.length))] : null);
    const mean = ms.length ? ms.reduce((a, b) => a + b, 0) / ms.length : null;
    return {
      seconds, frames: this.frames, fps: this.frames / seconds, states_per_s: this.states / seconds,
      latency_ms: { mean, p50: pick(0.5), p95: pick(0.95), max: ms.length ? ms[ms.length - 1] : null, n: ms.length },
    };
  }
}
