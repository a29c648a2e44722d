"""Pictures of a Recording, rendered headless: the run replayed into a pybullet DIRECT client.

`Replay(urdf_path)` loads the URDF (package:// meshes resolved as the simulator does, link colours
set from the URDF materials, since TinyRenderer ignores a .dae's own colours) on a checkered
ground; `pose(base_pos, base_quat, joints)` puts it in a recorded state; `render(target, ...)`
draws it with ER_TINY_RENDERER. `write_still` draws one pose larger that way.

The GIF's frames (`render_frames`) are drawn faster, in worker processes: TinyRenderer draws only
the robot (the 10 m textured ground took ~85 % of a frame), `GroundPainter` paints the same
checkered ground in numpy by casting every pixel's ray onto z = 0 with the same camera matrices,
shaded with the colours TinyRenderer gives it (sampled once), and the robot's shadow comes from a
small TinyRenderer view of the robot from the light (a shadow map). Measured in one run with
`python3 -m my_gurdy_description.bench.render`. Every pybullet call names its
physicsClientId.
"""
import math
import multiprocessing
import os
import tempfile

import numpy as np
import pybullet as p
from PIL import Image, ImageDraw

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sim import urdf_loader
from my_gurdy_description.sim_math import tilt_from_quaternion

BACKGROUND = (0.93, 0.95, 0.98)           # sky colour behind the ground
GROUND = ((222, 226, 232), (196, 203, 214))   # the two checker colours
CHECKER = 0.05                            # m, a checker square (Gurdy is ~0.15 m across)
FOLLOW_SMOOTHING = 0.4                    # s, time constant of the camera following the base


LIGHT = (0.4, 0.3, 1.0)                   # the light direction of every picture
LIGHTING = dict(lightDirection=list(LIGHT), lightAmbientCoeff=0.55, lightDiffuseCoeff=0.45,
                lightSpecularCoeff=0.05)
GROUND_HALF = 5.0                         # m, the ground square's half size
SHADOW_MAP = 96                           # px, the light's view of the robot
# What TinyRenderer shows of Replay._ground, measured on its pictures (GroundPainter matches it):
# squares of 0.2 m (the 0.05 m texture is sampled down), and a shadow that keeps 0.91 of the light
SHOWN_CHECKER = 0.2
SHADOW_SHADE = 0.91
SHADOW_SPAN = 0.5                         # m, the light's view covers this around the base


