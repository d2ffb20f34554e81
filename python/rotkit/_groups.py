"""The rotation point groups of Rotation.create_group: scipy's argument checks and messages here,
the elements generated in C++ (rotkit::point_group, groups.hpp: the same sets as scipy's, in
rotkit's own order, each quaternion canonical, w >= 0)."""
from . import _rotkit

_AXES = {"x": 0, "y": 1, "z": 2}


def create_group(group, axis="Z"):
    if not isinstance(group, str):
        raise ValueError("`group` argument must be a string")
    if not isinstance(axis, str) or len(axis) != 1 or axis.lower() not in _AXES:
        raise ValueError("`axis` must be one of x, y, z, X, Y, Z")
    a = _AXES[axis.lower()]
    group = group.upper()
    if group in ("I", "O", "T"):
        return _rotkit.point_group(group, 1, 2)
    if len(group) >= 2 and group[0] in "CD" and group[1:].isdigit():
        n = int(group[1:])
        if n < 1:
            raise ValueError("Group order must be positive")
        return _rotkit.point_group(group[0], n, a)
    raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
