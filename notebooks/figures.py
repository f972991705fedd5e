"""Pictures for the notebooks: coordinate frames, axes, arcs and paths, drawn with matplotlib.

Nothing here computes a rotation itself: a frame's axes are the columns of
``quatlearn.to_matrix(q)``, and an arc is ``quatlearn.rotate`` of one vector by the
rotations ``from_axis_angle(axis, t)`` for growing ``t``. Figures use the Agg backend and
are shown as PNG at a modest dpi, so the committed notebooks stay small.

>>> fig, ax = figure_3d("before and after")
>>> draw_frame(ax, quatlearn.from_rpy(0, 0, 1.0), label="B")
>>> show(fig)
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Image, display

import quatlearn

__all__ = [
    "AXIS_COLORS",
    "DPI",
    "draw_arc",
    "draw_frame",
    "draw_points",
    "draw_turn_seen_down_axis",
    "draw_vector",
    "figure_3d",
    "show",
]

#: dots per inch of the stored PNGs
DPI = 72
#: the x, y and z axes of a frame are drawn red, green, blue
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")


def figure_3d(*titles: str, flat: tuple[int, ...] = (), charts: tuple[int, ...] = (),
              limit: float = 1.3, center=(0.0, 0.0, 0.0), size: float = 3.6, view=(25, -60)):
    """A figure with one panel per title: 3-D, except the indices in ``flat`` (a 2-D drawing
    with equal scales and no axes) and in ``charts`` (an ordinary 2-D chart).

    3-D panels show the cube ``center ± limit``, seen from ``view`` (elevation, azimuth).
    Returns ``(fig, ax)`` for one title, else ``(fig, [ax, ...])``.
    """
    fig = plt.figure(figsize=(size * len(titles), size))
    axes = []
    for number, title in enumerate(titles):
        if number in charts:
            ax = fig.add_subplot(1, len(titles), number + 1)
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=8)
        elif number in flat:
            ax = fig.add_subplot(1, len(titles), number + 1)
            ax.set_aspect("equal")
            ax.set_xlim(-limit, limit)
            ax.set_ylim(-limit, limit)
            ax.axis("off")
        else:
            ax = fig.add_subplot(1, len(titles), number + 1, projection="3d")
            for setter, middle in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), center):
                setter(middle - limit, middle + limit)
            ax.set_box_aspect((1, 1, 1))
            ax.set_xlabel("x")
            ax.set_ylabel("y")
            ax.set_zlabel("z")
            ax.tick_params(labelsize=7)
            ax.view_init(elev=view[0], azim=view[1])
        ax.set_title(title, fontsize=10)
        axes.append(ax)
    fig.tight_layout(w_pad=3.0)
    return fig, axes[0] if len(axes) == 1 else axes


def draw_vector(ax, vector, start=(0, 0, 0), color="black", label=None, width=2.0, style="-"):
    """An arrow from ``start`` along ``vector``, with an optional label at its tip."""
    start, vector = np.asarray(start, float), np.asarray(vector, float)
    ax.quiver(*start, *vector, color=color, linewidth=width, linestyle=style,
              arrow_length_ratio=0.12)
    if label:
        ax.text(*(start + 1.1 * vector), label, color=color, fontsize=9)


def draw_frame(ax, q=(1, 0, 0, 0), origin=(0, 0, 0), label=None, scale=1.0, faded=False):
    """The frame of rotation ``q`` at ``origin``: its axes are the columns of ``to_matrix(q)``.

    Its axes are labelled ``x<label>``, ``y<label>``, ``z<label>``; a faded frame is dashed.
    """
    matrix = quatlearn.to_matrix(q)
    for column, (name, color) in enumerate(zip("xyz", AXIS_COLORS)):
        axis = scale * matrix[:, column]
        text = f"{name}{label}" if label else None
        draw_vector(ax, axis, origin, color=color, label=text,
                    width=1.2 if faded else 2.2, style="--" if faded else "-")


def draw_arc(ax, axis, angle, start, center=(0, 0, 0), color="black", steps=48, width=1.2):
    """The path of ``start`` (a vector from ``center``) turned about ``axis`` from 0 to ``angle``."""
    turns = quatlearn.from_axis_angle(axis, np.linspace(0.0, angle, steps))
    path = quatlearn.rotate(turns, np.asarray(start, float)) + np.asarray(center, float)
    ax.plot(*path.T, color=color, linewidth=width)
    return path


def draw_points(ax, points, color="black", label=None, size=30):
    """Points (n, 3) as dots, with an optional label next to the last one."""
    points = np.atleast_2d(np.asarray(points, float))
    ax.scatter(*points.T, color=color, s=size, depthshade=False)
    if label:
        ax.text(*(points[-1] + 0.08), label, color=color, fontsize=10)


def draw_turn_seen_down_axis(ax, axis, angle, start, color="tab:purple", label="u"):
    """On a 2-D panel: ``start`` (perpendicular to ``axis``) and its image, seen down ``axis``.

    The panel's horizontal direction is ``start``, its vertical ``axis × start``, so a
    right-handed turn by ``angle`` about ``axis`` appears counter-clockwise.
    """
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    start = np.asarray(start, float)
    across = np.cross(axis, start)

    def seen(points):
        points = np.atleast_2d(points)
        return np.c_[points @ start, points @ across] / np.dot(start, start)

    circle = seen(quatlearn.rotate(quatlearn.from_axis_angle(axis, np.linspace(0, 2 * np.pi, 97)),
                                   start))
    ax.plot(*circle.T, color="gray", linestyle="--", linewidth=0.8)
    arc = seen(quatlearn.rotate(quatlearn.from_axis_angle(axis, np.linspace(0, angle, 48)),
                                0.4 * start))
    ax.plot(*arc.T, color=color)
    ax.text(*(1.35 * arc[len(arc) // 2]), "β", color=color, fontsize=12)
    image = quatlearn.rotate(quatlearn.from_axis_angle(axis, angle), start)
    for end, text in ((start, label), (image, f"q {label} q*")):
        tip = seen(end)[0]
        ax.annotate("", tip, (0, 0), arrowprops={"arrowstyle": "->", "color": color, "lw": 2})
        ax.text(*(1.12 * tip), text, color=color, fontsize=9, ha="center")
    ax.plot(0, 0, "o", color="black")
    ax.text(0.06, -0.16, "a, pointing at you", fontsize=8)


def show(fig) -> None:
    """Display ``fig`` as a PNG (stored in the notebook) and close it."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    display(Image(data=buffer.getvalue(), format="png"))
