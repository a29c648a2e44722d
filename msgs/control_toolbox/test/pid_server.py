#!/usr/bin/env python3
"""A dynamic_reconfigure server with control_toolbox's PID config, as a PID's `<ctrl>/pid` serves it.

Usage: pid_server.py NAMESPACE   (e.g. /x/pid). Logs every reconfiguration. Used by check_pid_dynreconf.sh.
"""
import sys

import rospy
from dynamic_reconfigure.server import Server

from control_toolbox.cfg import ParametersConfig


def main():
    namespace = sys.argv[1] if len(sys.argv) > 1 else "/x/pid"
    rospy.init_node("pid_dynreconf_check", anonymous=True)

    def on_reconfigure(config, level):
        rospy.loginfo("reconfigured %s: p=%g i=%g d=%g i_clamp_min=%g i_clamp_max=%g antiwindup=%s (level %d)",
                      namespace, config.p, config.i, config.d, config.i_clamp_min, config.i_clamp_max,
                      config.antiwindup, level)
        return config

    Server(ParametersConfig, on_reconfigure, namespace=namespace)
    rospy.spin()


if __name__ == "__main__":
    main()
