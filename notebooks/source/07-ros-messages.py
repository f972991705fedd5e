# %% [markdown]
# # 07 · Quaternions in ROS messages: geometry_msgs/Quaternion and Pose (slides 18–20)
#
# ROS nodes exchange orientations as quaternions inside messages. `quatlearn.msgs` has the
# `geometry_msgs` records as plain Python dataclasses that behave like rospy's message classes,
# and `quatlearn.tf` has tf's helpers that build them. As in tf, messages are **x-first**:
# `(x, y, z, w)`.

# %%
import dataclasses
import inspect
import math
import warnings

import numpy as np
from figures import draw_frame, draw_points, draw_vector, figure_3d, show
from IPython.display import Math, display

import quatlearn as ql
from quatlearn import msgs, tf
from quatlearn.cli import main as quatlearn_command
from quatlearn.derive import slides

rng = np.random.default_rng(18)  # every random number in this notebook comes from this seed
M_PI = math.pi


def as_core(q: msgs.Quaternion) -> np.ndarray:
    """A message's quaternion in quatlearn's core order (w, x, y, z)."""
    return ql.from_xyzw([q.x, q.y, q.z, q.w])


# %% [markdown]
# ## Slide 18 — Quaternions in ROS messages
#
# > ROS messages containing rotation information use a quaternion. The fundamental quaternion
# > message type is the *geometry_msgs/Quaternion* message. A *geometry_msgs/Quaternion* message is
# > included in other messages that have a rotation component. The most commonly used example of
# > this is the *geometry_msgs/Pose* message, which contains both position and orientation
# > components.
#
# A message is a record of named fields. A `Pose` holds a `Point` and a `Quaternion`:

# %%
orientation = tf.createQuaternionMsgFromRPY(0.2, 0.5, 1.0)
pose = msgs.Pose(position=msgs.Point(1.0, 0.5, 0.2), orientation=orientation)
print(pose)
w, x, y, z = as_core(pose.orientation)
display(Math(rf"\text{{orientation: }} q = {w:.4f} {x:+.4f}\,i {y:+.4f}\,j {z:+.4f}\,k"))

# %% [markdown]
# The picture: what this pose means — a frame placed at `position`, turned by `orientation`,
# relative to the frame the pose is given in (dashed).

# %%
fig, ax = figure_3d("a geometry_msgs/Pose as a frame", limit=1.0, center=(0.5, 0.3, 0.4))
draw_frame(ax, faded=True, scale=0.6)
origin = np.array([pose.position.x, pose.position.y, pose.position.z])
draw_vector(ax, origin, color="gray", width=1.0, style=":")
draw_points(ax, origin, color="black", label="position")
draw_frame(ax, as_core(pose.orientation), origin=origin, scale=0.6, label="'")
show(fig)

# %% [markdown]
# Check: the fields are in ROS's order (`x, y, z, w`; `position, orientation`), the orientation is
# a unit quaternion — the one `quatlearn.from_rpy` gives — and the messages convert to and from
# dictionaries. A trap to know about: in ROS 1 every field of a fresh message is 0, so
# `geometry_msgs/Quaternion()` is the zero quaternion, **not** the identity.

# %%
assert [f.name for f in dataclasses.fields(msgs.Quaternion)] == ["x", "y", "z", "w"]
assert [f.name for f in dataclasses.fields(msgs.Pose)] == ["position", "orientation"]
assert np.allclose(as_core(pose.orientation), ql.from_rpy(0.2, 0.5, 1.0))
assert math.isclose(ql.norm(as_core(pose.orientation)), 1.0)
assert msgs.from_dict(msgs.Pose, msgs.to_dict(pose)) == pose
fresh = msgs.Quaternion()
assert (fresh.x, fresh.y, fresh.z, fresh.w) == (0.0, 0.0, 0.0, 0.0)   # ROS 1: not a rotation
try:
    tf.poseMsgToTF(msgs.Pose())
except ValueError as error:
    print("ValueError:", error)

# %% [markdown]
# *Try it.* Set the fields one at a time, as rospy code does (`pose.orientation.w = 1.0`), and
# print the message the way `rostopic echo` shows it.

# %%
# Try it
identity_pose = msgs.Pose()
identity_pose.orientation.w = 1.0
print(msgs.to_yaml(identity_pose))

