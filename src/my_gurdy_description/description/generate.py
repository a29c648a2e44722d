"""Build and check URDF files with the real tools: xacro, then check_urdf.

    python3 -m my_gurdy_description.description.generate IN.xacro OUT.urdf [name:=value ...]
    python3 -m my_gurdy_description.description.generate --check FILE.urdf|FILE.xacro [name:=value ...]

Generation writes OUT only when xacro succeeded and check_urdf accepted the result (an existing
OUT is never replaced by a broken one). Any failure: one line `error: ...` on stderr, exit 1.
"""
import argparse
import os
import subprocess
import sys
import tempfile

from my_gurdy_description.description.cli import run_cli
from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError

# xacro from the interpreter running us (the venv's pinned xacro), with ROS 1's $(find) and
# one-line errors, as the venv's `xacro` command runs it (description/xacro_cli.py).
XACRO_CMD = [sys.executable, '-m', 'my_gurdy_description.description.xacro_cli']
CHECK_URDF = 'check_urdf'
TOOL_TIMEOUT = 60.0


def _first_error_line(text):
    """The most telling line of a tool's error output (console_bridge 'Error:' or xacro 'error:')."""
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    for line in lines:
        for prefix in ('xacro: error:', 'error:'):
            if line.lower().startswith(prefix):
                return line[len(prefix):].strip()
    for line in lines:
        if not line.startswith(('Traceback', 'File ', 'when ', 'in file', 'instantiated from')):
            return line
    return 'no error message'


def _run(cmd, cwd=None):
    try:
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=TOOL_TIMEOUT)
    except FileNotFoundError:
        raise GurdyError('%s not found (run `make setup` and `source env.sh`)' % cmd[0]) from None
    except subprocess.TimeoutExpired:
        raise GurdyError('%s took longer than %.0f s' % (cmd[0], TOOL_TIMEOUT)) from None


def parse_mappings(items):
    """['name:=value', ...] -> {name: value}; GurdyError on anything else."""
    mappings = {}
    for item in items:
        name, sep, value = item.partition(':=')
        if not sep or not name:
            raise GurdyError('expected name:=value, got %r' % item)
        mappings[name] = value
    return mappings


def run_xacro(xacro_path, mappings=None):
    """Expand a xacro file with real xacro and return the URDF text.

    xacro runs in the file's directory on its base name, so the output (its banner names the input)
    does not depend on where it is called from."""
    if not os.path.isfile(xacro_path):
        raise GurdyError('no such xacro file: %s' % xacro_path)
    directory, name = os.path.split(os.path.abspath(xacro_path))
    for key, value in (mappings or {}).items():
        if not str(value):
            raise GurdyError('empty value for xacro arg %s (xacro would silently use the default)' % key)
    args = ['%s:=%s' % kv for kv in sorted((mappings or {}).items())]
    proc = _run(XACRO_CMD + [name] + args, cwd=directory)
    if proc.returncode != 0:
        raise GurdyError('xacro failed on %s: %s' % (xacro_path, _first_error_line(proc.stderr)))
    if proc.stderr.strip():
        for line in proc.stderr.strip().splitlines():
            print('warning: xacro: %s' % line, file=sys.stderr)
    return proc.stdout


def check_urdf(urdf_path):
    """Run check_urdf on a file; return its report, GurdyError with its first error otherwise."""
    if not os.path.isfile(urdf_path):
        raise GurdyError('no such URDF file: %s' % urdf_path)
    proc = _run([CHECK_URDF, urdf_path])
    if proc.returncode != 0 or 'Successfully Parsed XML' not in proc.stdout:
        raise GurdyError('check_urdf rejected %s: %s'
                         % (urdf_path, _first_error_line(proc.stderr + proc.stdout)))
    return proc.stdout


def _check_text(text, source, directory):
    """check_urdf and our reader on URDF text (through a temporary file in `directory`)."""
    fd, tmp = tempfile.mkstemp(suffix='.urdf', dir=directory)
    try:
        with os.fdopen(fd, 'w') as f:
            f.write(text)
        try:
            check_urdf(tmp)
        except GurdyError as exc:
            raise GurdyError(str(exc).replace(tmp, source)) from None
        return parse_urdf(text, source), tmp
    except BaseException:
        os.unlink(tmp)
        raise


def generate(xacro_path, out_path, mappings=None):
    """xacro -> check_urdf -> write out_path (atomically). Returns the parsed Model."""
    text = run_xacro(xacro_path, mappings)
    directory = os.path.dirname(os.path.abspath(out_path))
    if not os.path.isdir(directory):
        raise GurdyError('output folder does not exist: %s' % directory)
    model, tmp = _check_text(text, '%s (from %s)' % (out_path, xacro_path), directory)
    os.replace(tmp, out_path)
    return model


def check(path, mappings=None):
    """Validate a .urdf (check_urdf + reader) or a .xacro (expanded first). Returns the Model."""
    if path.endswith('.xacro'):
        model, tmp = _check_text(run_xacro(path, mappings), path, tempfile.gettempdir())
        os.unlink(tmp)
        return model
    if mappings:
        raise GurdyError('name:=value arguments only apply to .xacro files')
    check_urdf(path)
    with open(path, encoding='utf-8') as f:
        return parse_urdf(f.read(), path)


def summary(model):
    return 'robot %s: %d links, %d joints (%d movable), %d transmissions' % (
        model.name, len(model.links), len(model.joints), len(model.movable_joints()),
        len(model.transmissions))


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise GurdyError(message)


def _main(args):
    parser = _Parser(prog='generate', description=__doc__.split('\n\n')[0])
    parser.add_argument('--check', metavar='FILE', help='validate a .urdf or .xacro file')
    parser.add_argument('files', nargs='*', help='IN.xacro OUT.urdf, then name:=value args')
    opts = parser.parse_args(args)
    files = [f for f in opts.files if ':=' not in f]
    mappings = parse_mappings([f for f in opts.files if ':=' in f])
    if opts.check:
        if files:
            raise GurdyError('--check takes one file, got also %s' % ' '.join(files))
        print('ok: %s: %s, check_urdf passed' % (opts.check, summary(check(opts.check, mappings))))
        return
    if len(files) != 2:
        raise GurdyError('usage: generate IN.xacro OUT.urdf [name:=value ...] | --check FILE')
    model = generate(files[0], files[1], mappings)
    print('wrote %s: %s, check_urdf passed' % (files[1], summary(model)))


def main(argv=None):
    return run_cli(_main, argv)


if __name__ == '__main__':
    sys.exit(main())
