"""What the web view serves, and nothing else: the page, its bundle, the package's meshes.

ROS-free. `Site.resolve(path)` maps a request path to a file or None (404): the fixed page
routes, or `/models/<rel>` for a mesh file (.dae, .stl) inside the package's models/ folder.
Anything that could lead elsewhere (`..`, `.` or empty segments, backslashes, NUL, encoded
slashes or dots decoded twice, symlinks out of models/) is refused before the filesystem is
asked, and the real path is checked again afterwards.
"""
import os
from urllib.parse import quote, unquote, urlsplit

from ..resources import resource

MESH_PREFIX = '/models/'
MESH_EXTENSIONS = ('.dae', '.stl')
CONTENT_TYPES = {
    '.html': 'text/html; charset=utf-8',
    '.js': 'text/javascript; charset=utf-8',
    '.css': 'text/css; charset=utf-8',
    '.dae': 'model/vnd.collada+xml',
    '.stl': 'model/stl',
}


def safe_relative(rel):
    """Is `rel` (already percent-decoded) a plain relative path: segments of ordinary names?"""
    if not rel or rel.startswith('/') or '\\' in rel or '\x00' in rel or '%' in rel:
        return False
    return all(seg not in ('', '.', '..') for seg in rel.split('/'))


class Site:
    """The files of the web view: page_dir (index.html), bundle_dir (view.js, view.css, made by
    `make setup` in web/dist), mesh_root (the package's models/)."""

    def __init__(self, page_dir, bundle_dir, mesh_root):
        self.pages = {
            '/': os.path.join(page_dir, 'index.html'),
            '/index.html': os.path.join(page_dir, 'index.html'),
            '/view.js': os.path.join(bundle_dir, 'view.js'),
            '/view.css': os.path.join(bundle_dir, 'view.css'),
        }
        self.mesh_root = os.path.realpath(mesh_root)

    @classmethod
    def of_package(cls):
        return cls(resource('web'), resource('web', 'dist'), resource('models'))

    def missing(self):
        """The page files that are not there (the bundle is made by `make setup`)."""
        return sorted({f for f in self.pages.values() if not os.path.isfile(f)})

    def resolve(self, request_path):
        """The file to serve for a request path (query and fragment ignored), or None."""
        try:
            path = urlsplit(request_path).path
        except ValueError:
            return None
        if path in self.pages:
            return self.pages[path]
        if not path.startswith(MESH_PREFIX):
            return None
        try:
            rel = unquote(path[len(MESH_PREFIX):], errors='strict')
        except UnicodeDecodeError:
            return None
        if not safe_relative(rel) or not rel.lower().endswith(MESH_EXTENSIONS):
            return None
        full = os.path.realpath(os.path.join(self.mesh_root, rel))
        if not full.startswith(self.mesh_root + os.sep) or not os.path.isfile(full):
            return None
        return full

    def mesh_url(self, filename):
        """The URL a mesh file (an absolute path or file:// URI) is served at, or None when the
        view does not serve it (outside models/, or not a .dae/.stl)."""
        if filename.startswith('file://'):
            filename = filename[len('file://'):]
        if not os.path.isabs(filename):
            return None
        full = os.path.realpath(filename)
        if not full.startswith(self.mesh_root + os.sep) or not full.lower().endswith(MESH_EXTENSIONS):
            return None
        rel = os.path.relpath(full, self.mesh_root).replace(os.sep, '/')
        return MESH_PREFIX + quote(rel)


def content_type(path):
    return CONTENT_TYPES.get(os.path.splitext(path)[1].lower(), 'application/octet-stream')


def host_allowed(host_header, bind_host, port):
    """Is a request's Host header one of this server's own loopback names (so a page of another
    site cannot reach it through a DNS name rebound to 127.0.0.1)? A server bound to a
    non-loopback address (asked for explicitly) accepts any host."""
    if not is_loopback(bind_host):
        return True
    if not host_header:
        return False
    names = {'127.0.0.1', 'localhost', '[::1]', bind_host if ':' not in bind_host else '[%s]' % bind_host}
    return host_header.lower() in {'%s:%d' % (n, port) for n in names}


def is_loopback(host):
    return host == 'localhost' or host.startswith('127.') or host == '::1'
