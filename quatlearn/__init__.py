"""quatlearn: quaternions derived from the slides, verified, fast, taught."""
__version__ = "0.1.0"
