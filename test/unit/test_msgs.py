"""The message packages under msgs/ are field-identical to upstream (no roscore needed).

gazebo_msgs (gazebo_ros_pkgs noetic-devel), controller_manager_msgs (ros_control noetic-devel) and
control_msgs (1.5) are built by catkin in build/ws; a client written against the real packages
must interoperate with ours, so names, field names, field types, constants and md5sums must match.
The upstream md5sums below were taken from code generated from the upstream packages.
control_toolbox.cfg.ParametersConfig is control_toolbox's PID dynamic_reconfigure config.
"""
import importlib

import pytest

# (package, type) -> [(field, type), ...] as in the upstream .msg/.srv files, in order.
MSG_FIELDS = {
    ("gazebo_msgs", "ModelState"): [
        ("model_name", "string"), ("pose", "geometry_msgs/Pose"),
        ("twist", "geometry_msgs/Twist"), ("reference_frame", "string")],
    ("gazebo_msgs", "ModelStates"): [
        ("name", "string[]"), ("pose", "geometry_msgs/Pose[]"), ("twist", "geometry_msgs/Twist[]")],
    ("gazebo_msgs", "LinkState"): [
        ("link_name", "string"), ("pose", "geometry_msgs/Pose"),
        ("twist", "geometry_msgs/Twist"), ("reference_frame", "string")],
    ("gazebo_msgs", "LinkStates"): [
        ("name", "string[]"), ("pose", "geometry_msgs/Pose[]"), ("twist", "geometry_msgs/Twist[]")],
    ("gazebo_msgs", "ContactState"): [
        ("info", "string"), ("collision1_name", "string"), ("collision2_name", "string"),
        ("wrenches", "geometry_msgs/Wrench[]"), ("total_wrench", "geometry_msgs/Wrench"),
        ("contact_positions", "geometry_msgs/Vector3[]"),
        ("contact_normals", "geometry_msgs/Vector3[]"), ("depths", "float64[]")],
    ("gazebo_msgs", "ContactsState"): [
        ("header", "std_msgs/Header"), ("states", "gazebo_msgs/ContactState[]")],
    ("gazebo_msgs", "ODEPhysics"): [
        ("auto_disable_bodies", "bool"), ("sor_pgs_precon_iters", "uint32"),
        ("sor_pgs_iters", "uint32"), ("sor_pgs_w", "float64"), ("sor_pgs_rms_error_tol", "float64"),
        ("contact_surface_layer", "float64"), ("contact_max_correcting_vel", "float64"),
        ("cfm", "float64"), ("erp", "float64"), ("max_contacts", "uint32")],
    ("gazebo_msgs", "ODEJointProperties"): [
        ("damping", "float64[]"), ("hiStop", "float64[]"), ("loStop", "float64[]"),
        ("erp", "float64[]"), ("cfm", "float64[]"), ("stop_erp", "float64[]"),
        ("stop_cfm", "float64[]"), ("fudge_factor", "float64[]"), ("fmax", "float64[]"),
        ("vel", "float64[]")],
    ("gazebo_msgs", "WorldState"): [
        ("header", "std_msgs/Header"), ("name", "string[]"), ("pose", "geometry_msgs/Pose[]"),
        ("twist", "geometry_msgs/Twist[]"), ("wrench", "geometry_msgs/Wrench[]")],
    ("gazebo_msgs", "PerformanceMetrics"): [
        ("header", "std_msgs/Header"), ("real_time_factor", "float64"),
        ("sensors", "gazebo_msgs/SensorPerformanceMetric[]")],
    ("gazebo_msgs", "SensorPerformanceMetric"): [
        ("name", "string"), ("sim_update_rate", "float64"), ("real_update_rate", "float64"),
        ("fps", "float64")],
    ("controller_manager_msgs", "ControllerState"): [
        ("name", "string"), ("state", "string"), ("type", "string"),
        ("claimed_resources", "controller_manager_msgs/HardwareInterfaceResources[]")],
    ("controller_manager_msgs", "HardwareInterfaceResources"): [
        ("hardware_interface", "string"), ("resources", "string[]")],
    ("controller_manager_msgs", "ControllerStatistics"): [
        ("name", "string"), ("type", "string"), ("timestamp", "time"), ("running", "bool"),
        ("max_time", "duration"), ("mean_time", "duration"), ("variance_time", "duration"),
        ("num_control_loop_overruns", "int32"), ("time_last_control_loop_overrun", "time")],
    ("controller_manager_msgs", "ControllersStatistics"): [
        ("header", "std_msgs/Header"),
        ("controller", "controller_manager_msgs/ControllerStatistics[]")],
    ("control_msgs", "JointControllerState"): [
        ("header", "std_msgs/Header"), ("set_point", "float64"), ("process_value", "float64"),
        ("process_value_dot", "float64"), ("error", "float64"), ("time_step", "float64"),
        ("command", "float64"), ("p", "float64"), ("i", "float64"), ("d", "float64"),
        ("i_clamp", "float64"), ("antiwindup", "bool")],
    ("control_msgs", "PidState"): [
        ("header", "std_msgs/Header"), ("timestep", "duration"), ("error", "float64"),
        ("error_dot", "float64"), ("p_error", "float64"), ("i_error", "float64"),
        ("d_error", "float64"), ("p_term", "float64"), ("i_term", "float64"),
        ("d_term", "float64"), ("i_max", "float64"), ("i_min", "float64"), ("output", "float64")],
    ("control_msgs", "JointTolerance"): [
        ("name", "string"), ("position", "float64"), ("velocity", "float64"),
        ("acceleration", "float64")],
    ("control_msgs", "JointTrajectoryControllerState"): [
        ("header", "std_msgs/Header"), ("joint_names", "string[]"),
        ("desired", "trajectory_msgs/JointTrajectoryPoint"),
        ("actual", "trajectory_msgs/JointTrajectoryPoint"),
        ("error", "trajectory_msgs/JointTrajectoryPoint")],
    ("control_msgs", "GripperCommand"): [("position", "float64"), ("max_effort", "float64")],
}

