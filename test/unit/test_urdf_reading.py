"""URDF XML is read and written in description/ only (urdf_model.py reads, urdf_edit.py rewrites):
every other module works on the records or asks description/ for a rewritten text. A module of
the package's that imports an XML library outside description/ is listed here with the format it
reads instead, or the test fails."""
import os
import re

from repo_paths import ROOT, package_sources

XML_LIBRARY = re.compile(r'^\s*(?:import|from)\s+(?:xml|lxml|defusedxml)\b|\bminidom\b|'
                         r'\bElementTree\b|\betree\b|\bET\.')
# the modules that read XML that is not a URDF, and what they read
OTHER_FORMATS = {
    'src/my_gurdy_description/sim/sdf.py': 'SDF worlds and models',
    'src/my_gurdy_description/sim/mesh_check.py': 'COLLADA meshes (.dae)',
    'src/my_gurdy_description/tools/etc_ros.py': "roslaunch's roscore.xml",
}
DESCRIPTION = 'src/my_gurdy_description/description/'


def xml_lines(text):
    """(line number, line) of the lines that use an XML library (comments and docstrings aside:
    a line mentioning one in prose starts with '#' or has no code before the name)."""
    found = []
    for number, line in enumerate(text.splitlines(), 1):
        code = line.split('#', 1)[0]
        if XML_LIBRARY.search(code) and (re.match(r'\s*(?:import|from)\s', code) or
                                         re.search(r'\b(?:ET|etree|ElementTree|minidom)\.\w+\(',
                                                   code)):
            found.append((number, line.strip()))
    return found


def test_only_description_reads_urdf_xml():
    found = []
    for rel in package_sources():
        if rel.startswith(DESCRIPTION) or rel in OTHER_FORMATS:
            continue
        with open(os.path.join(ROOT, rel), encoding='utf-8', errors='replace') as f:
            found += ['%s:%d: %s' % (rel, n, line) for n, line in xml_lines(f.read())]
    assert not found, 'XML read outside description/ (use description/urdf_model.py and ' \
        'urdf_edit.py):\n' + '\n'.join(found)


def test_the_listed_readers_exist_and_read_xml():
    for rel in OTHER_FORMATS:
        with open(os.path.join(ROOT, rel), encoding='utf-8') as f:
            assert xml_lines(f.read()), rel


def test_the_check_catches_what_it_should():
    for text in ('import xml.etree.ElementTree as ET', 'from lxml import etree',
                 'from xml.dom import minidom', 'root = ElementTree.fromstring(text)',
                 '    tree = etree.parse(path)', 'from xml.etree import ElementTree',
                 'robot = ET.fromstring(urdf_xml)'):
        assert xml_lines(text), text
    for text in ('# ElementTree escapes every > in text', '"""the tree urdf_model.parse_xml gave"""',
                 'args = parser.parse_args(argv)'):
        assert not xml_lines(text), text
