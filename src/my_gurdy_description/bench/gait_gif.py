"""The learned gait beside the hand-written one, as one GIF: on the left a walking policy in
GurdyWalk-v0 (rl/env.py, randomisation off, rendered by the demo's renderer), on the right the
walking controller's wave gait on the yaw-joints variant in the ROS-free harness (the gait
`gurdy_walk.launch` runs), both commanded forward for the same sim time.

    python3 -m my_gurdy_description.bench.gait_gif [--policy config/policy/base.npz]
        [--speed 0.025] [--seconds 6] [--fps 10] [--out build/artifacts/gaits.gif]
"""
import argparse
import os
import sys
import tempfile

import numpy as np
from PIL import Image, ImageDraw

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.record.render import Replay, write_gif
from my_gurdy_description.resources import artifacts_dir, resource

SIZE = (320, 240)


def learned_frames(policy_path, speed, seconds, fps):
    """Frames of the policy walking forward at `speed` in the environment."""
    from my_gurdy_description.rl.env import GurdyWalkEnv
    from my_gurdy_description.rl.policy import LinearPolicy
    policy = LinearPolicy.load(policy_path)
    env = GurdyWalkEnv(policy.variant, config=dict(policy.env_config, episode_seconds=seconds),
                       render_mode='rgb_array', randomisation={'enabled': False})
    try:
        obs, _ = env.reset(seed=0, options={'command': (speed, 0.0, 0.0)})
        every = max(1, int(round(1.0 / (fps * env.dt))))
        frames, k, done = [env.render()], 0, False
        while not done:
            obs, _, terminated, truncated, _ = env.step(policy.act(obs))
            done = terminated or truncated
            k += 1
            if k % every == 0:
                frames.append(env.render())
        return policy.variant, frames
    finally:
        env.close()


def handwritten_frames(speed, seconds, fps):
    """Frames of the walking controller's gait (yaw-joints variant) commanded forward."""
    from my_gurdy_description.bench.walk import XACRO, HarnessWalker
    from my_gurdy_description.description.generate import run_xacro
    walker = HarnessWalker(yaw_joints=True)
    with tempfile.TemporaryDirectory(prefix='gurdy_gif_') as tmp:
        path = os.path.join(tmp, 'gurdy.urdf')
        with open(path, 'w', encoding='utf-8') as f:
            f.write(run_xacro(XACRO, {'yaw_joints': 'true'}))
        replay = Replay(path)
        robot, frames = walker.harness.robot, []

        def frame():
            pos, q = robot.base_pose()
            replay.pose(pos, q, robot.joint_positions())
            frames.append(replay.render((pos[0], pos[1], 0.05), size=SIZE))
        try:
            walker.reset()
            frame()
            for _ in range(int(round(seconds * fps))):
                walker.controller.set_command(speed, 0.0, 0.0)
                walker.harness.run(1.0 / fps)
                frame()
        finally:
            replay.close()
            walker.close()
    return frames


def side_by_side(left, right, labels):
    """One frame of two panels with their labels (the shorter film holds its last frame)."""
    n = max(len(left), len(right))
    out = []
    for k in range(n):
        panels = [left[min(k, len(left) - 1)], right[min(k, len(right) - 1)]]
        image = Image.fromarray(np.concatenate(panels, axis=1))
        draw = ImageDraw.Draw(image)
        for i, text in enumerate(labels):
            draw.text((8 + i * SIZE[0], 6), text, fill=(20, 20, 20))
        out.append(np.asarray(image))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog='python3 -m my_gurdy_description.bench.gait_gif',
                                 description=__doc__.split('\n\n')[0])
    ap.add_argument('--policy', default=str(resource('config', 'policy', 'base.npz')),
                    help='the policy file (default: the committed base-model policy)')
    ap.add_argument('--speed', type=float, default=0.025, help='forward command, m/s (0.025)')
    ap.add_argument('--seconds', type=float, default=6.0, help='sim s of each film (6)')
    ap.add_argument('--fps', type=float, default=10.0, help='frames per sim s (10)')
    ap.add_argument('--out', default=None, help='the GIF (default build/artifacts/gaits.gif)')
    args = ap.parse_args(argv)
    if not (args.seconds > 0 and args.fps > 0):
        ap.error('--seconds and --fps must be > 0')
    out = args.out or artifacts_dir('gaits.gif')
    try:
        variant, left = learned_frames(args.policy, args.speed, args.seconds, args.fps)
        right = handwritten_frames(args.speed, args.seconds, args.fps)
        labels = ('learned policy (%s model)' % ('course' if variant == 'base' else variant),
                  'hand-written wave gait (yaw joints)')
        write_gif(side_by_side(left, right, labels), out, fps=args.fps)
    except (GurdyError, OSError) as exc:
        print('gait_gif: error: %s' % exc, file=sys.stderr)
        return 1
    print('gait_gif: %s (%d frames, forward at %g m/s for %g s sim)' % (
        out, max(len(left), len(right)), args.speed, args.seconds))
    return 0


if __name__ == '__main__':
    sys.exit(main())
