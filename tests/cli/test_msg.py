"""`quatlearn msg show TYPE` prints what `rosmsg show` prints (slide 19)."""

from __future__ import annotations

from quatlearn.cli import main
from quatlearn.derive.slides import SLIDE_19_POSE
from quatlearn.msgs import KNOWN_TYPES


def test_msg_show_pose_prints_slide_19(capsys):
    assert main(["msg", "show", "geometry_msgs/Pose"]) == 0
    assert capsys.readouterr().out == SLIDE_19_POSE + "\n"


def test_msg_show_unknown_type_exits_2_listing_known(capsys):
    assert main(["msg", "show", "geometry_msgs/Posee"]) == 2
    err = capsys.readouterr().err
    assert "unknown message type 'geometry_msgs/Posee'" in err
    assert all(name in err for name in KNOWN_TYPES)


def test_msg_list_prints_known_types(capsys):
    assert main(["msg", "list"]) == 0
    assert capsys.readouterr().out.split() == list(KNOWN_TYPES)
