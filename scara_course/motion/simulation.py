"""The arm as an MJCF model for MuJoCo: an independent engine for the dynamics, and a replay.

MuJoCo (the ``sim`` extra) builds its own equations of motion from bodies, joints and inertias
(composite rigid bodies for M, recursive Newton-Euler for the inverse dynamics); the tests hold
:meth:`scara_course.Scara.mass_matrix` and :meth:`~scara_course.Scara.inverse_dynamics` equal to
``mj_fullM`` and ``mj_inverse`` on the same parameters. The model is written from the
:class:`~scara_course.Scara` alone, so it shares no formula with the SymPy derivation.
"""

from __future__ import annotations

import numpy as np

from .._validation import validate_configuration

__all__ = ["mjcf", "mujoco_model", "replay"]


def _require_mujoco():
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("MuJoCo is not installed: pip install 'scara-course[sim]'") from exc
    return mujoco


def mjcf(scara) -> str:
    """The MJCF text of ``scara``: hinge, hinge, slide (down), its masses and inertias, no contacts.

    Parameters
    ----------
    scara : Scara
        Geometry (a1, a2, d1) and :class:`~scara_course.arm.dynamics.LinkParameters`.

    Returns
    -------
    str
    """
    p = scara.link_parameters
    a1, a2, d1 = scara.params

    def inertial(pos, mass, izz):
        # every body turns about vertical axes only, so its x and y moments never enter the joint
        # dynamics; they are set equal to izz to satisfy MuJoCo's triangle inequality A + B >= C
        izz = max(izz, 1e-9)
        return (
            f'<inertial pos="{pos[0]!r} {pos[1]!r} {pos[2]!r}" mass="{mass!r}" diaginertia="{izz!r} {izz!r} {izz!r}"/>'
        )

    return f"""<mujoco model="scara">
  <compiler angle="radian" autolimits="true"/>
  <option gravity="0 0 {-p.g0!r}" timestep="0.001" integrator="RK4"/>
  <default><geom contype="0" conaffinity="0"/></default>
  <visual><global offwidth="1280" offheight="960"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <camera name="overview" pos="0.4 -2.2 1.6" xyaxes="1 0 0 0 0.6 0.8"/>
    <body name="link1" pos="0 0 0">
      <joint name="theta1" type="hinge" axis="0 0 1"/>
      {inertial((p.c1 * a1, 0.0, d1), p.m1, p.I1)}
      <geom type="capsule" fromto="0 0 {d1!r} {a1!r} 0 {d1!r}" size="0.03"/>
      <body name="link2" pos="{a1!r} 0 {d1!r}">
        <joint name="theta2" type="hinge" axis="0 0 1"/>
        {inertial((p.c2 * a2, 0.0, 0.0), p.m2, p.I2)}
        <geom type="capsule" fromto="0 0 0 {a2!r} 0 0" size="0.025"/>
        <body name="quill" pos="{a2!r} 0 0">
          <joint name="d3" type="slide" axis="0 0 -1"/>
          {inertial((0.0, 0.0, 0.0), p.m3, p.I3)}
          <geom type="capsule" fromto="0 0 0 0 0 {d1!r}" size="0.015"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def mujoco_model(scara):
    """``(model, data)``: the compiled MJCF of ``scara`` and a fresh ``MjData``.

    Parameters
    ----------
    scara : Scara
    """
    mujoco = _require_mujoco()
    model = mujoco.MjModel.from_xml_string(mjcf(scara))
    return model, mujoco.MjData(model)


def replay(scara, q_samples, *, width: int = 480, height: int = 360, every: int = 1) -> np.ndarray:
    """Render joint configurations with MuJoCo's offscreen renderer: frames, shape (K, height, width, 3).

    Parameters
    ----------
    scara : Scara
    q_samples : array_like, shape (N, 3)
        Configurations to show (e.g. a simulated tracking run).
    width, height : int
        Image size in pixels.
    every : int
        Render every ``every``-th configuration.

    Notes
    -----
    Needs an OpenGL context; on a headless machine set ``MUJOCO_GL=egl`` (or ``osmesa``) in the
    environment before MuJoCo is first imported.
    """
    mujoco = _require_mujoco()
    q_samples = validate_configuration(q_samples, "q_samples")
    model, data = mujoco_model(scara)
    frames = []
    with mujoco.Renderer(model, height=height, width=width) as renderer:
        for q in np.atleast_2d(q_samples)[::every]:
            data.qpos[:] = q
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera="overview")
            frames.append(renderer.render().copy())
    return np.array(frames)
