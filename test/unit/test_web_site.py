"""The web view serves the page, its bundle and the package's meshes, nothing else (site.py)."""
import os

import pytest

from my_gurdy_description.web.site import Site, content_type, host_allowed, safe_relative

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
MESHES = os.path.join(ROOT, 'models', 'gurdy', 'meshes')


@pytest.fixture
def site(tmp_path):
    """The package's models/ as mesh root, a page folder and a bundle folder of our own."""
    pages, bundle = tmp_path / 'web', tmp_path / 'dist'
    pages.mkdir()
    bundle.mkdir()
    (pages / 'index.html').write_text('<html></html>')
    (bundle / 'view.js').write_text('')
    (bundle / 'view.css').write_text('')
    (pages / 'secret.txt').write_text('not served')
    return Site(str(pages), str(bundle), os.path.join(ROOT, 'models'))


def test_the_page_routes(site, tmp_path):
    assert site.resolve('/') == str(tmp_path / 'web' / 'index.html')
    assert site.resolve('/index.html?x=1') == str(tmp_path / 'web' / 'index.html')
    assert site.resolve('/view.js') == str(tmp_path / 'dist' / 'view.js')
    assert site.resolve('/view.css') == str(tmp_path / 'dist' / 'view.css')
    assert site.missing() == []


def test_every_package_mesh_is_served(site):
    names = sorted(f for f in os.listdir(MESHES) if f.endswith('.dae'))
    assert len(names) == 3
    for name in names:
        assert site.resolve('/models/gurdy/meshes/' + name) == os.path.realpath(os.path.join(MESHES, name))


@pytest.mark.parametrize('path', [
    '/secret.txt', '/web/secret.txt', '/package.xml', '/etc/passwd', '//etc/passwd',
    '/models/../package.xml', '/models/gurdy/../../package.xml', '/models/%2e%2e/package.xml',
    '/models/%2E%2E/%2E%2E/package.xml', '/models/%252e%252e/package.xml',
    '/models/gurdy%2f..%2f..%2fpackage.xml', '/models/..%5c..%5cpackage.xml',
    '/models//etc/passwd', '/models/%2fetc/passwd', '/models/./gurdy/meshes/gurdy_head_v2.dae',
    '/models/gurdy//meshes/gurdy_head_v2.dae', '/models/gurdy/meshes/gurdy_head_v2.dae%00.txt',
    '/models/gurdy/meshes/', '/models/gurdy/meshes', '/models/', '/models/%ff.dae',
    '/models/gurdy/meshes/missing.dae', '/view.js/../../package.xml', '/../package.xml',
    '/index.html/..', '/models/gurdy/meshes/gurdy_head_v2.dae/..',
])
def test_nothing_else_is_served(site, path):
    assert site.resolve(path) is None


def test_only_mesh_files_under_models(tmp_path):
    # a file in models/ that is not a mesh, and a mesh-named symlink out of models/
    outside = tmp_path / 'outside.dae'
    outside.write_text('<COLLADA/>')
    (tmp_path / 'models').mkdir()
    (tmp_path / 'models' / 'ok.dae').write_text('<COLLADA/>')
    (tmp_path / 'models' / 'notes.txt').write_text('')
    os.symlink(str(outside), str(tmp_path / 'models' / 'link.dae'))
    own = Site(str(tmp_path / 'web'), str(tmp_path / 'dist'), str(tmp_path / 'models'))
    assert own.resolve('/models/ok.dae') == str(tmp_path / 'models' / 'ok.dae')
    assert own.resolve('/models/notes.txt') is None
    assert own.resolve('/models/link.dae') is None
    assert own.mesh_url(str(tmp_path / 'models' / 'link.dae')) is None


def test_mesh_urls(site):
    head = os.path.join(MESHES, 'gurdy_head_v2.dae')
    assert site.mesh_url(head) == '/models/gurdy/meshes/gurdy_head_v2.dae'
    assert site.mesh_url('file://' + head) == '/models/gurdy/meshes/gurdy_head_v2.dae'
    assert site.resolve(site.mesh_url(head)) == os.path.realpath(head)
    assert site.mesh_url(os.path.join(ROOT, 'package.xml')) is None
    assert site.mesh_url('/usr/share/some/mesh.dae') is None
    assert site.mesh_url('relative/mesh.dae') is None
    assert site.mesh_url('package://my_gurdy_description/models/gurdy/meshes/gurdy_head_v2.dae') is None


def test_missing_bundle_is_named(tmp_path):
    own = Site(str(tmp_path), str(tmp_path / 'dist'), str(tmp_path))
    assert sorted(os.path.basename(f) for f in own.missing()) == ['index.html', 'view.css', 'view.js']


def test_safe_relative():
    assert safe_relative('gurdy/meshes/a.dae')
    for bad in ('', '/a', 'a/../b', './a', 'a//b', 'a\\b', 'a\x00', 'a%2e', '..'):
        assert not safe_relative(bad), bad


def test_content_types():
    assert content_type('/x/index.html').startswith('text/html')
    assert content_type('/x/view.js').startswith('text/javascript')
    assert content_type('/x/a.dae') == 'model/vnd.collada+xml'
    assert content_type('/x/a.bin') == 'application/octet-stream'


def test_host_header():
    assert host_allowed('127.0.0.1:8080', '127.0.0.1', 8080)
    assert host_allowed('localhost:8080', '127.0.0.1', 8080)
    assert host_allowed('LOCALHOST:8080', '127.0.0.1', 8080)
    assert not host_allowed('127.0.0.1:8081', '127.0.0.1', 8080)
    assert not host_allowed('evil.example:8080', '127.0.0.1', 8080)   # a rebound DNS name
    assert not host_allowed(None, '127.0.0.1', 8080)
    assert not host_allowed('', '127.0.0.1', 8080)
    assert host_allowed('[::1]:9000', '::1', 9000)
    assert host_allowed('192.168.1.5:8080', '0.0.0.0', 8080)    # asked for: any host