class Replay:
    """A pybullet DIRECT client holding the robot of `urdf_path` on a checkered ground (or on
    nothing with ground=False, for frames whose ground GroundPainter paints)."""

    def __init__(self, urdf_path, ground=True):
        try:
            with open(urdf_path, encoding='utf-8') as f:
                parsed = urdf_loader.prepare_for_pybullet(f.read())
        except OSError as exc:
            raise GurdyError('cannot read %s: %s' % (urdf_path, exc.strerror)) from None
        self.model = parsed.model
        self.cid = p.connect(p.DIRECT)
        if self.cid < 0:
            raise GurdyError('cannot connect to pybullet')
        try:
            with urdf_loader.written(parsed) as path:
                self.body = p.loadURDF(path, useFixedBase=False, physicsClientId=self.cid)
            if ground:
                self._ground()
        except p.error as exc:
            self.close()
            raise GurdyError('cannot load %s into pybullet: %s' % (urdf_path, exc)) from None
        self.joint_index, self.link_index = {}, {self.model.root_link: -1}
        for i in range(p.getNumJoints(self.body, physicsClientId=self.cid)):
            info = p.getJointInfo(self.body, i, physicsClientId=self.cid)
            self.joint_index[info[1].decode()] = i
            self.link_index[info[12].decode()] = i
        self._colour_links()
        dyn = p.getDynamicsInfo(self.body, -1, physicsClientId=self.cid)
        self._inertial = (dyn[3], dyn[4])          # base inertial frame in the link frame

    def _ground(self):
        cid = self.cid
        half = GROUND_HALF
        visual = p.createVisualShape(p.GEOM_BOX, halfExtents=[half, half, 0.001],
                                     visualFramePosition=[0, 0, -0.001], physicsClientId=cid)
        self.ground = p.createMultiBody(baseMass=0, baseVisualShapeIndex=visual, physicsClientId=cid)
        squares = int(round(2 * half / CHECKER))
        cells = (np.add.outer(np.arange(squares), np.arange(squares)) % 2).astype(bool)
        tex = np.where(cells[..., None], GROUND[1], GROUND[0]).astype(np.uint8)
        fd, path = tempfile.mkstemp(prefix='gurdy_ground_', suffix='.png')
        os.close(fd)
        try:
            Image.fromarray(tex).resize((squares * 4, squares * 4), Image.NEAREST).save(path)
            texture = p.loadTexture(path, physicsClientId=cid)
        finally:
            os.remove(path)
        p.changeVisualShape(self.ground, -1, textureUniqueId=texture, rgbaColor=[1, 1, 1, 1],
                            physicsClientId=cid)

    def _colour_links(self):
        for link in self.model.links.values():
            index = self.link_index.get(link.name)
            for visual in link.visuals[:1]:
                rgba = self.model.materials.get(visual.material) if visual.material else None
                if rgba and index is not None:
                    p.changeVisualShape(self.body, index, rgbaColor=list(rgba), physicsClientId=self.cid)

    def pose(self, base_pos, base_quat, joints):
        """Put the robot's root link frame at (base_pos, base_quat) and the joints at {name: rad}."""
        pos, orn = p.multiplyTransforms(base_pos, base_quat, *self._inertial, physicsClientId=self.cid)
        p.resetBasePositionAndOrientation(self.body, pos, orn, physicsClientId=self.cid)
        for name, value in joints.items():
            if name in self.joint_index and math.isfinite(value):
                p.resetJointState(self.body, self.joint_index[name], value, physicsClientId=self.cid)

    def camera(self, target, size=(320, 240), distance=0.38, yaw=35.0, pitch=-25.0, fov=50.0):
        """(view, projection) matrices (pybullet's 16-float column-major lists)."""
        view = p.computeViewMatrixFromYawPitchRoll(list(target), distance, yaw, pitch, 0, 2,
                                                   physicsClientId=self.cid)
        proj = p.computeProjectionMatrixFOV(fov, size[0] / size[1], 0.01, 20.0,
                                            physicsClientId=self.cid)
        return view, proj

    def draw(self, size, view, proj, shadow=1, mask=False):
        """RGBA (H, W, 4) uint8 of TinyRenderer's picture (alpha 0 where nothing was drawn on
        the ground scene); with mask=True, (RGB, drawn): drawn is where a body was drawn (the
        segmentation mask)."""
        width, height = size
        _, _, rgba, _, seg = p.getCameraImage(
            width, height, viewMatrix=view, projectionMatrix=proj, renderer=p.ER_TINY_RENDERER,
            shadow=shadow, flags=0 if mask else p.ER_NO_SEGMENTATION_MASK,
            physicsClientId=self.cid, **LIGHTING)
        rgba = np.asarray(rgba, np.uint8).reshape(height, width, 4)
        if mask:
            return rgba[:, :, :3], np.asarray(seg).reshape(height, width) >= 0
        return rgba

    def draw_robot(self, size, view, proj):
        """(RGB (H, W, 3), drawn (H, W) bool) of the robot alone as draw(..., mask=True) gives it,
        with TinyRenderer drawing only the rectangle the robot's bounding box covers (an
        off-centre projection of that rectangle: the same pixel centres, a fraction of the
        pixels to clear and copy)."""
        width, height = size
        box = self.screen_box(size, view, proj)
        if box is None:                        # behind the camera or off screen
            return np.zeros((height, width, 3), np.uint8), np.zeros((height, width), bool)
        x0, y0, x1, y1 = box
        if (x1 - x0) * (y1 - y0) >= width * height:
            return self.draw(size, view, proj, shadow=0, mask=True)
        rgb, drawn = self.draw((x1 - x0, y1 - y0), view, crop_projection(proj, size, box),
                               shadow=0, mask=True)
        full_rgb = np.zeros((height, width, 3), np.uint8)
        full_drawn = np.zeros((height, width), bool)
        full_rgb[y0:y1, x0:x1] = rgb
        full_drawn[y0:y1, x0:x1] = drawn
        return full_rgb, full_drawn

    def screen_box(self, size, view, proj, pad=2):
        """(x0, y0, x1, y1) pixels of the image `size` that the robot's axis-aligned bounding
        box covers (padded, clipped), the whole image if a corner is behind the camera, or None
        when it is all off screen."""
        cid, body = self.cid, self.body
        boxes = [p.getAABB(body, link, physicsClientId=cid)
                 for link in range(-1, p.getNumJoints(body, physicsClientId=cid))]
        lo = np.min([b[0] for b in boxes], axis=0)
        hi = np.max([b[1] for b in boxes], axis=0)
        corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        clip = corners @ (_matrix(proj) @ _matrix(view)).T
        width, height = size
        if np.any(clip[:, 3] <= 1e-6):
            return 0, 0, width, height
        u, v = clip[:, 0] / clip[:, 3], clip[:, 1] / clip[:, 3]
        x0 = max(0, int(math.floor((u.min() + 1) / 2 * width)) - pad)
        x1 = min(width, int(math.ceil((u.max() + 1) / 2 * width)) + pad)
        y0 = max(0, int(math.floor((1 - v.max()) / 2 * height)) - pad)
        y1 = min(height, int(math.ceil((1 - v.min()) / 2 * height)) + pad)
        if x1 <= x0 or y1 <= y0:
            return None
        return x0, y0, x1, y1

    def render(self, target, size=(320, 240), **camera):
        """RGB image (H, W, 3) uint8 of the scene seen looking at `target` (x, y, z)."""
        rgba = self.draw(size, *self.camera(target, size, **camera))
        return _sky(rgba[:, :, :3], rgba[:, :, 3])

    def shadow_map(self, centre):
        """(view-projection matrix 4x4, mask (S, S) bool) of the robot seen from the light,
        looking at `centre` (x, y, z)."""
        light = np.asarray(LIGHT) / np.linalg.norm(LIGHT)
        eye = np.asarray(centre, float) + 3.0 * light
        view = p.computeViewMatrix(eye.tolist(), list(centre), [0, 0, 1]
                                   if abs(light[2]) < 0.99 else [0, 1, 0], physicsClientId=self.cid)
        fov = math.degrees(2 * math.atan(SHADOW_SPAN / 2 / 3.0))
        proj = p.computeProjectionMatrixFOV(fov, 1.0, 2.0, 4.0, physicsClientId=self.cid)
        _, drawn = self.draw((SHADOW_MAP, SHADOW_MAP), view, proj, shadow=0, mask=True)
        return _matrix(proj) @ _matrix(view), drawn

    def close(self):
        if self.cid >= 0:
            p.disconnect(physicsClientId=self.cid)
            self.cid = -1


