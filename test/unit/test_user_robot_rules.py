"""The rules a Gazebo user's own robot file meets (ROS-free): update rates (timing.py, as
Sensor.cc and the plugins' throttles), plugin namespaces and topic names (as each gazebo_ros
plugin composes them), the IMU's tags, the contact / force / ft / joint state plugins' tags,
and Gazebo's collision names after URDF -> SDF (fixed-joint lumping)."""
import pytest

from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sensors import contact
from my_gurdy_description.sim.gazebo_tags import parse_gazebo_tags
from my_gurdy_description.timing import SensorSchedule, faster_than_step, steps_after

from repo_paths import COURSE_FIXTURE


def tags_of(body, model='m', namespace=None, links='<link name="a"/><link name="b"/>'
            '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'):
    xml = '<robot name="r">%s%s</robot>' % (links, body)
    return parse_gazebo_tags(parse_urdf(xml), model, namespace)


# ------------------------------------------------------------------------------------- rates
def test_sensor_rate_30hz_at_1ms_steps_as_gazebo():
    # Sensor.cc: an update at the first step at or after each due time k/30 s
    steps = SensorSchedule(1 / 30.0, 0.001).steps(0, 300)
    assert steps[:6] == [34, 67, 100, 134, 167, 200]
    assert steps[299] == 10000                               # 300 updates in 10 s: 30 Hz
    gaps = {b - a for a, b in zip(steps, steps[1:])}
    assert gaps == {33, 34}


@pytest.mark.parametrize('rate, dt, n, mean', [(30.0, 0.001, 300, 30.0), (7.0, 0.002, 70, 7.0),
                                               (333.0, 0.001, 333, 333.0)])
def test_sensor_mean_rate_is_the_requested_one(rate, dt, n, mean):
    steps = SensorSchedule(1 / rate, dt).steps(0, n)
    assert n / (steps[-1] * dt) == pytest.approx(mean, rel=1e-3)


def test_faster_than_the_step_is_every_step_with_one_warning_line():
    assert SensorSchedule(1 / 2000.0, 0.001).steps(5, 4) == [6, 7, 8, 9]
    assert SensorSchedule(0.0, 0.001).steps(0, 3) == [1, 2, 3]        # 0 = every step
    assert steps_after(0.0004, 0.001) == 1
    warning = faster_than_step(0.0004, 0.001, "model 'm' control")
    assert warning.startswith("model 'm' control: update period 0.0004 s (2500 Hz) is faster")
    assert '\n' not in warning and faster_than_step(0.001, 0.001, 'x') is None


def test_control_period_zero_is_every_step_and_negative_is_refused():
    ctl = '<gazebo><plugin name="c" filename="libgazebo_ros_control.so"><controlPeriod>%s' \
          '</controlPeriod></plugin></gazebo>'
    assert tags_of(ctl % '0').control.control_period == 0.0
    assert tags_of(ctl % '0.0004').control.control_period == 0.0004       # taken, warned at run
    with pytest.raises(GurdyError, match='<controlPeriod> must be >= 0'):
        tags_of(ctl % '-0.001')


def test_plugin_throttle_is_elapsed_time():
    # gazebo_ros_control / p3d / imu: `now - last >= period` -> every ceil(period / dt) steps
    assert steps_after(1 / 30.0, 0.001) == 34
    assert steps_after(0.0025, 0.001) == 3
    assert steps_after(0.002, 0.001) == 2 and steps_after(0.1, 0.001) == 100


# ------------------------------------------------------------------------------- namespaces
PLUGINS = '''
<gazebo><plugin name="ctl" filename="libgazebo_ros_control.so"/></gazebo>
<gazebo><plugin name="imu" filename="libgazebo_ros_imu.so"><bodyName>a</bodyName>
  <topicName>imu</topicName></plugin></gazebo>
<gazebo><plugin name="odom" filename="libgazebo_ros_p3d.so"><bodyName>a</bodyName>
  <topicName>odom</topicName></plugin></gazebo>
<gazebo><plugin name="push" filename="libgazebo_ros_force.so"><bodyName>a</bodyName>
  <topicName>force</topicName></plugin></gazebo>
<gazebo><plugin name="ft" filename="libgazebo_ros_ft_sensor.so"><jointName>j</jointName>
  <topicName>ft</topicName></plugin></gazebo>
<gazebo><plugin name="jsp" filename="libgazebo_ros_joint_state_publisher.so">
  <jointName>j</jointName></plugin></gazebo>
<gazebo reference="b">
  <sensor name="cam" type="camera"><update_rate>30</update_rate>
    <plugin name="c" filename="libgazebo_ros_camera.so"><cameraName>camera</cameraName></plugin>
  </sensor>
  <sensor name="bump" type="contact"><contact><collision>b_collision</collision></contact>
    <plugin name="bp" filename="libgazebo_ros_bumper.so"/></sensor>
  <sensor name="ri" type="imu"><plugin name="ri" filename="libgazebo_ros_imu_sensor.so">
    <topicName>imu</topicName></plugin></sensor>
</gazebo>'''


