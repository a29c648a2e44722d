"""Benchmark: the demo GIF's frames as the demo draws them (record/render.py: TinyRenderer draws
only the rectangle around the robot, the ground and its shadow painted in numpy, frames in worker
processes), against the same without the crop, and against full TinyRenderer frames (the ground
drawn by TinyRenderer, one process), on the same recording, in one run.

    python3 -m my_gurdy_description.bench.render [--bag BAG] [--runs N]

Prints wall seconds (and the workers' CPU seconds) for the whole GIF both ways, the rendering time
as a share of the recorded sim time (the goal: <= 0.5), and how many pixels of the cropped frames
differ from the uncropped ones. The recording is the demo's bag (build/artifacts/demo.bag,
written by `make demo`).
"""
import argparse
import logging
import os
import resource
import sys
import time

import numpy as np

from ..record import render
from ..tools.demo import DEFAULT_OUT, DEFAULT_URDF, FILES


def full_frames(recording, urdf_path, indices, size=(320, 240), fps=20.0, speed=0.5):
    """Frames `indices` drawn as before: the whole scene in TinyRenderer (with its shadows)."""
    start, times, pos, quat, joints, target = render._frame_plan(recording, fps, speed, 0.3, 0.5)
    replay = render.Replay(urdf_path)
    try:
        out = []
        for i in indices:
            replay.pose(pos[i], quat[i], joints[i])
            out.append(replay.render((target[i, 0], target[i, 1], 0.02 + 0.4 * target[i, 2]),
                                     size=size))
        return out
    finally:
        replay.close()


def _children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed_frames(recording, urdf_path, crop):
    """(frames, wall s, CPU s of this process and its workers)."""
    c0, k0, t0 = time.process_time(), _children_cpu(), time.perf_counter()
    frames = render.render_frames(recording, urdf_path, crop=crop)
    wall = time.perf_counter() - t0
    return frames, wall, time.process_time() - c0 + _children_cpu() - k0


def measure(recording, urdf_path=DEFAULT_URDF, full_sample=20, runs=1):
    """{'frames', 'sim', 'crop': [(wall, cpu)], 'whole': [(wall, cpu)], 'differ': pixels,
    'full_per_frame'}: the GIF drawn with and without the crop in turns `runs` times, full
    TinyRenderer frames timed on `full_sample` frames spread over the run."""
    out = {'crop': [], 'whole': []}
    for _ in range(runs):
        cropped, wall, cpu = _timed_frames(recording, urdf_path, True)
        out['crop'].append((wall, cpu))
        whole, wall, cpu = _timed_frames(recording, urdf_path, False)
        out['whole'].append((wall, cpu))
    out['differ'] = int(sum(np.any(a != b, axis=2).sum() for a, b in zip(cropped, whole)))
    n = len(cropped)
    sample = list(range(0, n, max(1, n // full_sample)))
    t0 = time.perf_counter()
    full_frames(recording, urdf_path, sample)
    out['full_per_frame'] = (time.perf_counter() - t0) / len(sample)
    start, end = recording.session
    out.update(frames=n, sim=end - start + 0.8, pixels=n * cropped[0].shape[0] * cropped[0].shape[1])
    return out


def report(r):
    def best(rows):
        return min(rows)
    crop_wall, crop_cpu = best(r['crop'])
    whole_wall, whole_cpu = best(r['whole'])
    return ['render: %d frames of %.2f s of sim; best of %d runs each:' % (r['frames'], r['sim'],
                                                                           len(r['crop'])),
            '   cropped (the demo): %.2f s wall (%.1f ms a frame), %.2f s CPU; %.2f x the sim '
            'time (goal <= 0.5)' % (crop_wall, 1000 * crop_wall / r['frames'], crop_cpu,
                                    crop_wall / r['sim']),
            '   uncropped: %.2f s wall, %.2f s CPU (%.2f x the sim time); cropped / uncropped '
            '%.2f wall, %.2f CPU' % (whole_wall, whole_cpu, whole_wall / r['sim'],
                                     crop_wall / whole_wall, crop_cpu / whole_cpu),
            '   full TinyRenderer frames (ground too, one process): %.1f ms a frame, %.2f x the '
            'sim time' % (1000 * r['full_per_frame'], r['full_per_frame'] * r['frames'] / r['sim']),
            '   pixels differing between cropped and uncropped frames: %d of %d'
            % (r['differ'], r['pixels'])]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--bag', default=os.path.join(DEFAULT_OUT, FILES['bag']))
    parser.add_argument('--urdf', default=DEFAULT_URDF)
    parser.add_argument('--runs', type=int, default=2, help='runs of each way (best counts)')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    if not os.path.exists(args.bag):
        print('bench.render: no %s (make demo writes it)' % args.bag, file=sys.stderr)
        return 1
    from ..record.bag import recording_from_bag
    for line in report(measure(recording_from_bag(args.bag, args.urdf), args.urdf,
                               runs=max(1, args.runs))):
        print(line)
    return 0


if __name__ == '__main__':
    sys.exit(main())