# (package, service) -> (request fields, response fields)
SRV_FIELDS = {
    ("gazebo_msgs", "SpawnModel"): (
        [("model_name", "string"), ("model_xml", "string"), ("robot_namespace", "string"),
         ("initial_pose", "geometry_msgs/Pose"), ("reference_frame", "string")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "DeleteModel"): (
        [("model_name", "string")], [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "DeleteLight"): (
        [("light_name", "string")], [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "GetModelState"): (
        [("model_name", "string"), ("relative_entity_name", "string")],
        [("header", "std_msgs/Header"), ("pose", "geometry_msgs/Pose"),
         ("twist", "geometry_msgs/Twist"), ("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "SetModelState"): (
        [("model_state", "gazebo_msgs/ModelState")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "SetModelConfiguration"): (
        [("model_name", "string"), ("urdf_param_name", "string"), ("joint_names", "string[]"),
         ("joint_positions", "float64[]")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "GetModelProperties"): (
        [("model_name", "string")],
        [("parent_model_name", "string"), ("canonical_body_name", "string"),
         ("body_names", "string[]"), ("geom_names", "string[]"), ("joint_names", "string[]"),
         ("child_model_names", "string[]"), ("is_static", "bool"), ("success", "bool"),
         ("status_message", "string")]),
    ("gazebo_msgs", "GetWorldProperties"): (
        [], [("sim_time", "float64"), ("model_names", "string[]"), ("rendering_enabled", "bool"),
             ("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "GetLinkState"): (
        [("link_name", "string"), ("reference_frame", "string")],
        [("link_state", "gazebo_msgs/LinkState"), ("success", "bool"),
         ("status_message", "string")]),
    ("gazebo_msgs", "SetLinkState"): (
        [("link_state", "gazebo_msgs/LinkState")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "GetPhysicsProperties"): (
        [], [("time_step", "float64"), ("pause", "bool"), ("max_update_rate", "float64"),
             ("gravity", "geometry_msgs/Vector3"), ("ode_config", "gazebo_msgs/ODEPhysics"),
             ("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "SetPhysicsProperties"): (
        [("time_step", "float64"), ("max_update_rate", "float64"),
         ("gravity", "geometry_msgs/Vector3"), ("ode_config", "gazebo_msgs/ODEPhysics")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "GetJointProperties"): (
        [("joint_name", "string")],
        [("type", "uint8"), ("damping", "float64[]"), ("position", "float64[]"),
         ("rate", "float64[]"), ("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "ApplyBodyWrench"): (
        [("body_name", "string"), ("reference_frame", "string"),
         ("reference_point", "geometry_msgs/Point"), ("wrench", "geometry_msgs/Wrench"),
         ("start_time", "time"), ("duration", "duration")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "ApplyJointEffort"): (
        [("joint_name", "string"), ("effort", "float64"), ("start_time", "time"),
         ("duration", "duration")],
        [("success", "bool"), ("status_message", "string")]),
    ("gazebo_msgs", "BodyRequest"): ([("body_name", "string")], []),
    ("gazebo_msgs", "JointRequest"): ([("joint_name", "string")], []),
    ("controller_manager_msgs", "ListControllers"): (
        [], [("controller", "controller_manager_msgs/ControllerState[]")]),
    ("controller_manager_msgs", "ListControllerTypes"): (
        [], [("types", "string[]"), ("base_classes", "string[]")]),
    ("controller_manager_msgs", "LoadController"): ([("name", "string")], [("ok", "bool")]),
    ("controller_manager_msgs", "UnloadController"): ([("name", "string")], [("ok", "bool")]),
    ("controller_manager_msgs", "ReloadControllerLibraries"): (
        [("force_kill", "bool")], [("ok", "bool")]),
    ("controller_manager_msgs", "SwitchController"): (
        [("start_controllers", "string[]"), ("stop_controllers", "string[]"),
         ("strictness", "int32"), ("start_asap", "bool"), ("timeout", "float64")],
        [("ok", "bool")]),
    ("control_msgs", "QueryTrajectoryState"): (
        [("time", "time")],
        [("name", "string[]"), ("position", "float64[]"), ("velocity", "float64[]"),
         ("acceleration", "float64[]")]),
    ("control_msgs", "QueryCalibrationState"): ([], [("is_calibrated", "bool")]),
}

# md5sums of the upstream definitions (what a real Gazebo / ros_control peer announces).
UPSTREAM_MSG_MD5 = {
    "gazebo_msgs/ModelState": "9330fd35f2fcd82d457e54bd54e10593",
    "gazebo_msgs/ModelStates": "48c080191eb15c41858319b4d8a609c2",
    "gazebo_msgs/LinkState": "0818ebbf28ce3a08d48ab1eaa7309ebe",
    "gazebo_msgs/LinkStates": "48c080191eb15c41858319b4d8a609c2",
    "gazebo_msgs/ContactState": "48c0ffb054b8c444f870cecea1ee50d9",
    "gazebo_msgs/ContactsState": "acbcb1601a8e525bf72509f18e6f668d",
    "gazebo_msgs/ODEPhysics": "667d56ddbd547918c32d1934503dc335",
    "gazebo_msgs/ODEJointProperties": "1b744c32a920af979f53afe2f9c3511f",
    "gazebo_msgs/WorldState": "de1a9de3ab7ba97ac0e9ec01a4eb481e",
    "gazebo_msgs/PerformanceMetrics": "884f71fd5037b886ec5e126b83c4425a",
    "gazebo_msgs/SensorPerformanceMetric": "01762ded18cfe9ebc7c8222667c99547",
    "controller_manager_msgs/ControllerState": "aeb6b261d97793ab74099a3740245272",
    "controller_manager_msgs/ControllerStatistics": "697780c372c8d8597a1436d0e2ad3ba8",
    "controller_manager_msgs/ControllersStatistics": "a154c347736773e3700d1719105df29d",
    "controller_manager_msgs/HardwareInterfaceResources": "f25b55cbf1d1f76e82e5ec9e83f76258",
    "control_msgs/JointControllerState": "987ad85e4756f3aef7f1e5e7fe0595d1",
    "control_msgs/PidState": "b138ec00e886c10e73f27e8712252ea6",
    "control_msgs/JointTolerance": "f544fe9c16cf04547e135dd6063ff5be",
    "control_msgs/JointTrajectoryControllerState": "10817c60c2486ef6b33e97dcd87f4474",
    "control_msgs/JointJog": "1685da700c8c2e1254afc92a5fb89c96",
    "control_msgs/GripperCommand": "680acaff79486f017132a7f198d40f08",
    "control_msgs/FollowJointTrajectoryGoal": "69636787b6ecbde4d61d711979bc7ecb",
    "control_msgs/FollowJointTrajectoryResult": "493383b18409bfb604b4e26c676401d2",
    "control_msgs/FollowJointTrajectoryFeedback": "10817c60c2486ef6b33e97dcd87f4474",
    "control_msgs/GripperCommandAction": "950b2a6ebe831f5d4f4ceaba3d8be01e",
    "control_msgs/PointHeadAction": "7252920f1243de1b741f14f214125371",
    "control_msgs/SingleJointPositionAction": "c4a786b7d53e5d0983decf967a5a779e",
    "control_msgs/JointTrajectoryAction": "a04ba3ee8f6a2d0985a6aeaf23d9d7ad",
}

UPSTREAM_SRV_MD5 = {
    "gazebo_msgs/SpawnModel": "9ed9c82c96abe1a00c3e8cdaeee24413",
    "gazebo_msgs/DeleteModel": "9ce56b4e9e54616de25d796dc972a262",
    "gazebo_msgs/DeleteLight": "ae11ea8100d536d5b92c2b5917abf912",
    "gazebo_msgs/GetModelState": "4c515e936d3319c9610c559c60bfc3d4",
    "gazebo_msgs/SetModelState": "5b3ab0281d4f5445def017e3a2e4a07b",
    "gazebo_msgs/SetModelConfiguration": "10e3139d3b669c40afc057d38956fff7",
    "gazebo_msgs/GetModelProperties": "5717f7bd34ed990fa80e28b3015027a3",
    "gazebo_msgs/GetWorldProperties": "36bb0f2eccf4d8be971410c22818ba3f",
    "gazebo_msgs/GetLinkState": "09d6c98cce97b35f7ab9bd70300657ab",
    "gazebo_msgs/SetLinkState": "8a5146eb66ae4d26b0860b08f3f271be",
    "gazebo_msgs/GetLinkProperties": "0e06a70386d0ee3fb880c02f23fcd821",
    "gazebo_msgs/SetLinkProperties": "d534ce1b36ee99de0ffa806c3a6348f0",
    "gazebo_msgs/GetJointProperties": "7b30be900f50aa21efec4a0ec92d91c9",
    "gazebo_msgs/SetJointProperties": "15a76e921b1410c698d82782ea5fa370",
    "gazebo_msgs/GetPhysicsProperties": "575a5e74786981b7df2e3afc567693a6",
    "gazebo_msgs/SetPhysicsProperties": "97e2057080558ce4730434b5fae75c91",
    "gazebo_msgs/ApplyBodyWrench": "585b9f9618aa0581b207e2f2d90866bc",
    "gazebo_msgs/ApplyJointEffort": "c0039811b8cc919490b3cff748cdf46b",
    "gazebo_msgs/BodyRequest": "5eade9afe7f232d78005bd0cafeab755",
    "gazebo_msgs/JointRequest": "0be1351618e1dc030eb7959d9a4902de",
    "gazebo_msgs/SetJointTrajectory": "88f5c10979e3f9649d5ae87a3b12aa65",
    "gazebo_msgs/GetLightProperties": "df2cef87e13e2e6990e81e8aaa454c19",
    "gazebo_msgs/SetLightProperties": "e6f13430c57278bb364aca53a1bf5ebf",
    "controller_manager_msgs/ListControllers": "1341feb2e63fa791f855565d0da950d8",
    "controller_manager_msgs/ListControllerTypes": "c1d4cd11aefa9f97ba4aeb5b33987f4e",
    "controller_manager_msgs/LoadController": "647e5c54b8d6468952d8d31f1efe96c0",
    "controller_manager_msgs/UnloadController": "647e5c54b8d6468952d8d31f1efe96c0",
    "controller_manager_msgs/ReloadControllerLibraries": "40e8c411fd1797d2e2c486018f846040",
    "controller_manager_msgs/SwitchController": "b29a7abc673b2c54c14b54e50f8d06a5",
    "control_msgs/QueryTrajectoryState": "ec93cdecbd8062d761aa52b7c90cd44b",
}


def _msg_class(pkg, name):
    return getattr(importlib.import_module(pkg + ".msg"), name)


def _srv_class(pkg, name):
    return getattr(importlib.import_module(pkg + ".srv"), name)


def _fields(cls):
    return list(zip(cls.__slots__, cls._slot_types))


def test_the_courses_imports():
    from gazebo_msgs.srv import (  # noqa: F401
        SpawnModel, DeleteModel, GetModelState, SetModelState, SetModelConfiguration)
    from gazebo_msgs.msg import ModelStates, ModelState  # noqa: F401
    from controller_manager_msgs.srv import (  # noqa: F401
        ListControllers, SwitchController, LoadController, UnloadController, ListControllerTypes)
    from control_msgs.msg import JointControllerState  # noqa: F401
    from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal  # noqa: F401


@pytest.mark.parametrize("key", sorted(MSG_FIELDS), ids="/".join)
def test_message_fields_match_upstream(key):
    cls = _msg_class(*key)
    assert cls._type == "/".join(key)
    assert _fields(cls) == MSG_FIELDS[key]


@pytest.mark.parametrize("key", sorted(SRV_FIELDS), ids="/".join)
def test_service_fields_match_upstream(key):
    srv = _srv_class(*key)
    assert srv._type == "/".join(key)
    request, response = SRV_FIELDS[key]
    assert _fields(srv._request_class) == request
    assert _fields(srv._response_class) == response


@pytest.mark.parametrize("name", sorted(UPSTREAM_MSG_MD5))
def test_message_md5_matches_upstream(name):
    pkg, typ = name.split("/")
    assert _msg_class(pkg, typ)._md5sum == UPSTREAM_MSG_MD5[name]


@pytest.mark.parametrize("name", sorted(UPSTREAM_SRV_MD5))
def test_service_md5_matches_upstream(name):
    pkg, typ = name.split("/")
    assert _srv_class(pkg, typ)._md5sum == UPSTREAM_SRV_MD5[name]


def test_the_md5sums_the_brief_names():
    from gazebo_msgs.msg import ModelState, ModelStates
    from control_msgs.msg import JointControllerState
    assert ModelState._md5sum == "9330fd35f2fcd82d457e54bd54e10593"
    assert ModelStates._md5sum == "48c080191eb15c41858319b4d8a609c2"
    assert JointControllerState._md5sum == "987ad85e4756f3aef7f1e5e7fe0595d1"


def test_switch_controller_constants():
    from controller_manager_msgs.srv import SwitchController, SwitchControllerRequest
    assert SwitchControllerRequest.BEST_EFFORT == 1
    assert SwitchControllerRequest.STRICT == 2
    req = SwitchController._request_class(start_controllers=["a"], strictness=2)
    assert (req.stop_controllers, req.start_asap, req.timeout) == ([], False, 0.0)


def test_constants_of_gazebo_and_control_msgs():
    from gazebo_msgs.srv import GetJointPropertiesResponse as R
    assert (R.REVOLUTE, R.CONTINUOUS, R.PRISMATIC, R.FIXED, R.BALL, R.UNIVERSAL) == (0, 1, 2, 3, 4, 5)
    from control_msgs.msg import FollowJointTrajectoryResult as F
    assert (F.SUCCESSFUL, F.INVALID_GOAL, F.INVALID_JOINTS, F.OLD_HEADER_TIMESTAMP,
            F.PATH_TOLERANCE_VIOLATED, F.GOAL_TOLERANCE_VIOLATED) == (0, -1, -2, -3, -4, -5)


def test_messages_round_trip_through_serialization():
    from io import BytesIO
    from gazebo_msgs.msg import ModelStates
    from geometry_msgs.msg import Pose, Twist
    msg = ModelStates(name=["ground_plane", "gurdy"], pose=[Pose(), Pose()], twist=[Twist(), Twist()])
    msg.pose[1].position.z = 0.2
    buf = BytesIO()
    msg.serialize(buf)
    back = ModelStates().deserialize(buf.getvalue())
    assert back.name == ["ground_plane", "gurdy"] and back.pose[1].position.z == 0.2


# control_toolbox cfg/Parameters.cfg (noetic-devel): name -> (type, default, min, max, level)
PID_PARAMS = {
    "p": ("double", 10.0, -100000.0, 100000.0, 1),
    "i": ("double", 0.1, -1000.0, 1000.0, 1),
    "d": ("double", 1.0, -1000.0, 1000.0, 1),
    "i_clamp_min": ("double", -10.0, -1000.0, 0.0, 1),
    "i_clamp_max": ("double", 10.0, 0.0, 1000.0, 1),
    "antiwindup": ("bool", False, False, True, 1),
}


def test_pid_dynamic_reconfigure_config_is_control_toolboxs():
    from control_toolbox.cfg import ParametersConfig as cfg
    assert list(cfg.defaults) == list(PID_PARAMS)
    for name, (typ, default, lo, hi, level) in PID_PARAMS.items():
        assert (cfg.type[name], cfg.defaults[name], cfg.min[name], cfg.max[name], cfg.level[name]) \
            == (typ, default, lo, hi, level), name
    assert cfg.all_level == 1
    described = [p["name"] for p in cfg.config_description["parameters"]]
    assert described == list(PID_PARAMS)


def test_pid_config_works_with_dynamic_reconfigure_encoding():
    """What dynamic_reconfigure.server.Server does with the module, without a ROS master."""
    from dynamic_reconfigure import encoding
    from control_toolbox.cfg import ParametersConfig as cfg
    desc = encoding.encode_description(cfg)
    assert [p.name for p in desc.groups[0].parameters] == list(PID_PARAMS)
    config = encoding.encode_config(dict(cfg.defaults, p=5.0))
    assert encoding.decode_config(config)["p"] == 5.0
