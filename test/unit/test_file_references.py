"""Every file the package's code, launch files, configuration and documents name exists: a
comment or a page that points at a moved or deleted file misleads the next reader."""
import importlib.util
import os
import re
import subprocess

from repo_paths import ROOT

# a relative path with at least one folder and a known file kind, not inside a longer word or URL
PATH = re.compile(r'(?<![\w/.$~%-])((?:[\w.-]+/)+[\w.-]+\.(?:py|yaml|launch|xacro|test|md|urdf|'
                  r'dae|xml|srv|msg|txt|sh|cfg|rviz|world|png|gif|json|js|html))\b')
WHERE = ('src/', 'scripts/', 'compat/', 'launch/', 'config/', 'docs/', 'urdf/', 'setup/',
         'README.md', 'Makefile', 'test/ros/')
WORKSPACE = 'src/my_gurdy_description/'
SKIP = ('.png', '.gif', '.dae', '.pdf', '.jpg', '.bag')


def tracked():
    out = subprocess.run(['git', 'ls-files', '-co', '--exclude-standard', '-z'], cwd=ROOT,
                         capture_output=True, check=True)
    return [f for f in out.stdout.decode().split('\0') if f]


def exists(path, files, packages):
    """Under the repository, the library (src/my_gurdy_description/), or as `package/...` of a
    ROS package of the repository (roslaunch's and rospack's way of naming files)."""
    # a workspace's src/my_gurdy_description/ is the repository (README: installing)
    path = path[len(WORKSPACE):] if path.startswith(WORKSPACE) else path
    if any(f == path or f.endswith('/' + path) for f in files):
        return True
    package, _, rest = path.partition('/')
    folder = packages.get(package)
    return folder is not None and any(
        f.startswith(folder + '/') and f.endswith('/' + os.path.basename(rest)) for f in files)


def installed(path):
    """The path's first folder is a Python package installed outside the repository."""
    top = path.split('/', 1)[0]
    spec = importlib.util.find_spec(top) if top.isidentifier() else None
    where = [os.path.realpath(w) for w in (spec.submodule_search_locations or [])] if spec else []
    root = os.path.realpath(ROOT)
    inside = [w for w in where                # the venv under build/ is not the repository
              if w.startswith(root + os.sep) and not w.startswith(os.path.join(root, 'build'))]
    return bool(where) and not inside


def missing_references(files):
    packages = {os.path.basename(os.path.dirname(f)) or 'my_gurdy_description':
                os.path.dirname(f) for f in files if f.endswith('package.xml')}
    packages['my_gurdy_description'] = ''
    found = []
    for name in files:
        if not name.startswith(WHERE) or name.endswith(SKIP):
            continue
        try:
            with open(os.path.join(ROOT, name), encoding='utf-8') as f:
                lines = f.read().splitlines()
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue
        for number, line in enumerate(lines, 1):
            for match in PATH.finditer(line):
                path = match.group(1)
                # build/: made by make; ../: beside the checkout (the course's files); a path
                # inside an installed Python package (ray/_private/...): not the repository's
                if not path.startswith(('build/', '../')) and not exists(path, files, packages) \
                        and not installed(path):
                    found.append('%s:%d: %s' % (name, number, path))
    return found


def test_every_named_file_exists():
    found = missing_references(tracked())
    assert not found, 'names of files that do not exist:\n' + '\n'.join(found)


def test_the_check_catches_what_it_should():
    files = ['config/control/walk_controller.yaml', 'src/my_gurdy_description/sim/world.py',
             'compat/gazebo_ros/package.xml', 'compat/gazebo_ros/worlds/empty.world',
             'docs/a.md']
    packages = {'gazebo_ros': 'compat/gazebo_ros', 'my_gurdy_description': ''}
    for ok in ('config/control/walk_controller.yaml', 'sim/world.py', 'worlds/empty.world',
               'gazebo_ros/empty.world'):
        assert exists(ok, files, packages), ok
    for bad in ('config/control/walk.yaml', 'tools/bench_walk_ros.py', 'sim/robots.py'):
        assert not exists(bad, files, packages) and not installed(bad), bad
    assert installed('ray/_private/services.py')