# %% [markdown]
# ## Slide 19 — rosmsg show geometry_msgs/Pose
#
# > The slide shows a terminal: `micho@ubuntuvm:~$ rosmmsg show geometry_msgs/Pose`, printing
# > `geometry_msgs/Point position` with `float64 x`, `float64 y`, `float64 z`, then
# > `geometry_msgs/Quaternion orientation` with `float64 x`, `float64 y`, `float64 z`, `float64 w`.
#
# **Erratum:** the command is `rosmsg`, not `rosmmsg` (a typo on the slide; `rosmmsg` is "command
# not found"). `quatlearn.msgs.show` prints exactly what `rosmsg show` prints — nested messages
# expanded and indented — and the command line has it as `quatlearn msg show TYPE`:

# %%
# NBVAL_CHECK_OUTPUT
print(msgs.show("geometry_msgs/Pose"))

# %% [markdown]
# Check: it is the slide's output line by line, and the command-line verb prints the same.
# Note the order of the orientation's fields once more: `w` comes **last**.

# %%
assert msgs.show("geometry_msgs/Pose") == slides.SLIDE_19_POSE
assert msgs.show("geometry_msgs/Pose").splitlines()[-1].strip() == "float64 w"
assert quatlearn_command(["msg", "show", "geometry_msgs/Pose"]) == 0

# %% [markdown]
# *Try it.* Which message types does quatlearn know? Show a `PoseStamped` (a pose with a header:
# a time stamp and the frame it is given in).

# %%
# Try it
print(msgs.KNOWN_TYPES)
print(msgs.show("geometry_msgs/PoseStamped"))

# %% [markdown]
# ## Slide 20 — Quaternion messages from tf's helpers
#
# > The *tf* library also has functions to generate quaternion ROS messages from RPY angle inputs,
# > in addition to the ones that output *tf::Quaternion* class instances.
# >
# > ```cpp
# > // Declare quaternion message structure
# > geometry_msgs::Quaternion q;
# > // Set a yaw angle
# > q = tf::createQuaternionMsgFromYaw(M_PI / 2);
# > // Set arbitrary RPY angles
# > q = tf::createQuaternionMsgFromRPY(0.2, 0.5, 1.0);
# > ```
#
# The same lines in Python:

# %%
# Declare quaternion message structure
q = msgs.Quaternion()
# Set a yaw angle
q = tf.createQuaternionMsgFromYaw(M_PI / 2)
yaw_message = q
# Set arbitrary RPY angles
q = tf.createQuaternionMsgFromRPY(0.2, 0.5, 1.0)
print(yaw_message, q, sep="\n")

# %% [markdown]
# One detail, from quatlearn.tf's documentation of the second helper:

# %%
print(inspect.getdoc(tf.createQuaternionMsgFromRPY))

# %% [markdown]
# Check: the message helpers give the same numbers as the `tf::Quaternion` helpers of slides 16–17
# and as `quatlearn.from_rpy`, at the slide's angles and at a hundred random ones; converting a
# message to a tf quaternion and back changes nothing; and a message that is far from unit length
# is normalised with a warning, as tf does.

# %%
assert np.allclose([yaw_message.x, yaw_message.y, yaw_message.z, yaw_message.w],
                   [0, 0, math.sqrt(0.5), math.sqrt(0.5)])
assert np.allclose(as_core(q), ql.from_rpy(*slides.SLIDE_17_RPY))
assert np.allclose([q.x, q.y, q.z, q.w], list(tf.createQuaternionFromRPY(0.2, 0.5, 1.0)))
for angles in rng.uniform(-1.5, 1.5, (100, 3)):
    assert np.allclose(as_core(tf.createQuaternionMsgFromRPY(*angles)), ql.from_rpy(*angles))
assert tf.quaternionTFToMsg(tf.quaternionMsgToTF(q)) == q
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    normalised = tf.quaternionMsgToTF(msgs.Quaternion(0.0, 0.0, 0.0, 2.0))
assert list(normalised) == [0.0, 0.0, 0.0, 1.0] and caught
print("warning:", caught[0].message)

# %% [markdown]
# *Try it.* Read the yaw back from a message with `tf.getYaw` — and see what it gives for a message
# built from roll, pitch *and* yaw.

# %%
# Try it
print(tf.getYaw(yaw_message), tf.getYaw(q))

# %% [markdown]
# **Next:** [08 · from derivation to fast, verified code](08-generated-code.ipynb).
# **Back:** [06 · the tf library](06-tf-library.ipynb).
