"""Generate Gurdy's meshes: gurdy_head_v2.dae, gurdy_higherleg_v2.dae, gurdy_lowerleg_v2.dae.

Usage: python3 -m my_gurdy_description.tools.meshes OUTDIR [--config DIR]

trimesh builds each part as a few closed solids (surfaces of revolution, pins, bolt heads, eyes);
pycollada writes them as COLLADA 1.4.1 with unit metre and Z up, one <geometry> with its own
material per piece. The robot's numbers come from config/gurdy (geometry.yaml: the collision shapes,
joints.yaml: hip and knee placement, visual.yaml: file names and colours); only the decorative
detail is set here, in DESIGN.

Every mesh is authored in its link frame: with the URDF's identity visual origin it overlays the
link's collision cylinder (bounding box within PIN_REACH of it), the head's leg mounts sit at the
hips, and the knee pins of the two leg segments meet at the knee joint. The head faces +x
(REP 103), where its eyes are. Output is byte-for-byte deterministic: fixed asset dates and
coordinates rounded to a micrometre.
"""

import argparse
import datetime
import math
import sys
from collections import namedtuple
from pathlib import Path

import collada
import numpy as np
import trimesh
import yaml

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import resource

DEFAULT_CONFIG_DIR = Path(resource("config", "gurdy"))

#: Fixed COLLADA <created>/<modified> date, so that regenerating gives the same bytes.
ASSET_DATE = datetime.datetime(2024, 1, 1, 0, 0, 0)
AUTHORING_TOOL = "my_gurdy_description.tools.meshes (trimesh + pycollada)"
#: Decimals kept for positions (metres: 1 um) and normals.
POSITION_DECIMALS = 6
NORMAL_DECIMALS = 4
#: Faces meeting at a sharper angle than this (degrees) are shaded with a crease.
CREASE_DEG = 35.0
#: How far (m) detail may stick out of a collision shape: the tests allow 3 mm per axis.
PIN_REACH = 0.0029

#: Decorative detail of the meshes, in metres (everything the robot's config does not say).
DESIGN = {
    "head": {
        "sections": 72,
        "chamfer": 0.003,          # bottom and top outer edges
        "groove_z": 0.0155,        # centre of the ring groove round the side
        "groove_width": 0.003,
        "groove_depth": 0.0012,
        "dome_height": 0.0045,     # raised cap above the rim
        "dome_radius": 0.040,      # where the cap meets the rim
        "dome_step": 0.0012,       # the cap's edge stands this much proud of the rim
        "dome_samples": 12,
        "mount_radius": 0.0055,    # leg mounts under the head, down to the hip z
        "mount_chamfer": 0.001,
        "mount_sections": 32,
        "bolt_radius": 0.0018,     # hexagonal bolt heads on the rim
        "bolt_height": 0.0012,     # above the rim
        "bolt_sink": 0.0002,       # below the rim, so that the bolt sits in it
        "bolt_count": 6,
        "eye_radius": 0.0045,      # two eyes on the cap, facing +x
        "eye_ring_radius": 0.029,
        "eye_half_angle_deg": 16.0,
        "eye_sink": 0.0018,        # how deep the eye centre sits below the cap
    },
    "upperleg": {
        "sections": 32,
        "tip_radius": 0.0018,      # the segment tapers from the collision radius to this
        "hip_pin_radius": 0.0028,
        "knee_pin_radius": 0.0022,
        "collar_z": 0.006,         # a collar just below the hip
        "collar_height": 0.003,
        "collar_extra": 0.0006,
    },
    "lowerleg": {
        "sections": 32,
        "mid_z": 0.035,            # radius profile: collision radius -> mid -> point-ish tip
        "mid_radius": 0.0012,
        "tip_radius": 0.0003,
        "knee_pin_radius": 0.0018,
    },
    "pin_sections": 24,
    "eye_subdivisions": 2,
    "colours": {                   # rgba of the detail pieces (part bodies use visual.yaml)
        "eye": [0.05, 0.05, 0.05, 1.0],
        "metal": [0.75, 0.75, 0.78, 1.0],
    },
}

