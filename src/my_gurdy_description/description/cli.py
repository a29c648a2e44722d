"""Command-line convention of the description tools: GurdyError -> one `error: ...` line, exit 1."""
import sys

from my_gurdy_description.errors import GurdyError


def run_cli(body, argv=None):
    """Call body(args) (args = argv or sys.argv[1:]); return the process exit code."""
    try:
        body(sys.argv[1:] if argv is None else list(argv))
    except GurdyError as exc:
        print('error: %s' % exc, file=sys.stderr)
        return 1
    return 0
