"""The 24 Euler-angle axis conventions, named and encoded as in ROS's ``tf/transformations.py``.

A name is four letters: ``s`` (static frame: every rotation is about a fixed axis) or ``r``
(rotating frame: each rotation is about an axis of the frame the previous ones produced),
then the three axes in the order the angles ``ai, aj, ak`` are given. ``'sxyz'`` is roll
about x, then pitch about y, then yaw about z, all fixed axes — slide 13 and tf's ``setRPY``.

Each convention is also a 4-tuple (Shoemake, Graphics Gems IV): *inner axis* ``i``,
*parity* (0 when the second axis follows the first cyclically, x→y→z→x), *repetition*
(1 when the first and last axes are the same) and *frame* (0 static, 1 rotating). The
``euler-angles`` derivation proves that every convention is one of two canonical forms
with its axes permuted to ``(i, j, k)``, angles negated for odd parity and the first and
last angles swapped for a rotating frame; :func:`convention` gives that bookkeeping.

>>> convention("sxyz")
Convention(i=0, j=1, k=2, parity=0, repetition=0, frame=0)
>>> convention("rzyx") == convention("sxyz")._replace(frame=1)
True
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["AXES", "Convention", "convention"]

#: name -> (inner axis, parity, repetition, frame), the table of ROS's transformations.py
AXES: dict[str, tuple[int, int, int, int]] = {
    "sxyz": (0, 0, 0, 0),
    "sxyx": (0, 0, 1, 0),
    "sxzy": (0, 1, 0, 0),
    "sxzx": (0, 1, 1, 0),
    "syzx": (1, 0, 0, 0),
    "syzy": (1, 0, 1, 0),
    "syxz": (1, 1, 0, 0),
    "syxy": (1, 1, 1, 0),
    "szxy": (2, 0, 0, 0),
    "szxz": (2, 0, 1, 0),
    "szyx": (2, 1, 0, 0),
    "szyz": (2, 1, 1, 0),
    "rzyx": (0, 0, 0, 1),
    "rxyx": (0, 0, 1, 1),
    "ryzx": (0, 1, 0, 1),
    "rxzx": (0, 1, 1, 1),
    "rxzy": (1, 0, 0, 1),
    "ryzy": (1, 0, 1, 1),
    "rzxy": (1, 1, 0, 1),
    "ryxy": (1, 1, 1, 1),
    "ryxz": (2, 0, 0, 1),
    "rzxz": (2, 0, 1, 1),
    "rxyz": (2, 1, 0, 1),
    "rzyz": (2, 1, 1, 1),
}
_BY_TUPLE = {code: name for name, code in AXES.items()}
_NEXT_AXIS = (1, 2, 0, 1)


class Convention(NamedTuple):
    """Axes ``(i, j, k)`` (a permutation of 0, 1, 2) and the three flags of one convention."""

    i: int
    j: int
    k: int
    parity: int
    repetition: int
    frame: int


def convention(axes: str | tuple[int, int, int, int], function: str = "convention()") -> Convention:
    """Decode ``'sxyz'`` … ``'rzyz'`` (any case) or a 4-tuple such as ``(0, 0, 0, 0)``."""
    if isinstance(axes, str) and axes.lower() in AXES:
        code = AXES[axes.lower()]
    elif isinstance(axes, tuple) and axes in _BY_TUPLE:
        code = axes
    else:
        raise ValueError(
            f"{function}: axes must be one of the 24 conventions "
            f"{', '.join(AXES)} (or their 4-tuples); got {axes!r}"
        )
    first, parity, repetition, frame = code
    j = _NEXT_AXIS[first + parity]
    k = _NEXT_AXIS[first - parity + 1]
    return Convention(first, j, k, parity, repetition, frame)
