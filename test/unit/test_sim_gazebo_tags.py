"""gazebo_tags (on the description reader's records): surface tags, plugins (ros_control, IMU, p3d,
camera) and the warnings list."""

import pytest

from my_gurdy_description.description.namespaces import with_robot_namespace
from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sim.gazebo_tags import parse_gazebo_tags

from repo_paths import COURSE_FIXTURE

COURSE = COURSE_FIXTURE


def tags_of(xml, model='m', namespace=None):
    return parse_gazebo_tags(parse_urdf(xml), model, namespace)


def robot(*body):
    return ('<robot name="r"><link name="a"/><link name="b"/>'
            '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>%s</robot>'
            % ''.join(body))


@pytest.fixture(scope='module')
def course():
    with open(COURSE, 'rb') as f:
        return tags_of(f.read(), 'gurdy')


def test_course_surfaces(course):
    foot = course.links['footM2_link']
    assert (foot.kp, foot.kd, foot.mu1, foot.mu2, foot.material) == (1000.0, 1000.0, 10.0, 10.0,
                                                                    'Gazebo/Red')
    head = course.links['head_link']
    assert (head.mu1, head.mu2, head.kp, head.kd) == (10.0, 10.0, None, None)
    assert course.link('upperlegM1_link').mu1 is None      # no tags: Gazebo defaults apply


def test_course_control_plugin(course):
    c = course.control
    assert (c.name, c.robot_namespace, c.robot_param, c.control_period) == (
        'gazebo_ros_control', '/gurdy', 'robot_description', None)


def test_course_imu_plugin(course):
    (imu,) = course.imus
    assert (imu.robot_namespace, imu.topic_name, imu.service_name, imu.body_name,
            imu.frame_name, imu.gaussian_noise, imu.update_rate, imu.rpy_offset, imu.rep145) == (
        '/gurdy', 'imu/data', 'imu/service', 'base_link', 'base_link', 0.0, 10.0,
        (0.0, 0.0, 0.0), False)


def test_course_tags_need_no_warning(course):
    # its IMU's <gaussianNoise> twice with one value, <rpyOffsets> (read as <rpyOffset>) and
    # <alwaysOn> (model plugins are always on) are all taken as Gazebo users mean them
    assert course.warnings == []


def test_control_defaults_and_namespace_override():
    xml = robot('<gazebo><plugin name="c" filename="libgazebo_ros_control.so">'
                '<controlPeriod>0.002</controlPeriod></plugin></gazebo>')
    tags = tags_of(xml, 'mymodel')
    assert tags.control.robot_namespace == 'mymodel'          # default: the model name
    assert tags.control.control_period == 0.002
    assert tags_of(xml, 'mymodel', '/other').control.robot_namespace == '/other'


def test_imu_needs_body_name():
    xml = robot('<gazebo><plugin name="i" filename="libgazebo_ros_imu.so">'
                '<topicName>imu</topicName></plugin></gazebo>')
    with pytest.raises(GurdyError, match='<bodyName> is required'):
        tags_of(xml)


def test_imu_values_and_defaults():
    xml = robot('<gazebo><plugin name="i" filename="libgazebo_ros_imu.so"><bodyName>b</bodyName>'
                '<rpyOffset>0.1 0.2 0.3</rpyOffset><gaussianNoise>0.01</gaussianNoise>'
                '</plugin></gazebo>')
    (imu,) = tags_of(xml).imus
    assert imu.frame_name == 'b' and imu.update_rate == 0.0
    assert imu.rpy_offset == (0.1, 0.2, 0.3) and imu.gaussian_noise == 0.01
    assert imu.topic_name == '/default_imu' and imu.robot_namespace == ''


def test_imu_sensor_variant_is_rep145():
    xml = robot('<gazebo reference="b"><sensor type="imu" name="s"><plugin name="p" '
                'filename="libgazebo_ros_imu_sensor.so"><topicName>imu</topicName>'
                '<updateRateHZ>50</updateRateHZ></plugin></sensor></gazebo>')
    (imu,) = tags_of(xml).imus
    assert imu.rep145 and imu.body_name == 'b' and imu.update_rate == 50.0


def test_p3d_and_camera_are_recorded():
    xml = robot(
        '<gazebo><plugin name="p" filename="libgazebo_ros_p3d.so"><bodyName>a</bodyName>'
        '<topicName>odom</topicName><updateRate>30</updateRate><xyzOffsets>0 0 1</xyzOffsets>'
        '</plugin></gazebo>',
        '<gazebo reference="b"><sensor type="camera" name="cam"><update_rate>15</update_rate>'
        '<camera><horizontal_fov>1.2</horizontal_fov><image><width>64</width><height>48'
        '</height></image><clip><near>0.02</near><far>30</far></clip></camera>'
        '<plugin name="cp" filename="libgazebo_ros_camera.so"><cameraName>cam1</cameraName>'
        '<frameName>b</frameName></plugin></sensor></gazebo>')
    tags = tags_of(xml)
    (p3d,) = tags.p3ds
    assert (p3d.body_name, p3d.topic_name, p3d.update_rate, p3d.xyz_offset) == (
        'a', 'odom', 30.0, (0.0, 0.0, 1.0))
    (cam,) = tags.cameras
    assert (cam.link, cam.update_rate, cam.horizontal_fov, cam.width, cam.height, cam.near,
            cam.far, cam.camera_name, cam.image_topic_name) == (
        'b', 15.0, 1.2, 64, 48, 0.02, 30.0, 'cam1', 'image_raw')
    assert cam.camera_info_topic == '/cam1/camera_info' and cam.intrinsics().width == 64