#: One coloured closed solid (or a few) of a part, written as one <geometry> with its material.
Piece = namedtuple("Piece", "name mesh rgba")
#: A collision cylinder of a link: radius, length, centre (x, y, z) in the link frame.
Cylinder = namedtuple("Cylinder", "radius length origin")
#: What the generator needs from the robot's config.
Robot = namedtuple("Robot", "head upperleg lowerleg hips_xy hip_z knee_dy files colours")


class _ConfigLoader(yaml.SafeLoader):
    """SafeLoader that keeps the config's `!radians` expressions as text (the meshes need none)."""


_ConfigLoader.add_constructor("!radians", lambda loader, node: loader.construct_scalar(node))


def _read_yaml(path):
    """Return the mapping in a YAML file, or raise GurdyError."""
    try:
        with open(path, encoding="utf-8") as stream:
            data = yaml.load(stream, Loader=_ConfigLoader)
    except (OSError, yaml.YAMLError) as exc:
        raise GurdyError(f"cannot read {path}: {exc}".splitlines()[0]) from exc
    if not isinstance(data, dict):
        raise GurdyError(f"{path} is not a YAML mapping")
    return data


def load_robot(config_dir=DEFAULT_CONFIG_DIR):
    """Read the numbers the meshes follow from config_dir (geometry, joints, visual YAML)."""
    config_dir = Path(config_dir)
    geometry = _read_yaml(config_dir / "geometry.yaml")
    joints = _read_yaml(config_dir / "joints.yaml")
    visual = _read_yaml(config_dir / "visual.yaml")
    try:
        cylinders = {}
        for part in ("head_link", "upperleg", "lowerleg"):
            shape = geometry[part]
            origin = tuple(float(v) for v in shape["origin"])
            if shape["shape"] != "cylinder" or origin[:2] != (0.0, 0.0):
                raise GurdyError(f"geometry.yaml: the meshes need {part} to be a cylinder on the"
                                 " link's z axis")
            cylinders[part] = Cylinder(float(shape["radius"]), float(shape["length"]), origin)
        hips = [joints["hip"][leg]["xyz"] for leg in sorted(joints["hip"])]
        return Robot(
            head=cylinders["head_link"], upperleg=cylinders["upperleg"],
            lowerleg=cylinders["lowerleg"],
            hips_xy=[(float(x), float(y)) for x, y, _ in hips],
            hip_z=float(hips[0][2]),
            knee_dy=float(joints["knee"]["xyz"][1]),
            files={part: str(visual["mesh"][key]) for part, key in
                   (("head", "head_link"), ("upperleg", "upperleg"), ("lowerleg", "lowerleg"))},
            colours={part: [float(c) for c in visual["material"][key]["rgba"]] for part, key in
                     (("head", "head_link"), ("upperleg", "upperleg"), ("lowerleg", "lowerleg"))},
        )
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise GurdyError(f"{config_dir}: missing or malformed mesh setting ({exc!r})") from exc


# ---------------------------------------------------------------- geometry helpers

def _revolved(profile, sections):
    """Closed solid of revolution about +Z of a (radius, z) profile running from axis to axis.

    Built in millimetres and scaled to metres: trimesh drops faces under its absolute area
    tolerance, which the thin leg tips would fall below in metres.
    """
    mesh = trimesh.creation.revolve(np.asarray(profile, dtype=float) * 1000.0, sections=sections)
    mesh.apply_scale(0.001)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def _pin_along_y(radius, y_from, y_to, z):
    """Cylindrical pin along the y axis (the legs' joint axis) at height z."""
    return trimesh.creation.cylinder(radius=radius, segment=[[0, y_from, z], [0, y_to, z]],
                                     sections=DESIGN["pin_sections"])


def _moved(mesh, offset):
    """The mesh translated by offset (x, y, z)."""
    mesh = mesh.copy()
    mesh.apply_translation(offset)
    return mesh


