"""TEMPORARY: build the euler-angles formulas once, before hypothesis times any test.

``quatlearn.tf`` lambdifies the derivation's results on first use until codegen emits
them (see ``quatlearn/tf/_euler_lambdified.py``); delete this file with that module.
"""

import pytest


@pytest.fixture(autouse=True, scope="session")
def _euler_formulas_built():
    from quatlearn.tf import transformations

    for axes in ("sxyz", "sxyx"):
        transformations.euler_from_matrix(transformations.euler_matrix(0.1, 0.2, 0.3, axes), axes)
        transformations.quaternion_from_euler(0.1, 0.2, 0.3, axes)
    from quatlearn import tf

    tf.Matrix3x3(tf.Quaternion(0, 0, 0.6, 0.8)).getRPY()
    tf.Matrix3x3(tf.Quaternion(0, 0.6, 0.0, 0.8)).getRPY(2)
    tf.Matrix3x3(0, 0, 1, 0, 1, 0, -1, 0, 0).getRPY()
    tf.Matrix3x3(0, 0, -1, 0, 1, 0, 1, 0, 0).getRPY()
