"""Map ROS package names to folders without a ROS install.

Search order for a package NAME:

1. every directory in ``CAPSTAN_PACKAGE_PATH`` (colon-separated), then in
   ``ROS_PACKAGE_PATH``, scanned recursively for ``package.xml``; the folder
   holding a package.xml whose ``<name>`` is NAME is the package's share
   directory.  Like catkin, the scan does not descend into a package folder,
   skips hidden folders and folders marked AMENT_IGNORE / CATKIN_IGNORE /
   COLCON_IGNORE.  The first match (path order, then sorted walk order) wins.
2. every prefix in ``AMENT_PREFIX_PATH`` that has
   ``share/ament_index/resource_index/packages/NAME``: ``PREFIX/share/NAME``.
"""

import os
import xml.etree.ElementTree as ET

_IGNORE_MARKERS = ("AMENT_IGNORE", "CATKIN_IGNORE", "COLCON_IGNORE")


class PackageNotFoundError(KeyError):
    """Raised when a package is not found (same base class as ament's)."""


def _split(var):
    return [p for p in os.environ.get(var, "").split(os.pathsep) if p]


def _package_name(package_xml):
    try:
        root = ET.parse(package_xml).getroot()
    except (ET.ParseError, OSError):
        return None
    name = root.find("name")
    if name is None or not (name.text or "").strip():
        return None
    return name.text.strip()


def _scan(root):
    """Yield (name, folder) for every package under root."""
    for dirpath, dirnames, filenames in os.walk(root, followlinks=True):
        if any(m in filenames for m in _IGNORE_MARKERS):
            dirnames[:] = []
            continue
        if "package.xml" in filenames:
            name = _package_name(os.path.join(dirpath, "package.xml"))
            if name:
                yield name, os.path.abspath(dirpath)
            dirnames[:] = []
            continue
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))


_cache = {}


def _source_packages():
    key = (os.environ.get("CAPSTAN_PACKAGE_PATH", ""), os.environ.get("ROS_PACKAGE_PATH", ""))
    if key not in _cache:
        found = {}
        for root in _split("CAPSTAN_PACKAGE_PATH") + _split("ROS_PACKAGE_PATH"):
            if os.path.isdir(root):
                for name, folder in _scan(root):
                    found.setdefault(name, folder)
        _cache[key] = found
    return _cache[key]


def _ament_packages():
    found = {}
    for prefix in _split("AMENT_PREFIX_PATH"):
        index = os.path.join(prefix, "share", "ament_index", "resource_index", "packages")
        if os.path.isdir(index):
            for name in sorted(os.listdir(index)):
                found.setdefault(name, os.path.abspath(prefix))
    return found


def _searched():
    return _split("CAPSTAN_PACKAGE_PATH") + _split("ROS_PACKAGE_PATH") + _split("AMENT_PREFIX_PATH")


def get_package_share_directory(package_name, print_warning=True):
    """Return the share folder of package_name as a string."""
    folder = _source_packages().get(package_name)
    if folder is not None:
        return folder
    prefix = _ament_packages().get(package_name)
    if prefix is not None:
        return os.path.join(prefix, "share", package_name)
    raise PackageNotFoundError(
        "package '%s' not found, searching: %s" % (package_name, _searched())
    )


def get_package_share_path(package_name, print_warning=True):
    import pathlib

    return pathlib.Path(get_package_share_directory(package_name, print_warning))


def get_package_prefix(package_name):
    """Return the install prefix of package_name (for a source folder: its parent)."""
    folder = _source_packages().get(package_name)
    if folder is not None:
        return os.path.dirname(folder)
    prefix = _ament_packages().get(package_name)
    if prefix is not None:
        return prefix
    raise PackageNotFoundError(
        "package '%s' not found, searching: %s" % (package_name, _searched())
    )


def get_packages_with_prefixes():
    """Return {name: prefix} for every package that can be found."""
    out = {name: prefix for name, prefix in _ament_packages().items()}
    for name, folder in _source_packages().items():
        out[name] = os.path.dirname(folder)
    return out
