"""Does a mesh file give pybullet any geometry? (ROS-free)

pybullet loads an empty, junk or triangle-less mesh without an error (its stderr only says
"cannot extract mesh"): the link then has no collision shape and falls through the ground
forever. `triangles(path)` counts what pybullet would read, the way its readers read each
format (bullet3 examples/Importers):
  .stl  binary (80-byte header, uint32 count, 50 bytes per triangle) or ASCII (`facet` ...);
  .dae  the <triangles count="n"> of every <geometry><mesh> in <library_geometries>
        (LoadMeshFromCollada reads triangles only: <polylist> or <polygons> give nothing);
  .obj  the `f` lines (every face gives at least one triangle).
Other formats are left to pybullet (None). A GurdyError says why a file gives nothing.
"""
import os
import struct
import xml.etree.ElementTree as ET

from ..errors import GurdyError

_CACHE = {}        # (path, size, mtime) -> triangle count


def _stl(data):
    if len(data) >= 84:
        count = struct.unpack_from('<I', data, 80)[0]
        if len(data) == 84 + 50 * count:
            return count
    if data.lstrip()[:5].lower() == b'solid':
        return data.count(b'facet normal')
    raise GurdyError('not an STL file (neither binary STL of the size its count gives nor '
                     'ASCII "solid")')


def _local(tag):
    return tag.rsplit('}', 1)[-1] if isinstance(tag, str) else ''


def _dae(data):
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise GurdyError('not a COLLADA file: %s' % exc) from None
    if _local(root.tag) != 'COLLADA':
        raise GurdyError('not a COLLADA file: root element <%s>' % _local(root.tag))
    count = 0
    for library in (e for e in root if _local(e.tag) == 'library_geometries'):
        for geometry in (e for e in library if _local(e.tag) == 'geometry'):
            for mesh in (e for e in geometry if _local(e.tag) == 'mesh'):
                for part in (e for e in mesh if _local(e.tag) == 'triangles'):
                    try:
                        count += max(0, int(part.get('count', '0')))
                    except ValueError:
                        raise GurdyError('<triangles count=%r> is not a number'
                                         % part.get('count')) from None
    return count


def _obj(data):
    return sum(1 for line in data.splitlines() if line.lstrip().startswith(b'f '))


READERS = {'.stl': _stl, '.dae': _dae, '.obj': _obj}


def triangles(path):
    """Triangles pybullet would read from the mesh file at `path` (None: a format left to
    pybullet); GurdyError when the file cannot be read or is not of its format."""
    reader = READERS.get(os.path.splitext(path)[1].lower())
    if reader is None:
        return None
    try:
        st = os.stat(path)
        key = (path, st.st_size, st.st_mtime_ns)
        if key not in _CACHE:
            with open(path, 'rb') as f:
                _CACHE[key] = reader(f.read())
    except OSError as exc:
        raise GurdyError('cannot read it: %s' % exc.strerror) from None
    return _CACHE[key]


def check_mesh(path):
    """GurdyError (one line, the file named) unless the mesh gives at least one triangle."""
    try:
        count = triangles(path)
    except GurdyError as exc:
        raise GurdyError('mesh %s gives no geometry: %s' % (path, exc)) from None
    if count == 0:
        raise GurdyError('mesh %s gives no geometry: it has no triangles' % path)