def test_unknown_things_are_warned_not_dropped():
    xml = robot('<gazebo reference="a"><mu1>0.5</mu1><maxVel>0.1</maxVel><minDepth>0.001'
                '</minDepth><sparkle>yes</sparkle></gazebo>',
                '<gazebo reference="b"><sparkle>no</sparkle></gazebo>',
                '<gazebo reference="j"><stopCfm>0.1</stopCfm></gazebo>',
                '<gazebo reference="nothing"><mu1>1</mu1></gazebo>',
                '<gazebo><static>true</static></gazebo>',
                '<gazebo><plugin name="x" filename="libfancy.so"><a>1</a></plugin></gazebo>')
    tags = tags_of(xml)
    assert tags.links['a'].mu1 == 0.5 and tags.links['a'].max_vel == 0.1
    assert tags.links['a'].extra == {'sparkle': 'yes'}
    assert tags.joint_tags == {'j': {'stopCfm': '0.1'}}
    assert tags.other_plugins == [('x', 'libfancy.so', {'a': '1'})]
    assert tags.warnings == [
        '<gazebo reference><maxVel> is recorded but not applied: no pybullet equivalent '
        '(contact correction velocity is not capped per surface)',
        '<gazebo reference><minDepth> is recorded but not applied: no pybullet equivalent '
        '(contact correction starts at zero depth)',
        '<gazebo reference><sparkle> is not supported (ignored)',     # once for two links
        '<gazebo reference="joint"><stopCfm> is recorded but not applied',
        '<gazebo reference="nothing">: no link or joint of that name (ignored)',
        '<gazebo><static> is not supported (ignored)',
        'plugin libfancy.so is not run here (ignored); Gazebo would load it and run its own code',
    ]


def test_bad_values_are_errors():
    with pytest.raises(GurdyError, match=r'<mu1>: expected a number'):
        tags_of(robot('<gazebo reference="a"><mu1>lots</mu1></gazebo>'))
    with pytest.raises(GurdyError, match=r'<selfCollide>: expected true/false'):
        tags_of(robot('<gazebo reference="a"><selfCollide>maybe</selfCollide></gazebo>'))


def test_robot_namespace_goes_to_the_plugins_without_one_camera_included():
    # gazebo_ros_api_plugin.cpp walkChildAddRobotNamespace: a plugin's own namespace is kept
    xml = robot('<gazebo><plugin name="c" filename="libgazebo_ros_control.so"><robotNamespace>/a'
                '</robotNamespace></plugin></gazebo>',
                '<gazebo reference="b"><sensor type="camera" name="cam"><plugin name="cp" '
                'filename="libgazebo_ros_camera.so"><cameraName>camera</cameraName></plugin>'
                '</sensor></gazebo>')
    tags = tags_of(xml, namespace='/other')
    assert tags.control.robot_namespace == '/a'
    assert tags.cameras[0].image_topic == '/other/camera/image_raw'
    assert tags_of(xml).cameras[0].image_topic == '/camera/image_raw'


def test_a_description_rewritten_into_another_namespace():
    xml = robot('<gazebo><plugin name="c" filename="libgazebo_ros_control.so"><robotNamespace>/a'
                '</robotNamespace></plugin></gazebo>',
                '<gazebo reference="b"><sensor type="camera" name="cam"><plugin name="cp" '
                'filename="libgazebo_ros_camera.so"><cameraName>camera</cameraName></plugin>'
                '</sensor></gazebo>')
    tags = tags_of(with_robot_namespace(xml, '/r2'))
    assert tags.control.robot_namespace == '/r2'
    assert tags.cameras[0].image_topic == '/r2/camera/image_raw'


def test_joint_dynamics_tags_are_applied_as_sdformat_reads_them():
    tags = tags_of(robot('<gazebo reference="j"><implicitSpringDamper>yes</implicitSpringDamper>'
                         '<springStiffness>2.5</springStiffness><springReference>0.3'
                         '</springReference><provideFeedback>true</provideFeedback></gazebo>',
                         '<gazebo reference="a"><implicitSpringDamper>true'
                         '</implicitSpringDamper></gazebo>'))
    j = tags.joint('j')
    assert (j.implicit_spring_damper, j.spring_stiffness, j.spring_reference) == (True, 2.5, 0.3)
    assert tags.joint('other').implicit_spring_damper is None
    assert tags.warnings == [
        '<gazebo reference="joint"><provideFeedback> is recorded but not applied',
        '<gazebo reference><implicitSpringDamper> is recorded but not applied: a joint tag '
        '(sdformat applies it in <gazebo reference="joint"> only)']
    old = tags_of(robot('<gazebo reference="j"><cfmDamping>1</cfmDamping></gazebo>'))
    assert old.joint('j').implicit_spring_damper is True
    assert 'deprecated' in old.warnings[0]
    with pytest.raises(GurdyError, match='springStiffness'):
        tags_of(robot('<gazebo reference="j"><springStiffness>-1</springStiffness></gazebo>'))
