# source this file: a shell where roslaunch/rosrun/rostest/xacro/check_urdf find my_gurdy_description,
# with rosbash (roscd my_gurdy_description, rosls).
# (made by `make setup`)
_gurdy_root=$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)
if [ ! -f "$_gurdy_root/build/.ws/devel/setup.bash" ]; then
  echo "env.sh: run 'make setup' first" >&2
else
  export PATH="$_gurdy_root/build/.venv/bin:$PATH"
  export VIRTUAL_ENV="$_gurdy_root/build/.venv"
  source "$_gurdy_root/build/.ws/devel/setup.bash"
  export PATH="$_gurdy_root/build/.venv/bin:$PATH"
  export ROS_HOME="${ROS_HOME:-$_gurdy_root/build/.ros_home}"
  export GURDY_ARTIFACTS="${GURDY_ARTIFACTS:-$_gurdy_root/build/artifacts}"
  # roslaunch and rostest import distutils, which setuptools' shim turns into an import of
  # setuptools and pkg_resources (~0.2 s of CPU per command); Python 3.11's own distutils serves
  if [ -d /usr/lib/python3.11/distutils ]; then
    export SETUPTOOLS_USE_DISTUTILS="${SETUPTOOLS_USE_DISTUTILS:-stdlib}"
  fi
  # roslaunch reads $ROS_ETC_DIR/roscore.xml for every launch: this one has the output of its
  # rosversion commands captured by make setup (two processes fewer per launch, ~0.15 s)
  # (in place of the system's, which the workspace's setup.bash names; another one is kept)
  if [ -f "$_gurdy_root/build/.etc_ros/roscore.xml" ] && \
     { [ -z "${ROS_ETC_DIR:-}" ] || [ "$(realpath -m "$ROS_ETC_DIR")" = /etc/ros ]; }; then
    export ROS_ETC_DIR="$_gurdy_root/build/.etc_ros"
  fi
  # rosbash: roscd, rosls, rosed, ... (Debian ships it as a bash completion file)
  if [ -n "${BASH_VERSION:-}" ] && [ -f /usr/share/bash-completion/completions/rosbash ]; then
    source /usr/share/bash-completion/completions/rosbash
  fi
fi
unset _gurdy_root