def namespaces(tags):
    return {'control': tags.control.robot_namespace, 'imu': tags.imus[0].robot_namespace,
            'imu_sensor': tags.imus[1].robot_namespace, 'p3d': tags.p3ds[0].robot_namespace,
            'force': tags.forces[0].robot_namespace, 'ft': tags.ft_sensors[0].robot_namespace,
            'jsp': tags.joint_state_publishers[0].robot_namespace,
            'camera': tags.cameras[0].robot_namespace,
            'bumper': tags.bumpers[0].robot_namespace}


def test_each_plugin_default_namespace_as_upstream():
    # the model name for gazebo_ros_control, the REP 145 IMU and the joint state publisher,
    # the global namespace for the others
    assert namespaces(tags_of(PLUGINS, 'gurdy')) == {
        'control': 'gurdy', 'imu': '', 'imu_sensor': 'gurdy', 'p3d': '', 'force': '', 'ft': '',
        'jsp': 'gurdy', 'camera': '', 'bumper': ''}


def test_spawn_namespace_goes_to_every_plugin_without_its_own():
    own = PLUGINS.replace('<topicName>imu</topicName></plugin></gazebo>',
                          '<topicName>imu</topicName><robotNamespace>mine</robotNamespace>'
                          '</plugin></gazebo>', 1)
    assert tags_of(own, 'gurdy').imus[0].robot_namespace == 'mine'     # its own first
    spawned = namespaces(tags_of(own, 'gurdy', '/robot1'))
    assert set(spawned.values()) == {'/robot1', 'mine'}
    assert list(spawned.values()).count('mine') == 1                 # kept, as upstream


def test_camera_topic_under_its_own_namespace_not_the_controller_one():
    body = PLUGINS.replace('<plugin name="ctl" filename="libgazebo_ros_control.so"/>',
                           '<plugin name="ctl" filename="libgazebo_ros_control.so">'
                           '<robotNamespace>gurdy</robotNamespace></plugin>')
    body = body.replace('<cameraName>camera</cameraName>',
                        '<robotNamespace>gurdy</robotNamespace><cameraName>camera</cameraName>')
    cam = tags_of(body, 'gurdy').cameras[0]
    assert cam.image_topic == '/gurdy/camera/image_raw'
    assert cam.camera_info_topic == '/gurdy/camera/camera_info'
    glob = tags_of(PLUGINS, 'gurdy').cameras[0]
    assert glob.image_topic == '/camera/image_raw'                   # no robotNamespace
    assert tags_of(PLUGINS, 'gurdy', 'r2').cameras[0].image_topic == '/r2/camera/image_raw'


def test_plugin_defaults_as_upstream():
    tags = tags_of(PLUGINS, 'gurdy')
    bump = tags.bumpers[0]
    assert (bump.topic_name, bump.frame_name, bump.collision, bump.link, bump.update_rate) == (
        'bumper_states', 'world', 'b_collision', 'b', 0.0)
    jsp = tags.joint_state_publishers[0]
    assert (jsp.joint_names, jsp.update_rate) == (('j',), 100.0)
    ft = tags.ft_sensors[0]
    assert (ft.joint_name, ft.topic_name, ft.update_rate, ft.gaussian_noise) == ('j', 'ft', 0, 0)
    assert tags.imus[1].update_rate == 1.0            # gazebo_ros_imu_sensor: updateRateHZ 1
    assert tags.warnings == []


@pytest.mark.parametrize('plugin, message', [
    ('<plugin name="x" filename="libgazebo_ros_force.so"><topicName>f</topicName></plugin>',
     '<bodyName> is required'),
    ('<plugin name="x" filename="libgazebo_ros_ft_sensor.so"><topicName>f</topicName></plugin>',
     '<jointName> is required'),
    ('<plugin name="x" filename="libgazebo_ros_joint_state_publisher.so"/>',
     '<jointName> is required'),
    ('<plugin name="x" filename="libgazebo_ros_p3d.so"><bodyName>a</bodyName>'
     '<updateRate>-1</updateRate></plugin>', 'must be >= 0'),
])
def test_bad_plugin_tags_are_one_line_errors(plugin, message):
    with pytest.raises(GurdyError, match=message):
        tags_of('<gazebo>%s</gazebo>' % plugin)


