"""The link/joint tree as a PDF, with the course's tool (urdf_to_graphiz, now urdf_to_graphviz).

    python3 -m my_gurdy_description.tools.graph URDF OUTDIR

Writes OUTDIR/<robot>.gv and OUTDIR/<robot>.pdf. urdf_to_graphviz exits 0 even when graphviz's
`dot` is missing or fails, so this checks for `dot` first and for a real PDF afterwards.
Any failure: one line `error: ...` on stderr, exit 1.
"""
import os
import shutil
import subprocess
import sys

from my_gurdy_description.description.cli import run_cli
from my_gurdy_description.description.urdf_model import load_urdf
from my_gurdy_description.errors import GurdyError

GRAPH_TOOLS = ('urdf_to_graphviz', 'urdf_to_graphiz')
TOOL_TIMEOUT = 60.0


def graph(urdf_path, outdir):
    """Render the tree of urdf_path into outdir; return the PDF's path."""
    model = load_urdf(urdf_path)  # clear error on a missing or broken file
    tool = next((t for t in GRAPH_TOOLS if shutil.which(t)), None)
    if tool is None:
        raise GurdyError('urdf_to_graphviz not found (liburdfdom-tools; run `make setup`)')
    if shutil.which('dot') is None:
        raise GurdyError("graphviz's `dot` not found, urdf_to_graphviz would make no PDF "
                         "(install graphviz; run `make setup`)")
    os.makedirs(outdir, exist_ok=True)
    pdf = os.path.join(outdir, model.name + '.pdf')
    for stale in (pdf, os.path.join(outdir, model.name + '.gv')):
        if os.path.exists(stale):
            os.unlink(stale)
    try:
        proc = subprocess.run([tool, os.path.abspath(urdf_path)], cwd=outdir, capture_output=True,
                              text=True, timeout=TOOL_TIMEOUT)
    except subprocess.TimeoutExpired:
        raise GurdyError('%s took longer than %.0f s' % (tool, TOOL_TIMEOUT)) from None
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ['exit code %d' % proc.returncode])[-1]
        raise GurdyError('%s failed on %s: %s' % (tool, urdf_path, last))
    if not os.path.isfile(pdf) or os.path.getsize(pdf) == 0:
        raise GurdyError('%s produced no PDF (%s missing or empty)' % (tool, pdf))
    with open(pdf, 'rb') as f:
        if f.read(5) != b'%PDF-':
            raise GurdyError('%s is not a PDF' % pdf)
    return pdf


def _main(args):
    if len(args) != 2:
        raise GurdyError('usage: graph URDF OUTDIR')
    pdf = graph(args[0], args[1])
    print('wrote %s (%d bytes)' % (pdf, os.path.getsize(pdf)))


def main(argv=None):
    return run_cli(_main, argv)


if __name__ == '__main__':
    sys.exit(main())
