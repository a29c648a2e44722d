"""Physics and light services of gazebo_ros: get/set_physics_properties, get/set_light_properties,
delete_light (upstream's texts).

Physics: time_step is the physics step (controllers that ran every step still do; sensors and
publishers keep their rates in sim time), max_update_rate the steps per wall second, so the
real-time factor is max_update_rate x time_step (0 = as fast as possible), gravity is applied.
Every field of a request is applied, as upstream (send what get_physics_properties returned,
changed). Of the ODE values, sor_pgs_iters is pybullet's solver iterations; the others are kept
and reported but change nothing (pybullet has no equivalent).
Lights are the world's (model://sun, <light>s, spawned ones): kept and reported, they light
nothing here.
"""
from gazebo_msgs import srv as gsrv
from std_msgs.msg import ColorRGBA

from ..errors import GurdyError
from . import bounds
from . import conversions as conv
from .pacing import Throttle

ODE_FIELDS = ('auto_disable_bodies', 'sor_pgs_precon_iters', 'sor_pgs_iters', 'sor_pgs_w',
              'sor_pgs_rms_error_tol', 'contact_surface_layer', 'contact_max_correcting_vel',
              'cfm', 'erp', 'max_contacts')


class PhysicsServices:
    def __init__(self, server, ode, lights):
        self.server = server
        self.ode = dict(ode)                 # the ODE values as reported
        self.ode['sor_pgs_iters'] = server.world.solver_iterations
        self.lights = {light.name: light for light in lights}

    # ---------------------------------------------------------------------------- physics
    def get_physics_properties(self, _req):
        s, world = self.server, self.server.world
        resp = gsrv.GetPhysicsPropertiesResponse()
        resp.time_step = world.time_step
        resp.pause = bool(s.paused)
        resp.max_update_rate = s.real_time_factor / world.time_step
        resp.gravity.x, resp.gravity.y, resp.gravity.z = world.gravity
        for name in ODE_FIELDS:
            setattr(resp.ode_config, name, self.ode[name])
        resp.ode_config.sor_pgs_rms_error_tol = 0.0        # never filled upstream
        resp.success, resp.status_message = True, 'GetPhysicsProperties: got properties'
        return resp

    def set_physics_properties(self, req):
        fail = gsrv.SetPhysicsPropertiesResponse
        g, o = req.gravity, req.ode_config
        numbers = [req.time_step, req.max_update_rate, g.x, g.y, g.z, o.sor_pgs_w,
                   o.sor_pgs_rms_error_tol, o.contact_surface_layer, o.contact_max_correcting_vel,
                   o.cfm, o.erp]
        if not conv.is_finite(*numbers):
            return fail(False, 'SetPhysicsProperties: every value must be finite')
        try:
            bounds.check_time_step('time_step', req.time_step)
            for axis, value in zip('xyz', (g.x, g.y, g.z)):
                bounds.check('gravity.%s' % axis, value, bounds.GRAVITY_MAX)
        except GurdyError as e:
            return fail(False, 'SetPhysicsProperties: %s (nothing set)' % e)
        if round(req.time_step * 1e9) < 1 or abs(round(req.time_step * 1e9) -
                                                 req.time_step * 1e9) > 1e-3:
            return fail(False, 'SetPhysicsProperties: time_step must be whole nanoseconds')
        if req.max_update_rate < 0:
            return fail(False, 'SetPhysicsProperties: max_update_rate must be >= 0 (0 = as '
                        'fast as possible), got %g' % req.max_update_rate)
        if o.sor_pgs_iters < 1:
            return fail(False, 'SetPhysicsProperties: ode_config.sor_pgs_iters must be >= 1 '
                        '(send the values get_physics_properties returns, changed)')
        s, world = self.server, self.server.world
        world.set_gravity((g.x, g.y, g.z))
        world.set_solver_iterations(o.sor_pgs_iters)
        if req.time_step != world.time_step:
            s.sim.set_time_step(req.time_step)
        for name in ODE_FIELDS:
            self.ode[name] = getattr(o, name)
        self._pacing(req.time_step, req.max_update_rate * req.time_step)
        return fail(True, 'physics engine updated')

    def _pacing(self, time_step, real_time_factor):
        """The server's pacing and publishing schedules for a new step or real-time factor (its
        loop picks up time_step and real_time_factor at the next iteration)."""
        s = self.server
        s.time_step, s.real_time_factor = time_step, real_time_factor
        s.clock_throttle = Throttle(s.clock_throttle_hz, time_step)
        s.states_throttle = Throttle(0, time_step)
        s.refresh_pacing()

    # ----------------------------------------------------------------------------- lights
    def add_light(self, light):
        self.lights[light.name] = light

    def get_light_properties(self, req):
        resp = gsrv.GetLightPropertiesResponse()
        light = self.lights.get(req.light_name)
        if light is None:
            resp.status_message = 'getLightProperties: Requested light %s not found!' \
                % req.light_name
            return resp
        resp.diffuse = ColorRGBA(*light.diffuse)
        resp.attenuation_constant = light.attenuation_constant
        resp.attenuation_linear = light.attenuation_linear
        resp.attenuation_quadratic = light.attenuation_quadratic
        resp.success = True
        return resp

    def set_light_properties(self, req):
        light = self.lights.get(req.light_name)
        if light is None:
            return gsrv.SetLightPropertiesResponse(
                False, 'setLightProperties: Requested light %s not found!' % req.light_name)
        d = req.diffuse
        numbers = [d.r, d.g, d.b, d.a, req.attenuation_constant, req.attenuation_linear,
                   req.attenuation_quadratic]
        if not conv.is_finite(*numbers):
            return gsrv.SetLightPropertiesResponse(False, 'setLightProperties: values must be '
                                                   'finite')
        # upstream's service changes these four (the other request fields are not sent on)
        light.diffuse = (d.r, d.g, d.b, d.a)
        light.attenuation_constant = req.attenuation_constant
        light.attenuation_linear = req.attenuation_linear
        light.attenuation_quadratic = req.attenuation_quadratic
        return gsrv.SetLightPropertiesResponse(True, '')

    def delete_light(self, req):
        if self.lights.pop(req.light_name, None) is None:
            return gsrv.DeleteLightResponse(
                False, 'DeleteLight: Requested light %s not found!' % req.light_name)
        return gsrv.DeleteLightResponse(True, 'DeleteLight: %s successfully deleted'
                                        % req.light_name)
