"""Minimal stand-in for ROS 2's ament_index_python, for running the reference
xacro outside a ROS install.

Only what xacro uses (``$(find pkg)``) is provided; see packages.py for how
package names are mapped to folders.
"""

from .packages import (  # noqa: F401
    PackageNotFoundError,
    get_package_prefix,
    get_package_share_directory,
    get_package_share_path,
    get_packages_with_prefixes,
)

__all__ = [
    "PackageNotFoundError",
    "get_package_prefix",
    "get_package_share_directory",
    "get_package_share_path",
    "get_packages_with_prefixes",
]
