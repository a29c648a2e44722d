"""The COLLADA meshes: committed, fresh, readable by pycollada, trimesh, assimp (rviz) and pybullet,
closed, in metres with Z up, and overlaying their links' collision shapes."""
import ctypes
import ctypes.util
import filecmp
import subprocess
import sys
from pathlib import Path

import collada
import numpy as np
import pybullet
import pytest
import trimesh
from trimesh.transformations import euler_matrix, translation_matrix

from my_gurdy_description.description.urdf_model import load_urdf
from my_gurdy_description.tools import meshes

ROOT = Path(__file__).resolve().parents[2]
MESH_DIR = ROOT / "models" / "gurdy" / "meshes"
URDF = ROOT / "urdf" / "gurdy.urdf"
PACKAGE_URL = "package://my_gurdy_description/"
TOLERANCE = 0.003          # m per axis, between a mesh's bounding box and its collision shape's
ROBOT = meshes.load_robot()
PARTS = sorted(meshes.BUILDERS)
# pycollada's scene graph still builds numpy.matrix transforms
pytestmark = pytest.mark.filterwarnings("ignore:the matrix subclass:PendingDeprecationWarning")
COLLISION = {"head": ROBOT.head, "upperleg": ROBOT.upperleg, "lowerleg": ROBOT.lowerleg}


def mesh_path(part):
    return MESH_DIR / ROBOT.files[part]


def cylinder_bounds(cyl):
    """Axis-aligned bounds [[min], [max]] of a z-axis collision cylinder."""
    centre = np.array(cyl.origin)
    half = np.array([cyl.radius, cyl.radius, cyl.length / 2])
    return np.array([centre - half, centre + half])


def pieces(path):
    """{geometry name: trimesh of its positions and triangles, exactly as the file indexes them}."""
    dae = collada.Collada(str(path))
    out = {}
    for geometry in dae.geometries:
        (triangles,) = geometry.primitives
        out[geometry.name] = trimesh.Trimesh(triangles.vertex, triangles.vertex_index,
                                             process=False)
    return out


def test_files_are_committed_and_fresh(tmp_path):
    written = meshes.generate(tmp_path)
    assert sorted(p.name for p in written.values()) == sorted(ROBOT.files.values())
    for path in written.values():
        committed = MESH_DIR / path.name
        assert committed.is_file(), f"{committed} missing: run `make meshes`"
        assert filecmp.cmp(path, committed, shallow=False), \
            f"{committed} differs from the generator's output: run `make meshes`"


def test_generator_is_deterministic(tmp_path):
    first = meshes.generate(tmp_path / "a")
    second = meshes.generate(tmp_path / "b")
    for part in PARTS:
        assert first[part].read_bytes() == second[part].read_bytes()


@pytest.mark.parametrize("part", PARTS)
def test_collada_header_metres_z_up_and_materials(part):
    dae = collada.Collada(str(mesh_path(part)))
    assert dae.assetInfo.unitname == "meter" and dae.assetInfo.unitmeter == 1.0
    assert dae.assetInfo.upaxis == collada.asset.UP_AXIS.Z_UP
    triangles = list(dae.scene.objects("geometry"))
    assert triangles and all(len(list(g.primitives())) == 1 for g in triangles)
    # the body piece carries the part's visual.yaml colour, every piece is bound to a material
    body = next(g for g in triangles if g.original.name == part)
    (prim,) = body.primitives()
    assert len(prim) > 100
    assert prim.material.effect.diffuse == pytest.approx(tuple(ROBOT.colours[part]))
    assert all(p.material is not None for g in triangles for p in g.primitives())


@pytest.mark.parametrize("part", PARTS)
def test_every_piece_is_closed_with_positive_volume(part):
    for name, mesh in pieces(mesh_path(part)).items():
        mesh.merge_vertices()
        assert mesh.is_watertight, f"{part}/{name} has open edges"
        assert mesh.is_winding_consistent and mesh.volume > 0, f"{part}/{name} is inside out"


@pytest.mark.parametrize("part", PARTS)
def test_bounding_box_overlays_the_collision_shape(part):
    bounds = np.array(trimesh.load(str(mesh_path(part)), force="mesh").bounds)
    expected = cylinder_bounds(COLLISION[part])
    if part == "head":   # the leg mounts hang below the disc, down to the hips
        assert bounds[0][2] == pytest.approx(ROBOT.hip_z, abs=1e-4)
        bounds[0][2], expected[0][2] = 0.0, 0.0
    assert np.abs(bounds - expected).max() <= TOLERANCE, f"{part}: {bounds} vs {expected}"