def _dome_profile(base_z, top_z, radius, samples):
    """(r, z) points of a spherical cap from (radius, base_z) up to the axis at top_z."""
    height = top_z - base_z
    sphere_r = (radius ** 2 + height ** 2) / (2 * height)
    centre_z = top_z - sphere_r
    rs = radius * np.cos(np.linspace(0.0, math.pi / 2, samples)) ** 0.5
    rs[-1] = 0.0
    return [(r, centre_z + math.sqrt(sphere_r ** 2 - r ** 2)) for r in rs], (sphere_r, centre_z)


# ---------------------------------------------------------------- the parts

def _head_levels(robot):
    """Heights of the head: bottom, top, rim (where the raised cap starts) and the cap's sphere."""
    d, cyl = DESIGN["head"], robot.head
    z0 = cyl.origin[2] - cyl.length / 2
    z_top = z0 + cyl.length
    z_rim = z_top - d["dome_height"]
    dome, sphere = _dome_profile(z_rim + d["dome_step"], z_top, d["dome_radius"], d["dome_samples"])
    return z0, z_rim, dome, sphere


def _head_body(robot):
    """The disc (bottom chamfer, side groove, top chamfer, rim, raised cap) and the leg mounts."""
    d = DESIGN["head"]
    z0, z_rim, dome, _ = _head_levels(robot)
    r, c, dr, ds = robot.head.radius, d["chamfer"], d["dome_radius"], d["dome_step"]
    gz, gw, gd = z0 + d["groove_z"], d["groove_width"], d["groove_depth"]
    profile = [(0.0, z0), (r - c, z0), (r, z0 + c), (r, gz - gw / 2), (r - gd, gz - gw / 3),
               (r - gd, gz + gw / 3), (r, gz + gw / 2), (r, z_rim - c), (r - c, z_rim),
               (dr + ds, z_rim), (dr, z_rim + ds)]
    disc = _revolved(profile + dome[1:], d["sections"])
    mr, mc, hz = d["mount_radius"], d["mount_chamfer"], robot.hip_z
    mount = _revolved([(0.0, hz), (mr - mc, hz), (mr, hz + mc), (mr, z0 + mc), (0.0, z0 + mc)],
                      d["mount_sections"])
    return trimesh.util.concatenate([disc] + [_moved(mount, (x, y, 0.0)) for x, y in robot.hips_xy])


def _head_bolts(robot):
    """Hexagonal bolt heads on the rim, the first above the first hip, evenly spaced."""
    d = DESIGN["head"]
    _, z_rim, _, _ = _head_levels(robot)
    ring = (robot.head.radius - d["chamfer"] + d["dome_radius"] + d["dome_step"]) / 2
    first = math.atan2(robot.hips_xy[0][1], robot.hips_xy[0][0])
    bolts = []
    for k in range(d["bolt_count"]):
        a = first + 2 * math.pi * k / d["bolt_count"]
        x, y = ring * math.cos(a), ring * math.sin(a)
        bolts.append(trimesh.creation.cylinder(
            radius=d["bolt_radius"], sections=6,
            segment=[[x, y, z_rim - d["bolt_sink"]], [x, y, z_rim + d["bolt_height"]]]))
    return trimesh.util.concatenate(bolts)


def _head_eyes(robot):
    """Two eyes half sunk into the raised cap, either side of +x."""
    d = DESIGN["head"]
    _, _, _, (sphere_r, sphere_cz) = _head_levels(robot)
    ring = d["eye_ring_radius"]
    z = sphere_cz + math.sqrt(sphere_r ** 2 - ring ** 2) - d["eye_sink"]
    eyes = []
    for sign in (-1, 1):
        a = math.radians(sign * d["eye_half_angle_deg"])
        sphere = trimesh.creation.icosphere(subdivisions=DESIGN["eye_subdivisions"],
                                            radius=d["eye_radius"])
        eyes.append(_moved(sphere, (ring * math.cos(a), ring * math.sin(a), z)))
    return trimesh.util.concatenate(eyes)


