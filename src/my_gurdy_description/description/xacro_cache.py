"""xacro's output cached by what xacro read: the venv's `xacro` command (description/xacro_cli.py)
prints the kept output of `xacro IN.xacro [name:=value ...]`, running xacro only when something it
depends on changed.

A run records every file xacro opened (the input, its includes, loaded YAML) with a SHA-256 of its
content and every environment variable it looked up, and keeps the output (and xacro's warnings)
in $ROS_HOME/xacro_cache (~/.ros by default), under a key made of the input's absolute path, the
args, the code of xacro and of these two modules, and the working directory. The next run with
the same key prints the kept output when every recorded file still has its content and every
recorded variable its value (hashing a dozen small files: milliseconds), else runs xacro again.
Any other command line (options), and any xacro failure, goes to xacro as it is, uncached. (A
package that $(find) would find elsewhere without ROS_PACKAGE_PATH changing is not noticed.)
roslaunch runs xacro for spawn_gurdy.launch's robot_description before it starts any node:
~0.15 s of CPU, and the cached answer ~0.03 s.
"""
import builtins
import hashlib
import json
import os

ENTRIES = 64                    # cache entries kept (the least recently used go)


def cache_dir():
    home = os.environ.get('ROS_HOME') or os.path.join(os.path.expanduser('~'), '.ros')
    return os.path.join(home, 'xacro_cache')


def _digest(path):
    try:
        with open(path, 'rb') as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError:
        return None


def _key(argv):
    """The input, the args, the working directory and the code that makes the output (xacro's,
    not imported, and this package's two modules)."""
    from importlib.util import find_spec
    spec = find_spec('xacro')
    code = [_digest(spec.origin) if spec is not None and spec.origin else None,
            _digest(__file__), _digest(os.path.join(os.path.dirname(__file__), 'xacro_cli.py'))]
    text = json.dumps([code, os.path.abspath(argv[0]), argv[1:], os.getcwd()])
    return hashlib.sha256(text.encode()).hexdigest()[:32]


class _EnvironRecorder(dict):
    """os.environ while xacro runs: the names it looks up are recorded."""

    def __init__(self, environ, seen):
        super().__init__(environ)
        self._seen = seen

    def __getitem__(self, name):
        self._seen[name] = dict.get(self, name)
        return dict.__getitem__(self, name)

    def get(self, name, default=None):
        self._seen[name] = dict.get(self, name)
        return dict.get(self, name, default)

    def __contains__(self, name):
        self._seen[name] = dict.get(self, name)
        return dict.__contains__(self, name)


def recorded(run, argv):
    """run(argv) -> (code, stdout, stderr), plus the files it opened for reading {path: sha256}
    and the environment variables it looked up {name: value}."""
    files, env = {}, {}
    real_open, real_environ = builtins.open, os.environ

    def recording_open(file, mode='r', *args, **kwargs):
        if isinstance(file, (str, bytes, os.PathLike)) and not any(c in mode for c in 'wax+'):
            files[os.path.abspath(os.fsdecode(file))] = None
        return real_open(file, mode, *args, **kwargs)

    builtins.open, os.environ = recording_open, _EnvironRecorder(real_environ, env)
    try:
        code, out, err = run(argv)
    finally:
        builtins.open, os.environ = real_open, real_environ
    return code, out, err, {p: _digest(p) for p in files}, env


def _fresh(entry):
    return (all(_digest(path) == digest for path, digest in entry['files'].items())
            and all(os.environ.get(name) == value for name, value in entry['env'].items()))


def _store(directory, key, entry):
    os.makedirs(directory, exist_ok=True)
    tmp = os.path.join(directory, '%s.%d.tmp' % (key, os.getpid()))
    with open(tmp, 'w', encoding='utf-8') as f:
        json.dump(entry, f)
    os.replace(tmp, os.path.join(directory, key + '.json'))
    kept = sorted((os.path.getmtime(os.path.join(directory, n)), n)
                  for n in os.listdir(directory) if n.endswith('.json'))
    for _, name in kept[:-ENTRIES]:
        try:
            os.remove(os.path.join(directory, name))
        except OSError:
            pass


def expand(argv, run):
    """(exit code, stdout, stderr) of run(argv) (xacro_cli.run), from the cache when fresh."""
    if not argv or argv[0].startswith('-') or any(a.startswith('-') or ':=' not in a
                                                   for a in argv[1:]):
        return run(argv)                            # options, or no input: uncached
    directory = cache_dir()
    key = _key(argv)
    path = os.path.join(directory, key + '.json')
    try:
        with open(path, encoding='utf-8') as f:
            entry = json.load(f)
        if _fresh(entry):
            os.utime(path)
            return 0, entry['stdout'], entry['stderr']
    except (OSError, ValueError, KeyError):
        pass
    code, out, err, files, env = recorded(run, argv)
    if code == 0 and None not in files.values():
        try:
            _store(directory, key, {'files': files, 'env': env, 'stdout': out, 'stderr': err})
        except OSError:
            pass                                    # no cache: still the right output
    return code, out, err
