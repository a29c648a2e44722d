"""Bad input for the reliability run (bench/soak.py): every /gazebo and controller_manager service
and every command topic, with NaN, inf, huge finite values, wrong lengths and unknown or illegal
names. Each case is (what, call) where call() returns the service's success / ok (None for a
topic, which has no answer); a case passes when nothing was reported done that was not done.

The generic pass fills a service's request from its message definition (model, link and joint
names of the live Gurdy where the field names ask for them, so that only the value under test is
wrong) and puts each non-finite or huge value into each float field in turn: it covers services
added later without a line here. NaN and inf must be refused; a huge finite value may also be
taken where it harms nothing (a switch timeout of 1e300 s), which the run's closing check (Gurdy
where it was, its controllers running) judges.
"""
import copy
import math

BAD_FLOATS = (('NaN', math.nan), ('inf', math.inf), ('-inf', -math.inf), ('1e300', 1e300))
HUGE = '1e300'      # a finite value: refused, or accepted when it harms nothing (a timeout)
# A float32 field cannot carry 1e300 (the client cannot serialise it): its huge value is 3e38.
BAD_FLOATS32 = BAD_FLOATS[:3] + (('3e38', 3e38),)
BAD_NAMES = ('no_such_thing', 'bad name!', '')
# Services with no request fields (pause, reset, lists) change or tell the world by design.
NO_INPUT = ('std_srvs/Empty', 'gazebo_msgs/GetWorldProperties',
            'controller_manager_msgs/ListControllers', 'controller_manager_msgs/ListControllerTypes')


def _ok(resp):
    for field in ('success', 'ok'):
        if hasattr(resp, field):
            return bool(getattr(resp, field))
    return None


def _call(proxy, req):
    import rospy
    try:
        return _ok(proxy(req))
    except rospy.ServiceException:
        return False          # refused by the server (e.g. a request it cannot deserialise)


# ------------------------------------------------------------------------- the generic pass
def _float_paths(msg, prefix=()):
    """(path, type) of every float in a message instance: a path is a tuple of slot names and
    indices, the type 'float64' or 'float32'."""
    paths = []
    for slot, kind in zip(msg.__slots__, msg._slot_types):
        value = getattr(msg, slot)
        base = kind.split('[')[0]
        if base in ('float64', 'float32'):
            if kind.endswith(']'):
                paths += [(prefix + (slot, k), base) for k in range(len(value))]
            else:
                paths.append((prefix + (slot,), base))
        elif hasattr(value, '__slots__'):
            paths += _float_paths(value, prefix + (slot,))
        elif isinstance(value, list) and value and hasattr(value[0], '__slots__'):
            for k, item in enumerate(value):
                paths += _float_paths(item, prefix + (slot, k))
    return paths


def _set(msg, path, value):
    target = msg
    for part in path[:-1]:
        target = target[part] if isinstance(part, int) else getattr(target, part)
    last = path[-1]
    if isinstance(last, int):
        target[last] = value
    else:
        setattr(target, last, value)


def fill_request(req, world):
    """A plausible request: names of the live robot where the field names ask for them."""
    for slot, kind in zip(req.__slots__, req._slot_types):
        value = getattr(req, slot)
        if kind == 'string':
            if slot.endswith('model_name'):
                setattr(req, slot, world['model'])
            elif slot in ('body_name', 'link_name'):
                setattr(req, slot, '%s::%s' % (world['model'], world['root_link']))
            elif slot == 'joint_name':
                setattr(req, slot, world['joints'][0])
        elif kind == 'string[]' and slot == 'joint_names':
            setattr(req, slot, list(world['joints'][:1]))
        elif kind == 'float64[]' and slot == 'joint_positions':
            setattr(req, slot, [world['positions'][0]])
        elif hasattr(value, '__slots__'):
            if hasattr(value, 'model_name') or hasattr(value, 'link_name'):
                fill_request(value, world)
            if hasattr(value, 'orientation') and hasattr(value.orientation, 'w'):
                value.orientation.w = 1.0
            if hasattr(value, 'pose') and hasattr(value.pose, 'orientation'):
                value.pose.orientation.w = 1.0
                value.pose.position.z = world['z']
    return req