def build_head(robot):
    """Head pieces: the body (disc and leg mounts), bolt heads and eyes."""
    colours = DESIGN["colours"]
    return [Piece("head", _head_body(robot), robot.colours["head"]),
            Piece("bolts", _head_bolts(robot), colours["metal"]),
            Piece("eyes", _head_eyes(robot), colours["eye"])]


def build_upperleg(robot):
    """Upper leg pieces: a tapered segment with a collar, and the hip and knee pins."""
    d = DESIGN["upperleg"]
    cyl = robot.upperleg
    z0 = cyl.origin[2] - cyl.length / 2
    z1 = z0 + cyl.length
    r, cz, ch, ce = cyl.radius, z0 + d["collar_z"], d["collar_height"], d["collar_extra"]
    taper = r + (d["tip_radius"] - r) * (cz - z0) / cyl.length
    segment = _revolved([(0.0, z0), (r, z0), (taper, cz - ch / 2), (taper + ce, cz - ch / 4),
                         (taper + ce, cz + ch / 4), (taper, cz + ch / 2), (d["tip_radius"], z1),
                         (0.0, z1)], d["sections"])
    # the hip pin is centred on the hip axis; the knee pin reaches out towards the knee (+y)
    pins = [_pin_along_y(d["hip_pin_radius"], -r - PIN_REACH, r + PIN_REACH, z0),
            _pin_along_y(d["knee_pin_radius"], -r, r + PIN_REACH, z1)]
    return [Piece("upperleg", segment, robot.colours["upperleg"]),
            Piece("pins", trimesh.util.concatenate(pins), DESIGN["colours"]["metal"])]


def build_lowerleg(robot):
    """Lower leg pieces: a segment tapering to a point-ish tip, and its knee pin."""
    d = DESIGN["lowerleg"]
    cyl = robot.lowerleg
    z0 = cyl.origin[2] - cyl.length / 2
    z1 = z0 + cyl.length
    r = cyl.radius
    segment = _revolved([(0.0, z0), (r, z0), (d["mid_radius"], z0 + d["mid_z"]),
                         (d["tip_radius"], z1), (0.0, z1)], d["sections"])
    # the knee frame is yawed by pi against the upper leg's, so the pin reaches along +y to meet it
    pin = _pin_along_y(d["knee_pin_radius"], -r, r + PIN_REACH, z0)
    return [Piece("lowerleg", segment, robot.colours["lowerleg"]),
            Piece("pin", pin, DESIGN["colours"]["metal"])]


BUILDERS = {"head": build_head, "upperleg": build_upperleg, "lowerleg": build_lowerleg}


# ---------------------------------------------------------------- COLLADA output

def _vertex_faces(faces, vertex_count):
    """(V, K) table of the faces around each vertex, padded with -1 (trimesh's needs scipy)."""
    vertex = faces.ravel()
    order = np.argsort(vertex, kind="stable")
    vertex, face = vertex[order], order // 3
    counts = np.bincount(vertex, minlength=vertex_count)
    slot = np.arange(len(vertex)) - (np.cumsum(counts) - counts)[vertex]
    table = np.full((vertex_count, max(1, counts.max())), -1)
    table[vertex, slot] = face
    return table


def corner_normals(mesh, crease_deg=CREASE_DEG):
    """Per-corner normals (F, 3, 3): smooth across edges flatter than crease_deg, else creased."""
    face_normals = mesh.face_normals
    around = _vertex_faces(mesh.faces, len(mesh.vertices))[mesh.faces]  # (F, 3, K)
    valid = around >= 0
    neighbours = face_normals[np.where(valid, around, 0)]     # (F, 3, K, 3)
    cosines = np.einsum("fckj,fj->fck", neighbours, face_normals)
    weights = (valid & (cosines >= math.cos(math.radians(crease_deg)))) \
        * mesh.area_faces[np.where(valid, around, 0)]
    normals = (neighbours * weights[..., None]).sum(axis=2)
    return normals / np.linalg.norm(normals, axis=-1, keepdims=True)


