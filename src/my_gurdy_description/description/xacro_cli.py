"""`xacro` as ROS 1 users know it, over the pinned PyPI xacro 2.1.1 (the ROS 2 build).

    xacro [xacro's options] FILE [name:=value ...]      (or python3 -m ...description.xacro_cli)

Two differences from PyPI's own `xacro` command:
* `$(find pkg)` inside xacro files finds ROS 1 packages (rospkg: ROS_PACKAGE_PATH, the catkin
  workspace), as ROS 1 xacro does; the ROS 2 build only knows ament packages. So a user's own
  top-level xacro anywhere on disk can include this package's macros:
  `<xacro:include filename="$(find my_gurdy_description)/urdf/inc/gurdy.xacro"/>`.
* A failure is one line on stderr, `xacro: error: <what> (<file>[, line N][, included from
  <file>])`, with exit code 2, never a traceback (xacro 2.1.1 itself crashes on a missing file
  with "AttributeError: module 'xml' has no attribute 'parsers'"). The line is expat's for XML
  errors, else the first line of the file where the name the error is about appears.
`make setup` installs this as the venv's `xacro` command, so roslaunch's `command="xacro ..."`,
`make urdf` and a shell after `source env.sh` all use it. Its output is cached by what xacro read
(description/xacro_cache.py): spawn_gurdy.launch runs xacro on its critical path.
"""
import contextlib
import io
import os
import re
import sys

LOCATION = re.compile(r'^(when processing file|in file|included from):\s*(.*)$')
MACRO = re.compile(r'^(when instantiating macro|instantiated from):\s*(\S+)')
EXPRESSION = re.compile(r"^when evaluating expression '(.*)'$")
ERROR = re.compile(r'^(?:xacro: )?(XML parsing )?error:\s*')


def ros1_find(pkg):
    """$(find pkg): the ROS 1 package's folder."""
    import rospkg
    try:
        return rospkg.RosPack().get_path(pkg)
    except rospkg.ResourceNotFound:
        raise RuntimeError("$(find %s): package '%s' not found (ROS_PACKAGE_PATH=%s)"
                           % (pkg, pkg, os.environ.get('ROS_PACKAGE_PATH', ''))) from None


def _load_xacro():
    import xml.parsers.expat  # noqa: F401  (xacro's error handler names it without importing it)
    import xacro
    from xacro import substitution_args
    substitution_args._eval_find = ros1_find
    substitution_args._eval_dict['find'] = ros1_find
    return xacro


def _line_of(path, message, expressions=()):
    """1-based line of `path` where what the error is about first appears: the expression
    xacro was evaluating or a name quoted in the message (inside ${...} / $(...)), or the file
    name the message ends with."""
    try:
        with open(path, encoding='utf-8') as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    inside = r'\$[{(][^})]*'         # within ${...} or $(...)
    patterns = [inside + re.escape(e) for e in expressions]
    for a, b in re.findall(r"'([^']+)'|\"([^\"]+)\"", message):
        name = a or b
        patterns.append(inside + r'\b%s\b' % re.escape(name) if name.isidentifier()
                        else re.escape(name))
    tail = message.rsplit(':', 1)[-1].strip()
    if len(tail) > 1:
        patterns += [re.escape(tail), re.escape(os.path.basename(tail))]
    for pattern in patterns:
        for number, line in enumerate(lines, 1):
            if re.search(pattern, line):
                return number
    return None


def one_line(stderr_text, fallback='xacro failed'):
    """xacro's error report (message, then location lines) as one line."""
    errors, others, files, macros, expressions = [], [], [], [], []
    for raw in stderr_text.splitlines():
        line = raw.strip()
        loc, macro, expr = LOCATION.match(line), MACRO.match(line), EXPRESSION.match(line)
        if loc:
            files.append(loc.group(2))
        elif macro:
            macros.append(macro.group(2))
        elif expr:
            expressions.append(expr.group(1))
        elif ERROR.match(line):
            errors.append(ERROR.sub(lambda m: 'XML parsing error: ' if m.group(1) else '', line))
        elif line and not line.startswith(('Check that', '- ', 'Traceback', 'usage:')):
            others.append(line)
    message = (errors or others or [fallback])[0]
    message = re.sub(r"<class '[\w.]+'>: ", '', message)
    message = re.sub(r'^\[Errno \d+\] ', '', message)
    message = re.sub(r'^(.+?) \[Errno \d+\] .*$', r'\1', message)   # "msg [Errno 2] msg"
    message = re.sub(r'^(.+) \1$', r'\1', message)                    # "msg msg"
    where = []
    if files:
        innermost = files[0]
        line = None if 'line ' in message else _line_of(innermost, message, expressions)
        where.append(innermost + (', line %d' % line if line else ''))
        where += ['included from %s' % f for f in files[1:]]
    if macros:
        where.append('in macro %s' % macros[0])
    return message + (' (%s)' % ', '.join(where) if where else '')


def run(argv):
    """(exit code, stdout, stderr) of xacro on argv, with the two differences above."""
    try:
        xacro = _load_xacro()
    except ImportError as exc:
        return 2, '', 'xacro: error: cannot import xacro (%s); run `make setup`\n' % exc
    out, captured = io.StringIO(), io.StringIO()
    saved = sys.argv
    sys.argv = ['xacro'] + list(argv)
    code = 0
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(captured):
            try:
                xacro.main()
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
            except Exception as exc:     # anything xacro did not report itself
                print('error: %s' % (exc or type(exc).__name__), file=sys.stderr)
                code = 2
    finally:
        sys.argv = saved
    text = captured.getvalue()
    if code:
        return 2, out.getvalue(), 'xacro: error: %s\n' % one_line(text)
    return 0, out.getvalue(), text   # xacro's warnings, unchanged


def main(argv=None):
    """xacro on argv; the output comes from description/xacro_cache.py's cache while nothing
    xacro read has changed."""
    from .xacro_cache import expand
    code, out, err = expand(sys.argv[1:] if argv is None else argv, run)
    sys.stdout.write(out)
    sys.stderr.write(err)
    return code


if __name__ == '__main__':
    sys.exit(main())