def test_head_mounts_sit_at_the_hips():
    body = pieces(mesh_path("head"))["head"]
    below = body.vertices[body.vertices[:, 2] < -0.001]
    hips = np.array(ROBOT.hips_xy)
    nearest = np.linalg.norm(below[:, None, :2] - hips[None], axis=2)
    radius = meshes.DESIGN["head"]["mount_radius"]
    assert nearest.min(axis=1).max() <= radius + 1e-6      # nothing below the disc but mounts
    for hip in range(len(hips)):                             # and each hip has its mount
        at_hip = below[nearest.argmin(axis=1) == hip]
        assert at_hip[:, 2].min() == pytest.approx(ROBOT.hip_z, abs=1e-6)
        assert at_hip[:, :2].mean(axis=0) == pytest.approx(hips[hip], abs=1e-4)


def test_eyes_face_plus_x_on_top():
    eyes = pieces(mesh_path("head"))["eyes"]
    assert eyes.centroid[0] > 0.02 and abs(eyes.centroid[1]) < 1e-6
    assert eyes.bounds[1][2] <= cylinder_bounds(ROBOT.head)[1][2] + TOLERANCE


def test_knee_pins_of_both_segments_meet():
    upper = pieces(mesh_path("upperleg"))["pins"]
    lower = pieces(mesh_path("lowerleg"))["pin"]
    knee_z = cylinder_bounds(ROBOT.upperleg)[1][2]
    upper_knee = upper.vertices[np.abs(upper.vertices[:, 2] - knee_z) < 0.003]
    # lower leg frame: at (0, knee_dy, knee_z) in the upper leg frame, yawed by pi
    lower_in_upper = np.column_stack([-lower.vertices[:, 0], ROBOT.knee_dy - lower.vertices[:, 1],
                                      lower.vertices[:, 2] + knee_z])
    assert lower_in_upper[:, 1].min() <= upper_knee[:, 1].max()
    assert lower_in_upper[:, 1].max() > ROBOT.knee_dy


def test_urdf_mesh_visuals_overlay_their_collisions():
    model = load_urdf(str(URDF))
    checked = 0
    for link in model.links.values():
        for visual in link.visuals:
            if visual.geometry.kind != "mesh":
                continue
            assert visual.geometry.filename.startswith(PACKAGE_URL)
            path = ROOT / visual.geometry.filename[len(PACKAGE_URL):]
            mesh = trimesh.load(str(path), force="mesh")
            mesh.apply_transform(pose_matrix(visual.origin))
            (collision,) = link.collisions
            assert collision.geometry.kind == "cylinder"
            shape = trimesh.creation.cylinder(radius=collision.geometry.radius,
                                              height=collision.geometry.length, sections=72)
            shape.apply_transform(pose_matrix(collision.origin))
            low, high = mesh.bounds - shape.bounds
            low[2] = max(low[2], 0.0)   # the head's leg mounts may hang below
            assert max(np.abs(low).max(), np.abs(high).max()) <= TOLERANCE, link.name
            checked += 1
    assert checked == 7   # head, three upper and three lower legs


def pose_matrix(pose):
    return translation_matrix(pose.xyz) @ euler_matrix(*pose.rpy, axes="sxyz")


@pytest.mark.parametrize("part", PARTS)
def test_pybullet_loads_the_visual_shape(part):
    cid = pybullet.connect(pybullet.DIRECT)
    try:
        shape = pybullet.createVisualShape(pybullet.GEOM_MESH, fileName=str(mesh_path(part)),
                                           physicsClientId=cid)
        assert shape >= 0
        body = pybullet.createMultiBody(0, -1, shape, physicsClientId=cid)
        assert pybullet.getVisualShapeData(body, physicsClientId=cid)[0][4] == \
            str(mesh_path(part)).encode()
    finally:
        pybullet.disconnect(cid)


# ------------------------------------------------- assimp, the importer rviz's mesh loader uses

class _Vec3(ctypes.Structure):
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float), ("z", ctypes.c_float)]


class _Colour(ctypes.Structure):
    _fields_ = [(c, ctypes.c_float) for c in "rgba"]