def _geometry(dae, piece):
    """A pycollada Geometry of one piece: rounded positions, shared creased normals."""
    mesh = piece.mesh
    positions = np.round(mesh.vertices, POSITION_DECIMALS) + 0.0
    normals, normal_index = np.unique(
        np.round(corner_normals(mesh).reshape(-1, 3), NORMAL_DECIMALS) + 0.0,
        axis=0, return_inverse=True)
    sources = [collada.source.FloatSource(f"{piece.name}-{kind}", values.ravel(), ("X", "Y", "Z"))
               for kind, values in (("positions", positions), ("normals", normals))]
    geometry = collada.geometry.Geometry(dae, f"{piece.name}-mesh", piece.name, sources)
    inputs = collada.source.InputList()
    inputs.addInput(0, "VERTEX", f"#{piece.name}-positions")
    inputs.addInput(1, "NORMAL", f"#{piece.name}-normals")
    indices = np.column_stack([mesh.faces.reshape(-1), normal_index.reshape(-1)]).ravel()
    geometry.primitives.append(geometry.createTriangleSet(indices, inputs, f"{piece.name}-symbol"))
    return geometry


def to_collada(pieces, title):
    """A pycollada document (metre, Z up, fixed dates) with one geometry and material per piece."""
    dae = collada.Collada()
    dae.assetInfo = collada.asset.Asset(
        created=ASSET_DATE, modified=ASSET_DATE, title=title, unitname="meter", unitmeter=1.0,
        upaxis=collada.asset.UP_AXIS.Z_UP,
        contributors=[collada.asset.Contributor(authoring_tool=AUTHORING_TOOL)])
    nodes = []
    for piece in pieces:
        rgba = tuple(float(c) for c in piece.rgba)
        effect = collada.material.Effect(
            f"{piece.name}-effect", [], "phong", diffuse=rgba, ambient=rgba,
            specular=(0.3, 0.3, 0.3, 1.0), shininess=20.0, transparent=None, transparency=None)
        material = collada.material.Material(f"{piece.name}-material", piece.name, effect)
        geometry = _geometry(dae, piece)
        dae.effects.append(effect)
        dae.materials.append(material)
        dae.geometries.append(geometry)
        binding = collada.scene.MaterialNode(f"{piece.name}-symbol", material, inputs=[])
        nodes.append(collada.scene.Node(piece.name, children=[
            collada.scene.GeometryNode(geometry, [binding])]))
    scene = collada.scene.Scene("scene", nodes)
    dae.scenes.append(scene)
    dae.scene = scene
    return dae


def generate(outdir, config_dir=DEFAULT_CONFIG_DIR):
    """Write the three meshes into outdir (made if missing); return {part: path}."""
    outdir = Path(outdir)
    if outdir.exists() and not outdir.is_dir():
        raise GurdyError(f"output directory {outdir} is not a directory")
    try:
        outdir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise GurdyError(f"cannot create output directory {outdir}: {exc.strerror}") from exc
    robot = load_robot(config_dir)
    written = {}
    for part, build in BUILDERS.items():
        path = outdir / robot.files[part]
        dae = to_collada(build(robot), f"Gurdy {part}")
        try:
            dae.write(str(path))
        except OSError as exc:
            raise GurdyError(f"cannot write {path}: {exc.strerror}") from exc
        written[part] = path
    return written


def main(argv=None):
    """Command line: generate the meshes into OUTDIR; errors give one line and exit status 1."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument("outdir", help="directory for the .dae files (models/gurdy/meshes)")
    parser.add_argument("--config", default=str(DEFAULT_CONFIG_DIR),
                        help="directory with geometry.yaml, joints.yaml, visual.yaml")
    args = parser.parse_args(argv)
    try:
        written = generate(args.outdir, args.config)
    except GurdyError as exc:
        print(f"meshes: error: {exc}", file=sys.stderr)
        return 1
    for path in written.values():
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