def test_unknown_plugin_warning_says_what_gazebo_would_do():
    tags = tags_of('<gazebo><plugin name="d" filename="libgazebo_ros_diff_drive.so"/></gazebo>'
                   '<gazebo reference="b"><sensor name="l" type="ray"><plugin name="l" '
                   'filename="libgazebo_ros_laser.so"/></sensor></gazebo>')
    assert tags.warnings == [
        'plugin libgazebo_ros_diff_drive.so is not run here (ignored); Gazebo would drive two '
        'wheel joints from geometry_msgs/Twist on cmd_vel',
        '<sensor type="ray">: plugin libgazebo_ros_laser.so is not run here (ignored); Gazebo '
        'would publish sensor_msgs/LaserScan from a ray sensor']


# ---------------------------------------------------------------------------------- IMU tags
def test_imu_tags_in_full():
    tags = tags_of('<gazebo><plugin name="i" filename="libgazebo_ros_imu.so">'
                   '<bodyName>a</bodyName><topicName>imu</topicName><serviceName>imu_srv'
                   '</serviceName><gaussianNoise>0.01</gaussianNoise><rpyOffsets>0 0 0.5'
                   '</rpyOffsets><xyzOffsets>1 2 3</xyzOffsets><alwaysOn>true</alwaysOn>'
                   '<updateRate>30</updateRate><gaussianNoise>0.01</gaussianNoise></plugin>'
                   '</gazebo>')
    (imu,) = tags.imus
    assert (imu.service_name, imu.gaussian_noise, imu.rpy_offset, imu.xyz_offset,
            imu.update_rate) == ('imu_srv', 0.01, (0.0, 0.0, 0.5), (1.0, 2.0, 3.0), 30.0)
    assert tags.warnings == []            # the same <gaussianNoise> twice changes nothing


def test_imu_repeated_tag_with_another_value_warns_once():
    tags = tags_of('<gazebo><plugin name="i" filename="libgazebo_ros_imu.so">'
                   '<bodyName>a</bodyName><gaussianNoise>0.01</gaussianNoise>'
                   '<gaussianNoise>0.5</gaussianNoise></plugin></gazebo>')
    assert tags.imus[0].gaussian_noise == 0.01
    assert tags.warnings == ['<plugin filename="libgazebo_ros_imu.so">: <gaussianNoise> given '
                             'more than once with different values (the first is used, as '
                             'sdformat)']


# ---------------------------------------------------------------------------- collision names
def test_collision_names_after_fixed_joint_lumping():
    with open(COURSE_FIXTURE) as f:
        model = parse_urdf(f.read())
    names = contact.sdf_collisions(model)
    assert names['footM1_link'] == contact.CollisionName(
        'lowerlegM1_link', ('lowerlegM1_link_fixed_joint_lump__footM1_link_collision_1',))
    assert names['lowerlegM1_link'].names == ('lowerlegM1_link_collision',)
    assert names['head_link'].link == names['base_link'].link == 'base_link'
    # the sensor's <collision> as written for the unlumped foot is renamed with it
    assert contact.sensor_collision('footM1_link_collision', 'footM1_link', names) == \
        'lowerlegM1_link_fixed_joint_lump__footM1_link_collision_1'
    assert contact.sensor_collision('nothing', 'footM1_link', names) is None
    kept = contact.sdf_collisions(model, {'lowerlegM1_footM1_joint':
                                          {'preserveFixedJoint': 'true'}})
    assert kept['footM1_link'] == contact.CollisionName('footM1_link', ('footM1_link_collision',))


def test_contact_state_wrench_sums_in_the_link_frame():
    q_yaw90 = (0.0, 0.0, 0.7071067811865476, 0.7071067811865476)
    points = [contact.ContactPoint((1.0, 0.0, 0.0), (0, 0, 1), 0.001, (1.0, 0.0, 2.0)),
              contact.ContactPoint((-1.0, 0.0, 0.0), (0, 0, 1), 0.002, (0.0, 0.0, 2.0))]
    s = contact.contact_state('m::l::c', 'ground_plane::link::collision', points, q_yaw90,
                              (0.0, 0.0, 0.0))
    (f, t) = s.total_wrench
    assert f == pytest.approx((0.0, -1.0, 4.0))           # world x -> link -y after a 90 deg yaw
    assert t == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)  # the two torques cancel
    assert s.depths == (0.001, 0.002) and s.collision2_name == 'ground_plane::link::collision'


def test_topic_names_composed_as_upstream():
    from my_gurdy_description.gazebo.more_plugins import ns_join
    assert ns_join('', 'imu') == '/imu'                        # NodeHandle("") + relative
    assert ns_join('crawler', 'odom') == '/crawler/odom'
    assert ns_join('/gurdy/', 'footM1/contacts') == '/gurdy/footM1/contacts'
    assert ns_join('gurdy', '/default_imu') == '/default_imu'  # an absolute name stays