class _Mesh(ctypes.Structure):     # the head of assimp 5's aiMesh, up to mMaterialIndex
    _fields_ = [("primitive_types", ctypes.c_uint), ("num_vertices", ctypes.c_uint),
                ("num_faces", ctypes.c_uint), ("vertices", ctypes.POINTER(_Vec3)),
                ("normals", ctypes.POINTER(_Vec3)), ("tangents", ctypes.c_void_p),
                ("bitangents", ctypes.c_void_p), ("colours", ctypes.c_void_p * 8),
                ("uvs", ctypes.c_void_p * 8), ("uv_components", ctypes.c_uint * 8),
                ("faces", ctypes.c_void_p), ("num_bones", ctypes.c_uint),
                ("bones", ctypes.c_void_p), ("material_index", ctypes.c_uint)]


class _Scene(ctypes.Structure):    # the head of aiScene
    _fields_ = [("flags", ctypes.c_uint), ("root", ctypes.c_void_p),
                ("num_meshes", ctypes.c_uint), ("meshes", ctypes.POINTER(ctypes.POINTER(_Mesh))),
                ("num_materials", ctypes.c_uint), ("materials", ctypes.POINTER(ctypes.c_void_p))]


# rviz's flags: SortByPType | GenNormals | Triangulate | GenUVCoords | FlipUVs
RVIZ_FLAGS = 0x8000 | 0x20 | 0x8 | 0x40000 | 0x800000
AI_PRIMITIVE_TRIANGLE = 0x4


def _assimp():
    name = ctypes.util.find_library("assimp") or "libassimp.so.5"
    try:
        lib = ctypes.CDLL(name)
    except OSError:
        pytest.skip("libassimp (rviz's mesh importer) is not installed")
    lib.aiImportFile.restype = ctypes.POINTER(_Scene)
    lib.aiImportFile.argtypes = [ctypes.c_char_p, ctypes.c_uint]
    lib.aiGetErrorString.restype = ctypes.c_char_p
    lib.aiReleaseImport.argtypes = [ctypes.POINTER(_Scene)]
    lib.aiGetMaterialColor.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint,
                                       ctypes.c_uint, ctypes.POINTER(_Colour)]
    return lib


@pytest.mark.parametrize("part", PARTS)
def test_assimp_reads_what_pycollada_reads(part):
    lib = _assimp()
    expected = pieces(mesh_path(part))
    scene_ptr = lib.aiImportFile(str(mesh_path(part)).encode(), RVIZ_FLAGS)
    assert scene_ptr, lib.aiGetErrorString().decode()
    try:
        scene = scene_ptr.contents
        assert scene.num_meshes == len(expected)
        low, high, faces, colours = [], [], 0, set()
        for i in range(scene.num_meshes):
            mesh = scene.meshes[i].contents
            assert mesh.primitive_types == AI_PRIMITIVE_TRIANGLE
            xyz = np.ctypeslib.as_array(ctypes.cast(mesh.vertices, ctypes.POINTER(ctypes.c_float)),
                                        shape=(mesh.num_vertices * 3,)).reshape(-1, 3)
            low.append(xyz.min(axis=0))
            high.append(xyz.max(axis=0))
            faces += mesh.num_faces
            colour = _Colour()
            assert lib.aiGetMaterialColor(scene.materials[mesh.material_index], b"$clr.diffuse",
                                          0, 0, ctypes.byref(colour)) == 0
            colours.add(tuple(round(getattr(colour, c), 3) for c in "rgba"))
    finally:
        lib.aiReleaseImport(scene_ptr)
    everything = trimesh.util.concatenate(list(expected.values()))
    assert faces == len(everything.faces)
    assert np.allclose([np.min(low, axis=0), np.max(high, axis=0)], everything.bounds, atol=1e-6)
    assert tuple(round(c, 3) for c in ROBOT.colours[part]) in colours


# ------------------------------------------------- command line

def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "my_gurdy_description.tools.meshes", *args],
                          capture_output=True, text=True, timeout=120)


def test_cli_writes_the_three_files(tmp_path):
    result = run_cli(str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == sorted(ROBOT.files.values())


@pytest.mark.parametrize("bad", ["file", "file/sub"])
def test_cli_bad_output_dir_is_one_line_and_exit_1(tmp_path, bad):
    (tmp_path / "file").write_text("not a directory")
    result = run_cli(str(tmp_path / bad))
    assert result.returncode == 1
    assert len(result.stderr.strip().splitlines()) == 1
    assert result.stderr.startswith("meshes: error:") and "directory" in result.stderr


def test_cli_bad_config_is_one_line_and_exit_1(tmp_path):
    result = run_cli(str(tmp_path / "out"), "--config", str(tmp_path / "nowhere"))
    assert result.returncode == 1
    assert len(result.stderr.strip().splitlines()) == 1
    assert "geometry.yaml" in result.stderr