def _matrix(values):
    """pybullet's column-major 16 floats as a 4x4 array."""
    return np.asarray(values, float).reshape(4, 4).T


def crop_projection(proj, size, box):
    """The projection (pybullet's 16 floats) that maps the pixel rectangle `box` (x0, y0, x1,
    y1) of an image `size` seen through `proj` onto a whole image of the rectangle's size:
    NDC x' = (x - centre) * scale in clip coordinates, the depth rows unchanged."""
    width, height = size
    x0, y0, x1, y1 = box
    u0, u1 = 2.0 * x0 / width - 1, 2.0 * x1 / width - 1
    v0, v1 = 1 - 2.0 * y1 / height, 1 - 2.0 * y0 / height
    m = _matrix(proj).copy()
    m[0] = (m[0] - (u0 + u1) / 2 * m[3]) * (2.0 / (u1 - u0))
    m[1] = (m[1] - (v0 + v1) / 2 * m[3]) * (2.0 / (v1 - v0))
    return m.T.reshape(-1).tolist()


class GroundPainter:
    """The checkered ground of Replay._ground painted in numpy for a camera: every pixel's ray
    cast onto z = 0, coloured like TinyRenderer's ground (its two shades sampled once from a
    TinyRenderer picture), the robot's shadow from Replay.shadow_map."""

    def __init__(self, urdf_path):
        probe = Replay(urdf_path)
        try:
            p.resetBasePositionAndOrientation(probe.body, [0, 0, -50], [0, 0, 0, 1],
                                              physicsClientId=probe.cid)
            size = (160, 120)
            view, proj = probe.camera((0.0, 0.0, 0.05), size)
            rgb = probe.draw(size, view, proj, shadow=0)[:, :, :3]
        finally:
            probe.close()
        hit, x, y = self._cast(size, view, proj)
        cells = self._cells(x, y)
        even = np.median(rgb[hit & ~cells], axis=0)
        odd = np.median(rgb[hit & cells], axis=0)
        shade = SHADOW_SHADE
        sky = np.asarray(BACKGROUND) * 255
        # colour codes: 0 sky, 1 even square, 2 odd square, +2 in the robot's shadow
        self.palette = np.clip(np.round([sky, even, odd, even * shade, odd * shade]),
                               0, 255).astype(np.uint8)

    @staticmethod
    def _cells(x, y):
        """Odd squares (the parity of the two square indices, in integers: a float modulo cost
        as much as the rest of the frame's ground)."""
        return ((np.floor(x / SHOWN_CHECKER).astype(np.int32) +
                 np.floor(y / SHOWN_CHECKER).astype(np.int32)) & 1).astype(bool)

    @staticmethod
    def _cast(size, view, proj):
        """(hit, x, y) per pixel: where its ray meets z = 0 inside the ground square. The point
        of NDC (u, v, zn) is inv @ (u, v, zn, 1); z = 0 there for zn = -base_z / inv[2, 2]."""
        width, height = size
        inv = np.linalg.inv(_matrix(proj) @ _matrix(view)).astype(np.float32)
        u = ((np.arange(width, dtype=np.float32) + 0.5) / width * 2 - 1)[None, :]
        v = (1 - (np.arange(height, dtype=np.float32) + 0.5) / height * 2)[:, None]
        base = [inv[k, 0] * u + inv[k, 1] * v + inv[k, 3] for k in range(4)]
        with np.errstate(divide='ignore', invalid='ignore'):
            zn = -base[2] / inv[2, 2]
            w = base[3] + inv[3, 2] * zn
            x = (base[0] + inv[0, 2] * zn) / w
            y = (base[1] + inv[1, 2] * zn) / w
        hit = (zn >= -1) & (zn <= 1) & (w > 0) & (np.abs(x) < GROUND_HALF) & (np.abs(y) < GROUND_HALF)
        return hit, np.where(hit, x, 0.0), np.where(hit, y, 0.0)

    def paint(self, size, view, proj, shadow=None):
        """RGB (H, W, 3) uint8: the ground (and the sky beyond it) for this camera."""
        hit, x, y = self._cast(size, view, proj)
        code = self._cells(x, y).astype(np.uint8)
        code += 1
        code *= hit
        if shadow is not None:
            matrix, mask = shadow
            m = matrix.astype(np.float32)
            n_rows, n_cols = mask.shape
            with np.errstate(divide='ignore', invalid='ignore'):
                inv_w = 1 / (m[3, 0] * x + m[3, 1] * y + m[3, 3])
                col = ((m[0, 0] * x + m[0, 1] * y + m[0, 3]) * inv_w + 1) * (n_cols / 2)
                row = (1 - (m[1, 0] * x + m[1, 1] * y + m[1, 3]) * inv_w) * (n_rows / 2)
                # NaN and inf compare false: such pixels are outside the light's view
                inside = hit & (col >= 0) & (col < n_cols) & (row >= 0) & (row < n_rows)
            where = np.nonzero(inside)
            code[where] += 2 * mask[row[where].astype(np.intp),
                                     col[where].astype(np.intp)].astype(np.uint8)
        return self.palette[code]