def generic_cases(services, world):
    """(what, call) for every float field of every service with input, each bad value."""
    import rospy
    import roslib.message
    cases = []
    for name, kind in services:
        if kind in NO_INPUT:
            continue
        cls = roslib.message.get_service_class(kind)
        if cls is None:
            continue
        base = fill_request(cls._request_class(), world)
        proxy = rospy.ServiceProxy(name, cls)
        for path, ftype in _float_paths(base):
            for label, value in (BAD_FLOATS32 if ftype == 'float32' else BAD_FLOATS):
                req = copy.deepcopy(base)
                _set(req, path, value)
                what = '%s %s=%s' % (name, '.'.join(str(p) for p in path), label)
                cases.append((what, lambda proxy=proxy, req=req: _call(proxy, req)))
    return cases


# ------------------------------------------------------------------ names, lengths, conflicts
def named_cases(world, xml):
    """Unknown / illegal names, wrong lengths, duplicates, out-of-range values, by hand."""
    import rospy
    from controller_manager_msgs import srv as cm
    from gazebo_msgs import msg as gmsg, srv as gsrv
    g = world['model']
    ns = world['namespace']
    joint = world['joints'][0]

    def gz(name, cls):
        return rospy.ServiceProxy('/gazebo/' + name, cls)

    def cmgr(name, cls):
        return rospy.ServiceProxy('%s/controller_manager/%s' % (ns, name), cls)
    spawn, delete = gz('spawn_urdf_model', gsrv.SpawnModel), gz('delete_model', gsrv.DeleteModel)
    get_state = gz('get_model_state', gsrv.GetModelState)
    set_state = gz('set_model_state', gsrv.SetModelState)
    configure = gz('set_model_configuration', gsrv.SetModelConfiguration)
    pose = gmsg.ModelState().pose
    pose.orientation.w = 1.0
    pose.position.x, pose.position.z = 3.0, world['z']
    cases = []

    def add(what, fn):
        cases.append((what, fn))

    for name in ('bad name!', '', 'a::b', 'a/b', g):
        add('spawn_urdf_model model_name=%r' % name,
            lambda name=name: _ok(spawn(name, xml, '', pose, '')))
    for namespace in ('bad ns!', '/1st', 'a-b'):
        add('spawn_urdf_model robot_namespace=%r' % namespace,
            lambda namespace=namespace: _ok(spawn('soak_bad', xml, namespace, pose, '')))
    for text in ('', '<robot', '<robot name="x"/>', '<sdf version="1.6"/>'):
        add('spawn_urdf_model model_xml=%r' % text,
            lambda text=text: _ok(spawn('soak_bad', text, '', pose, '')))
    add('spawn_urdf_model reference_frame=no_such_thing',
        lambda: _ok(spawn('soak_bad', xml, '', pose, 'no_such_thing')))
    far = copy.deepcopy(pose)
    far.position.x = 1e12
    add('spawn_urdf_model initial_pose.position.x=1e12', lambda: _ok(spawn('soak_bad', xml, '',
                                                                            far, '')))
    for name in BAD_NAMES:
        add('delete_model model_name=%r' % name, lambda name=name: _ok(delete(name)))
        add('get_model_state model_name=%r' % name, lambda name=name: _ok(get_state(name, '')))
        if name:
            add('get_model_state relative_entity_name=%r' % name,
                lambda name=name: _ok(get_state(g, name)))
        state = gmsg.ModelState(model_name=name)
        state.pose.orientation.w = 1.0
        add('set_model_state model_name=%r' % name, lambda s=state: _ok(set_state(s)))
        add('set_model_configuration model_name=%r' % name,
            lambda name=name: _ok(configure(name, '', [joint], [0.0])))
        add('set_model_configuration joint_names=[%r]' % name,
            lambda name=name: _ok(configure(g, '', [name], [0.0])))
    frame = gmsg.ModelState(model_name=g, reference_frame='no_such_thing')
    frame.pose.orientation.w = 1.0
    add('set_model_state reference_frame=no_such_thing', lambda: _ok(set_state(frame)))
    add('set_model_configuration positions beyond the limits (100 rad)',
        lambda: _ok(configure(g, '', [joint], [100.0])))
    add('set_model_configuration 1 name, 2 positions',
        lambda: _ok(configure(g, '', [joint], [0.0, 0.0])))
    add('set_model_configuration 2 names, 1 position',
        lambda: _ok(configure(g, '', world['joints'][:2], [0.0])))
    add('set_model_configuration the same joint twice, one beyond its limits',
        lambda: _ok(configure(g, '', [joint, joint], [0.0, 100.0])))
    try:
        from gurdy_msgs.srv import StepPhysics
        step = gz('step_physics', StepPhysics)
        for steps in (0, -1, 2 ** 31 - 1):
            add('step_physics steps=%d (running)' % steps, lambda n=steps: _ok(step(n)))
    except ImportError:
        pass
    load, unload = cmgr('load_controller', cm.LoadController), cmgr('unload_controller',
                                                                      cm.UnloadController)
    switch = cmgr('switch_controller', cm.SwitchController)
    reload = cmgr('reload_controller_libraries', cm.ReloadControllerLibraries)
    running = world['controllers']
    for name in BAD_NAMES + ('/absolute', running[0]):
        add('load_controller name=%r' % name, lambda name=name: _ok(load(name)))
    for name in BAD_NAMES + (running[0],):
        add('unload_controller name=%r' % name, lambda name=name: _ok(unload(name)))
    for name in BAD_NAMES:
        add('switch_controller start=[%r] STRICT' % name,
            lambda name=name: _ok(switch([name], [], 2, False, 0.0)))
        add('switch_controller stop=[%r] STRICT' % name,
            lambda name=name: _ok(switch([], [name], 2, False, 0.0)))
    add('switch_controller start a running controller STRICT',
        lambda: _ok(switch([running[0]], [], 2, False, 0.0)))
    add('switch_controller strictness=7', lambda: _ok(switch(['no_such_thing'], [], 7, False,
                                                             0.0)))
    for label, value in BAD_FLOATS[:3]:
        add('switch_controller timeout=%s' % label,
            lambda value=value: _ok(switch([running[0]], [running[0]], 2, False, value)))
    add('reload_controller_libraries force_kill=false (controllers loaded)',
        lambda: _ok(reload(False)))
    return cases


