"""A robot description's plugin namespaces, rewritten: one robot file spawned several times
under other namespaces (benchmarks and tests that spawn many Gurdys from urdf/gurdy.urdf;
a user's own xacro does it with an arg, as Gurdy's `namespace:=...`)."""
import xml.etree.ElementTree as ET


def with_robot_namespace(urdf_xml, namespace):
    """The URDF text with every <plugin> (model level and inside <sensor>s) in `namespace`: its
    <robotNamespace> set, or added where it had none."""
    robot = ET.fromstring(urdf_xml)
    for plugin in robot.iter('plugin'):
        found = plugin.findall('robotNamespace')
        for extra in found[1:]:
            plugin.remove(extra)
        element = found[0] if found else ET.SubElement(plugin, 'robotNamespace')
        element.text = namespace
    return ET.tostring(robot, encoding='unicode')