def _sky(rgb, alpha):
    """Pixels nothing was drawn on (TinyRenderer leaves its clear colour) get the sky colour."""
    out = rgb.copy()
    out[alpha == 0] = (np.asarray(BACKGROUND) * 255).astype(np.uint8)
    return out


# ----------------------------------------------------------------------------------- sampling
def interpolate(t_samples, values, t):
    """values (N, k) linearly interpolated at times t (M,) -> (M, k); held beyond the ends."""
    values = np.asarray(values, float)
    return np.stack([np.interp(t, t_samples, values[:, j]) for j in range(values.shape[1])], axis=1)


def interpolate_quats(t_samples, quats, t):
    """Quaternions (N, 4) at times t: nearest-neighbour blend, normalised (samples are dense)."""
    q = np.asarray(quats, float).copy()
    for i in range(1, len(q)):                 # keep consecutive samples in the same hemisphere
        if np.dot(q[i], q[i - 1]) < 0:
            q[i] = -q[i]
    out = interpolate(t_samples, q, t)
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def follow(t, points, tau=FOLLOW_SMOOTHING):
    """A camera target that follows `points` (M, k) at times t smoothly (first-order lag)."""
    points = np.asarray(points, float)
    out = np.empty_like(points)
    out[0] = points[0]
    for i in range(1, len(t)):
        a = 1.0 - math.exp(-(t[i] - t[i - 1]) / tau)
        out[i] = out[i - 1] + a * (points[i] - out[i - 1])
    return out


