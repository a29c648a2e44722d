"""Where the package's files are: its share directory, found as roslaunch's $(find) finds it.

`resource('config', 'sim.yaml')` is a path in the package's share directory (rospkg on
ROS_PACKAGE_PATH: the source folder in a devel space, share/my_gurdy_description in an install
space), never a path worked out from a source file. `artifacts_dir()` is where the tools write
pictures and logs: $GURDY_ARTIFACTS (env.sh sets the checkout's build/artifacts), else
./build/artifacts.
"""
import functools
import os

from .errors import GurdyError

PACKAGE = 'my_gurdy_description'


@functools.lru_cache(maxsize=None)
def package_root():
    """The package's share directory (rospkg)."""
    import rospkg
    try:
        return rospkg.RosPack().get_path(PACKAGE)
    except rospkg.ResourceNotFound:
        raise GurdyError('package %s not found on ROS_PACKAGE_PATH (source env.sh in a checkout, '
                         "or the workspace's setup.bash)" % PACKAGE) from None


def resource(*parts):
    """A path inside the package's share directory."""
    return os.path.join(package_root(), *parts)


def artifacts_dir(*parts):
    """A path under the folder the tools write their pictures and logs to."""
    base = os.environ.get('GURDY_ARTIFACTS') or os.path.join(os.getcwd(), 'build', 'artifacts')
    return os.path.join(base, *parts)


def gurdy_urdf_text():
    """The text of the package's urdf/gurdy.urdf (make urdf writes it from urdf/gurdy.urdf.xacro)."""
    with open(resource('urdf', 'gurdy.urdf'), encoding='utf-8') as f:
        return f.read()