def physics_cases(world, tmpdir):
    """Finite values that broke the physics when taken, static models moved, names and files
    the loader cannot take: each must be refused (README "Bounds of the services' values")."""
    import os
    import rospy
    from controller_manager_msgs import srv as cm
    from gazebo_msgs import msg as gmsg, srv as gsrv
    g, ns, joint = world['model'], world['namespace'], world['joints'][0]
    cases = []

    def gz(name, cls):
        return rospy.ServiceProxy('/gazebo/' + name, cls)
    joint_props = gz('set_joint_properties', gsrv.SetJointProperties)
    for field, value in (('damping', 1e300), ('damping', 200.0), ('fmax', 1e300), ('vel', 1e300),
                         ('hiStop', 1e300)):
        req = gsrv.SetJointPropertiesRequest(joint_name=joint)
        setattr(req.ode_joint_config, field, [value])
        cases.append(('set_joint_properties %s=[%g]' % (field, value),
                      lambda req=req: _call(joint_props, req)))
    get_physics = gz('get_physics_properties', gsrv.GetPhysicsProperties)
    set_physics = gz('set_physics_properties', gsrv.SetPhysicsProperties)

    def physics(target, field, value):
        """What get_physics_properties returns with one field changed."""
        now = get_physics()
        req = gsrv.SetPhysicsPropertiesRequest(*(getattr(now, f) for f in (
            'time_step', 'max_update_rate', 'gravity', 'ode_config')))
        setattr(target(req), field, value)
        return _call(set_physics, req)
    cases.append(('set_physics_properties gravity.z=-1e300',
                  lambda: physics(lambda r: r.gravity, 'z', -1e300)))
    cases.append(('set_physics_properties time_step=1e-9',
                  lambda: physics(lambda r: r, 'time_step', 1e-9)))
    wrench = gz('apply_body_wrench', gsrv.ApplyBodyWrench)

    def push(force, point=0.0):
        req = gsrv.ApplyBodyWrenchRequest(body_name='%s::%s' % (g, world['root_link']))
        req.wrench.force.z, req.reference_point.y = force, point
        req.duration.secs = 1
        return _call(wrench, req)
    cases.append(('apply_body_wrench force.z=1e300 for 1 s', lambda: push(1e300)))
    cases.append(('apply_body_wrench force.z=1e200 at reference_point.y=1e200 for 1 s',
                  lambda: push(1e200, 1e200)))
    effort = gz('apply_joint_effort', gsrv.ApplyJointEffort)
    req = gsrv.ApplyJointEffortRequest(joint_name=joint, effort=1e300)
    req.duration.secs = 1
    cases.append(('apply_joint_effort effort=1e300 for 1 s', lambda req=req: _call(effort, req)))
    set_state = gz('set_model_state', gsrv.SetModelState)
    ground = gmsg.ModelState(model_name='ground_plane')
    ground.pose.position.z, ground.pose.orientation.w = 1.0, 1.0
    cases.append(('set_model_state ground_plane z=1', lambda: _call(set_state, ground)))
    spawn = gz('spawn_urdf_model', gsrv.SpawnModel)
    pose = gmsg.ModelState().pose
    pose.orientation.w, pose.position.x, pose.position.z = 1.0, 3.0, 1.0

    def spawned(name, text):
        return lambda: _call(spawn, gsrv.SpawnModelRequest(name, text, '', pose, ''))
    cases.append(('spawn_urdf_model model_name of 10000 characters',
                  spawned('g' * 10000, '<robot name="r"><link name="a"/></robot>')))
    inertial = ('<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" '
                'ixz="0" iyz="0"/></inertial>')
    for name, content in (('empty.dae', b''), ('junk.dae', b'junk'),
                          ('none.stl', bytes(80) + bytes(4))):
        path = os.path.join(tmpdir, name)
        with open(path, 'wb') as f:
            f.write(content)
        cases.append(('spawn_urdf_model collision mesh %s' % name, spawned(
            'soak_mesh', '<robot name="m"><link name="a">%s<collision><geometry><mesh '
            'filename="%s"/></geometry></collision></link></robot>' % (inertial, path))))
    cases.append(('spawn_urdf_model of 10000 links', spawned('soak_links', '<robot name="l">%s%s'
                  '</robot>' % (''.join('<link name="l%d"/>' % i for i in range(10000)), ''.join(
                      '<joint name="j%d" type="fixed"><parent link="l0"/><child link="l%d"/>'
                      '</joint>' % (i, i) for i in range(1, 10000))))))
    cases.append(('spawn_urdf_model nested 100000 deep', spawned(
        'soak_deep', '<robot name="d"><link name="a"/>%s%s</robot>' % ('<x>' * 100000,
                                                                        '</x>' * 100000))))
    load = rospy.ServiceProxy('%s/controller_manager/load_controller' % ns, cm.LoadController)
    for gain, value in (('p', float('nan')), ('d', 1e300)):
        name = 'soak_pid_%s' % gain

        def nan_gain(name=name, gain=gain, value=value):
            rospy.set_param('%s/%s' % (ns, name), {
                'type': 'effort_controllers/JointPositionController', 'joint': joint,
                'pid': {'p': 1.0, gain: value}})
            try:
                return _call(load, cm.LoadControllerRequest(name))
            finally:
                rospy.delete_param('%s/%s' % (ns, name))
        cases.append(('load_controller with pid/%s: %r on the parameter server' % (gain, value),
                      nan_gain))
    return cases