def frame_times(start, end, fps, speed):
    """Sim times of the frames: `fps` frames per second of GIF, `speed` sim s per GIF s."""
    if not (fps > 0 and speed > 0):
        raise GurdyError('fps and speed must be > 0')
    if end <= start:
        raise GurdyError('nothing recorded to render (sim %.3f .. %.3f s)' % (start, end))
    return np.arange(start, end, speed / fps)


def states_at(recording, times):
    """(base_pos (M, 3), base_quat (M, 4), [{joint: rad}] * M) of a Recording at sim times."""
    bt, bpos, bquat = recording.base_arrays()
    jt, jq = recording.joints_array()
    if len(bt) < 2 or len(jt) < 2:
        raise GurdyError('the recording has too few samples to replay (%d poses, %d joint states)'
                         % (len(bt), len(jt)))
    pos, quat = interpolate(bt, bpos, times), interpolate_quats(bt, bquat, times)
    q = interpolate(jt, np.nan_to_num(jq), times)
    joints = [dict(zip(recording.joint_names, row)) for row in q]
    return pos, quat, joints


# ----------------------------------------------------------------------------------- pictures
def _font_metrics():
    """(ascent, descent) of the font ImageDraw writes with by default."""
    if '_metrics' not in _FONT:
        _FONT['_metrics'] = ImageDraw.Draw(Image.new('RGB', (1, 1))).getfont().getmetrics()
    return _FONT['_metrics']


_FONT = {}


def _label(image, lines):
    """The lines written top left on a light band (composited on the rows the band and the text
    cover only: the rest of the frame is left as it is)."""
    height, width = image.shape[:2]
    ascent, descent = _font_metrics()
    rows = min(height, max(5 + 12 * len(lines), 3 + 12 * (len(lines) - 1) + ascent + descent + 1))
    img = Image.fromarray(image[:rows]).convert('RGBA')
    band = Image.new('RGBA', (width, rows), (0, 0, 0, 0))
    draw = ImageDraw.Draw(band)
    draw.rectangle((0, 0, width, 4 + 12 * len(lines)), fill=(255, 255, 255, 170))
    for i, text in enumerate(lines):
        draw.text((5, 3 + 12 * i), text, fill=(25, 28, 34, 255))
    out = image.copy()
    out[:rows] = np.asarray(Image.alpha_composite(img, band).convert('RGB'))
    return out


def _caption(recording, t, t0, speed, quat):
    move = recording.move_at(t)
    if recording.session and t > recording.session[1]:
        what = 'done'
    else:
        what = move.name if move else 'settling'
    tilt = math.degrees(tilt_from_quaternion(quat))
    return ['t = %5.2f s (sim)   x%g speed' % (t - t0, speed), '%s   tilt %2.0f deg' % (what, tilt)]


