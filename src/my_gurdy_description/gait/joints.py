"""The joints a mover commands: limits from the URDF, one position controller each from the params.

`JointTable.from_description(urdf_xml, controller_params)` joins the two: controller_params is the
dict under the robot namespace (as `rospy.get_param('/gurdy')` or the `gurdy:` block of
config/gurdy_control.yaml gives it); every entry whose `joint` parameter is set is a position
controller of that joint. The joints' roles (upper = the hips, lower = the knees, yaw, foot) come
from the robot's leg map (gait/legs.py). Nothing here knows how many legs Gurdy has.
"""
import math
from dataclasses import dataclass
from typing import Dict, Tuple

from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.legs import ROLES, LegMap


@dataclass(frozen=True)
class Joint:
    """A commanded joint: its name, its controller's name and its position limits (rad)."""
    name: str
    controller: str
    lower: float
    upper: float

    def clamp(self, value):
        return min(max(value, self.lower), self.upper)

    def contains(self, value, slack=1e-9):
        return self.lower - slack <= value <= self.upper + slack


def discover_controllers(controller_params, namespace='the robot namespace'):
    """{joint: controller name} of every entry of `controller_params` with a `joint` parameter."""
    if not isinstance(controller_params, dict):
        raise GurdyError('no controller parameters under %s' % namespace)
    found = {}
    for name in sorted(controller_params):
        entry = controller_params[name]
        if not isinstance(entry, dict) or 'joint' not in entry:
            continue
        joint = entry['joint']
        if not isinstance(joint, str) or not joint:
            raise GurdyError('controller %s under %s: joint must be a joint name, got %r'
                             % (name, namespace, joint))
        if joint in found:
            raise GurdyError('joint %s has two controllers under %s: %s and %s'
                             % (joint, namespace, found[joint], name))
        found[joint] = name
    if not found:
        raise GurdyError('no position controllers under %s (no entry has a joint parameter)'
                         % namespace)
    return found


class JointTable:
    """The commanded joints, by name (sorted), with limits; targets are validated or clamped here."""

    def __init__(self, joints, legs=None):
        self._joints = {j.name: j for j in sorted(joints, key=lambda j: j.name)}
        self.legs = legs
        if not self._joints:
            raise GurdyError('no joints to command')

    @classmethod
    def from_description(cls, urdf_xml, controller_params, namespace='the robot namespace'):
        model = parse_urdf(urdf_xml, 'robot_description')
        joints = []
        for joint_name, controller in discover_controllers(controller_params, namespace).items():
            urdf_joint = model.joints.get(joint_name)
            if urdf_joint is None or not urdf_joint.movable:
                raise GurdyError('controller %s drives %s, which is not a movable joint of robot %s'
                                 % (controller, joint_name, model.name))
            if urdf_joint.type == 'continuous' or urdf_joint.limit is None:
                lower, upper = -math.inf, math.inf
            else:
                lower, upper = urdf_joint.limit.lower, urdf_joint.limit.upper
            joints.append(Joint(joint_name, controller, lower, upper))
        try:
            legs = LegMap.from_model(model)
        except GurdyError:
            legs = None                 # a robot without legs: no roles, joint names only
        return cls(joints, legs)

    @property
    def names(self) -> Tuple[str, ...]:
        return tuple(self._joints)

    @property
    def joints(self) -> Tuple[Joint, ...]:
        return tuple(self._joints.values())

    def __getitem__(self, name):
        try:
            return self._joints[name]
        except KeyError:
            raise GurdyError('unknown joint %s (known: %s)' % (name, ', '.join(self._joints))) from None

    def __contains__(self, name):
        return name in self._joints

    def __len__(self):
        return len(self._joints)

    def validate(self, targets, what='targets'):
        """Raise GurdyError unless every target names a known joint and lies within its limits."""
        for name, value in targets.items():
            joint = self[name]
            if not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise GurdyError('%s: %s = %r is not a finite number' % (what, name, value))
            if not joint.contains(value):
                raise GurdyError('%s: %s = %g is outside its limits [%g, %g]'
                                 % (what, name, value, joint.lower, joint.upper))

    def clamp(self, targets) -> Tuple[Dict[str, float], Tuple[str, ...]]:
        """(targets clamped to the limits, names of the joints that were clamped)."""
        clamped = {name: self[name].clamp(float(value)) for name, value in targets.items()}
        changed = tuple(n for n in clamped if clamped[n] != float(targets[n]))
        return clamped, changed

    def roles(self) -> Dict[str, Tuple[str, ...]]:
        """{role: commanded joint names} of the leg map's roles (yaw, upper, lower, foot) that
        have commanded joints; {} for a robot without legs."""
        if self.legs is None:
            return {}
        out = {}
        for role in ROLES:
            names = tuple(sorted(j for j in self.legs.joints(role) if j in self._joints))
            if names:
                out[role] = names
        return out
