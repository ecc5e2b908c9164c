"""Random GL call sequences (fixed seeds) on softgl and Mesa llvmpipe: glGetError after every
call must agree and no exception may leave a softgl call (issue 14, items 5 and 6)."""
import math

import numpy as np
import pytest

from .test_gl_totality import errors_after_each_call

SEEDS = range(40)
CALLS_PER_SEQUENCE = 40
ODD = (math.nan, math.inf, -math.inf, -1.0, 0.0, 0.5, 1.0, 1e30)


def random_calls(seed):
    """The thunks of one sequence, as a function of the GL module they call."""
    rng = np.random.default_rng(seed)
    plan = []
    for _ in range(CALLS_PER_SEQUENCE):
        kind = int(rng.integers(0, 18))
        v = [float(rng.choice(ODD)) if rng.random() < 0.4 else float(rng.uniform(-2, 2)) for _ in range(6)]
        plan.append((kind, v, int(rng.integers(0, 3))))

    def calls(gl):
        for kind, v, pick in plan:
            light = (gl.GL_LIGHT0, gl.GL_LIGHT0 + 7, 0x1234)[pick]
            yield {
                0: lambda: gl.glRotatef(v[0], v[1], v[2], v[3]),
                1: lambda: gl.glScalef(v[0], v[1], v[2]),
                2: lambda: gl.glTranslatef(v[0], v[1], v[2]),
                3: lambda: gl.glLightf(light, gl.GL_SPOT_CUTOFF, v[0] * 100),
                4: lambda: gl.glLightfv(light, gl.GL_DIFFUSE, np.array(v[:4], np.float32)),
                5: lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, v[0] * 100),
                6: lambda: gl.glClipPlane(gl.GL_CLIP_PLANE0 + pick * 4, np.array(v[:4])),
                7: lambda: gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, np.array(v[:4], np.float32)),
                8: lambda: gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR,
                                               np.array(v[:4], np.float32)),
                9: lambda: gl.glPointSize(v[0]),
                10: lambda: gl.glLineWidth(v[0]),
                11: lambda: gl.glFogf(gl.GL_FOG_DENSITY, v[0]),
                12: lambda: gl.glLightf(light, gl.GL_SPOT_EXPONENT, v[0] * 100),
                13: lambda: gl.glFrustum(*v),
                14: lambda: gl.glOrtho(*v),
                15: lambda: gl.glDepthRange(v[0], v[1]),
                16: lambda: gl.glPolygonOffset(v[0], v[1]),
                17: lambda: gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, v[0]),
            }[kind]
            if pick == 0:
                yield lambda: (gl.glBegin(gl.GL_TRIANGLES),
                               [gl.glVertex3f(*p) for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0))], gl.glEnd())
    return calls


@pytest.mark.parametrize("seed", SEEDS)
def test_random_call_sequences_set_mesas_errors(seed, mesa):
    from softgl import gl
    calls = random_calls(seed)
    expected = []
    mesa.render(lambda GL: (GL.glEnable(GL.GL_LIGHTING), expected.extend(errors_after_each_call(GL, calls))), 8, 8)
    gl.create_context(8, 8)
    gl.glEnable(gl.GL_LIGHTING)
    got = errors_after_each_call(gl, calls)
    gl.glFinish()
    mismatches = [(i, g, e) for i, (g, e) in enumerate(zip(got, expected)) if g != e]
    assert not mismatches, f"seed {seed}: (call, softgl, mesa) {mismatches[:5]}"