def _frame_plan(recording, fps, speed, lead, tail):
    start, end = recording.session or (recording.base_t[0], recording.base_t[-1])
    t_last = min(end + tail, recording.base_t[-1], recording.joint_t[-1])
    times = frame_times(max(start - lead, recording.base_t[0], recording.joint_t[0]), t_last, fps, speed)
    pos, quat, joints = states_at(recording, times)
    target = follow(times, pos)                # x, y and (half) the height, smoothed
    return start, times, pos, quat, joints, target


_WORK = {}                                     # a worker process's job (set before the fork)


def _draw_frames(indices):
    """Frames `indices` of the job in _WORK, in this process (its own pybullet client)."""
    job = _WORK['job']
    recording, urdf_path, size, speed = job['recording'], job['urdf'], job['size'], job['speed']
    start, times, pos, quat, joints, target = job['plan']
    painter = job['painter']
    replay = Replay(urdf_path, ground=False)
    try:
        frames = []
        for i in indices:
            replay.pose(pos[i], quat[i], joints[i])
            view, proj = replay.camera((target[i, 0], target[i, 1], 0.02 + 0.4 * target[i, 2]),
                                       size)
            if job['crop']:
                robot, drawn = replay.draw_robot(size, view, proj)
            else:
                robot, drawn = replay.draw(size, view, proj, shadow=0, mask=True)
            image = painter.paint(size, view, proj, replay.shadow_map(pos[i]))
            image[drawn] = robot[drawn]
            frames.append(_label(image, _caption(recording, times[i], start, speed, quat[i])))
        return frames
    finally:
        replay.close()


def render_frames(recording, urdf_path, fps=20.0, speed=0.5, size=(320, 240), lead=0.3, tail=0.5,
                  workers=None, crop=True):
    """The run (its session, from `lead` s before to `tail` s after) as a list of RGB frames,
    drawn by `workers` processes (default: one per core, at most 4); TinyRenderer draws only
    the rectangle around the robot unless crop=False (Replay.draw_robot)."""
    plan = _frame_plan(recording, fps, speed, lead, tail)
    n = len(plan[1])
    workers = max(1, min(n, workers or min(4, os.cpu_count() or 1)))
    _WORK['job'] = {'recording': recording, 'urdf': urdf_path, 'size': tuple(size),
                    'speed': speed, 'plan': plan, 'painter': GroundPainter(urdf_path),
                    'crop': crop}
    try:
        chunks = [list(range(k, n, workers)) for k in range(workers)]
        if workers == 1:
            parts = [_draw_frames(chunks[0])]
        else:
            with multiprocessing.get_context('fork').Pool(workers) as pool:
                parts = pool.map(_draw_frames, chunks)
    finally:
        _WORK.clear()
    frames = [None] * n
    for chunk, part in zip(chunks, parts):
        for i, frame in zip(chunk, part):
            frames[i] = frame
    return frames


def write_gif(frames, path, fps=20.0):
    """An endlessly looping GIF of RGB frames; one shared palette keeps the colours steady."""
    images = [Image.fromarray(f) for f in frames]
    palette = images[len(images) // 2].quantize(colors=255, method=Image.Quantize.MEDIANCUT)
    quantized = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    quantized[0].save(path, save_all=True, append_images=quantized[1:], loop=0,
                      duration=int(round(1000.0 / fps)), optimize=False, disposal=1)
    return path


def write_still(recording, urdf_path, path, t=None, size=(640, 480)):
    """A PNG of the robot at sim time t (default: the end of the init sequence, standing)."""
    if t is None:
        init = [m for m in recording.moves if m.name.startswith('init')]
        t = init[-1].start + init[-1].duration if init else recording.joint_t[-1]
    pos, quat, joints = states_at(recording, np.array([t]))
    replay = Replay(urdf_path)
    try:
        replay.pose(pos[0], quat[0], joints[0])
        image = replay.render((pos[0, 0], pos[0, 1], pos[0, 2] * 0.6), size=size, distance=0.32,
                              yaw=30.0, pitch=-22.0, fov=45.0)
    finally:
        replay.close()
    Image.fromarray(image).save(path)
    return path
