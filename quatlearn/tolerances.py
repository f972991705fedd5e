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
"""

ROTATION_TOLERANCE = 1e-6
GIMBAL_TOLERANCE = 1e-24
SLERP_LINEAR_BELOW = 1e-6
