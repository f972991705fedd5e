"""The tolerances quatlearn's control flow uses, in one place (the C header prints them too).

ROTATION_TOLERANCE
    ``from_matrix`` accepts ``R`` when every entry of ``RᵀR − I`` and ``det R − 1`` is
    within this (absolute). Wider than rounding, so matrices printed to 7 digits pass;
    narrower than any real error.
GIMBAL_TOLERANCE
    ``to_rpy`` treats pitch as exactly ±90° (and sets yaw to 0) when ``1 ∓ sin(pitch)``
    is below this, i.e. within about 1.4e-12 rad of the lock; elsewhere the half-angle
    formulas are accurate, so nothing larger is needed.
SLERP_LINEAR_BELOW
    ``slerp`` interpolates linearly (then normalises) when the angle between the two
    rotations is below this many radians, where ``sin Ω`` loses precision.
SCALE_BELOW, SCALE_ABOVE
    The range of ``Σ aᵢ²`` (over the components a formula reads) in which an argument of a
    homogeneous formula (``norm``, ``normalize``, ``rotate``, ``to_matrix``, ``to_rpy`` …,
    see ``quatlearn/codegen/specs.py``) is used as it is: its largest ``|aᵢ|`` is then
    within about ``2^±300``. Outside, every generated kernel first scales the argument by
    ``2^-e`` (``e``: the binary exponent of its largest ``|aᵢ|``, so the scaling is exact)
    and the result by ``2^(k·e)`` for degree ``k``. The formulas' terms have degree ≤ 3
    in the scaled arguments, so inside the range every term stays within ``2^±910`` —
    no overflow, and no precision lost to subnormals (below ``2^-1022``). The norm of a
    part of an argument (``‖v‖`` in the rotation angle ``2 atan2(‖v‖, w)``) may still be
    tiny: where its own sum of squares is below ``SCALE_BELOW`` the kernels compute it
    from the parts scaled by ``1/SCALE_BELOW`` (exact), see ``quatlearn/codegen/_kernel.py``.
"""

ROTATION_TOLERANCE = 1e-6
GIMBAL_TOLERANCE = 1e-24
SLERP_LINEAR_BELOW = 1e-6
SCALE_BELOW = 2.0**-600
SCALE_ABOVE = 2.0**600