def reconfigure_cases(services):
    """dynamic_reconfigure set_parameters of every controller's pid with NaN / inf gains: refused
    when the gain the server answers with is still the one it had."""
    import rospy
    from dynamic_reconfigure.msg import Config, DoubleParameter
    from dynamic_reconfigure.srv import Reconfigure
    cases = []
    for name in services:
        proxy = rospy.ServiceProxy(name, Reconfigure)
        for label, value in BAD_FLOATS[:3]:
            def call(proxy=proxy, value=value):
                before = {d.name: d.value for d in proxy(Config()).config.doubles}
                after = {d.name: d.value for d in
                         proxy(Config(doubles=[DoubleParameter('p', value)])).config.doubles}
                return after.get('p') != before.get('p')
            cases.append(('%s p=%s' % (name, label), call))
    return cases


def topic_cases(topics):
    """(what, publish) for every command topic: NaN / inf / -inf (Float64), wrong lengths and
    NaN (Float64MultiArray), NaN (geometry_msgs/Twist)."""
    import rospy
    from geometry_msgs.msg import Twist
    from std_msgs.msg import Float64, Float64MultiArray
    cases = []
    for topic, kind in topics:
        if kind == 'std_msgs/Float64':
            pub = rospy.Publisher(topic, Float64, queue_size=10)
            for label, value in BAD_FLOATS[:3]:
                cases.append(('%s data=%s' % (topic, label), pub, Float64(value)))
        elif kind == 'std_msgs/Float64MultiArray':
            pub = rospy.Publisher(topic, Float64MultiArray, queue_size=10)
            for label, data in (('[]', []), ('[0.0] * 99', [0.0] * 99), ('[NaN] * 6', [math.nan] * 6)):
                cases.append(('%s data=%s' % (topic, label), pub, Float64MultiArray(data=data)))
        elif kind == 'geometry_msgs/Twist':
            pub = rospy.Publisher(topic, Twist, queue_size=10)
            msg = Twist()
            msg.linear.x = math.nan
            cases.append(('%s linear.x=NaN' % topic, pub, msg))
    return cases
