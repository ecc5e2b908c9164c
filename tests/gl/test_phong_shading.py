"""glShadeModel(GL_PHONG_WIN) (GL_WIN_phong_shading): GL's lighting equation per fragment,
against the same equation written in GLSL and run by Mesa llvmpipe in the same test."""
import numpy as np
import pytest

from .programs import setup_3d

VERTEX = """
#version 120
varying vec3 p_eye;
varying vec3 n_eye;
void main() {
    p_eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    n_eye = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
"""

# GL 2.1 section 2.14.1, per fragment: the fixed-function equation with a local viewer
FRAGMENT = """
#version 120
varying vec3 p_eye;
varying vec3 n_eye;
uniform int n_lights;
void main() {
    vec3 n = normalize(n_eye);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(-p_eye);
    vec4 c = gl_FrontMaterial.emission + gl_FrontMaterial.ambient * gl_LightModel.ambient;
    for (int i = 0; i < 8; i++) {
        if (i >= n_lights) break;
        vec4 pos = gl_LightSource[i].position;
        vec3 l;
        float att = 1.0;
        if (pos.w != 0.0) {
            vec3 d = pos.xyz / pos.w - p_eye;
            float dist = length(d);
            l = d / dist;
            att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * dist
                         + gl_LightSource[i].quadraticAttenuation * dist * dist);
        } else {
            l = normalize(pos.xyz);
        }
        if (gl_LightSource[i].spotCutoff != 180.0) {
            float s = dot(-l, normalize(gl_LightSource[i].spotDirection));
            if (s < gl_LightSource[i].spotCosCutoff) continue;
            att *= pow(max(s, 0.0), gl_LightSource[i].spotExponent);
        }
        float n_dot_l = dot(n, l);
        c += att * gl_FrontMaterial.ambient * gl_LightSource[i].ambient;
        c += att * max(n_dot_l, 0.0) * gl_FrontMaterial.diffuse * gl_LightSource[i].diffuse;
        if (n_dot_l > 0.0) {
            vec3 h = normalize(l + v);
            c += att * pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess)
                 * gl_FrontMaterial.specular * gl_LightSource[i].specular;
        }
    }
    gl_FragColor = vec4(clamp(c.rgb, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
}
"""


def lit_scene(gl, n_lights, tessellation):
    gl.glClearColor(0.05, 0.05, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    setup_3d(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.12, 1))
    lights = [((2, 2, 3, 1), (0.9, 0.8, 0.7, 1), (1, 1, 1, 1), (1, 0.05, 0.02), None),
              ((-1, 0.5, 1, 0), (0.2, 0.3, 0.6, 1), (0.5, 0.5, 1, 1), (1, 0, 0), None),
              ((0, 3, 0.5, 1), (0.5, 0.5, 0.2, 1), (0.3, 0.3, 0.3, 1), (1, 0, 0.05), ((0, -1, -0.2), 25, 10))]
    for i, (pos, dif, spec, att, spot) in enumerate(lights[:n_lights]):
        L = gl.GL_LIGHT0 + i
        gl.glEnable(L)
        gl.glLightfv(L, gl.GL_POSITION, pos)
        gl.glLightfv(L, gl.GL_DIFFUSE, dif)
        gl.glLightfv(L, gl.GL_SPECULAR, spec)
        gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, att[0])
        gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, att[1])
        gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, att[2])
        if spot:
            gl.glLightfv(L, gl.GL_SPOT_DIRECTION, spot[0])
            gl.glLightf(L, gl.GL_SPOT_CUTOFF, spot[1])
            gl.glLightf(L, gl.GL_SPOT_EXPONENT, spot[2])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.3, 0.2, 0.2, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.4, 0.3, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.02, 0.0, 0.03, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50)
    # a coarse sphere: Gouraud shading would miss the highlights between its vertices
    slices, stacks = tessellation
    gl.glBegin(gl.GL_TRIANGLES)
    for i in range(stacks):
        for j in range(slices):
            quad = []
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                th = np.pi * (i + di) / stacks
                ph = 2 * np.pi * (j + dj) / slices
                quad.append((np.sin(th) * np.cos(ph), np.cos(th), np.sin(th) * np.sin(ph)))
            for k in (0, 2, 1, 0, 3, 2):
                x, y, z = quad[k]
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(x, y, z)
    gl.glEnd()


def phong_program(n_lights, tessellation=(10, 6)):
    def draw(gl):
        if not gl.__name__.startswith("softgl"):     # PyOpenGL on Mesa: the equation in GLSL
            from OpenGL.GL import shaders
            program = shaders.compileProgram(shaders.compileShader(VERTEX, gl.GL_VERTEX_SHADER),
                                             shaders.compileShader(FRAGMENT, gl.GL_FRAGMENT_SHADER))
            gl.glUseProgram(program)
            gl.glUniform1i(gl.glGetUniformLocation(program, "n_lights"), n_lights)
        else:                                          # softgl: the fixed function, per fragment
            gl.glShadeModel(gl.GL_PHONG_WIN)
        lit_scene(gl, n_lights, tessellation)
    return draw


@pytest.mark.parametrize("n_lights", [1, 3])
def test_phong_shading_matches_glsl_on_mesa(compare, n_lights):
    compare(phong_program(n_lights), 128, 96)


def test_phong_differs_from_gouraud_on_a_coarse_sphere(mesa):
    """The comparison above is not the Gouraud image: on this sphere they differ widely."""
    from ..conftest import render_softgl

    def gouraud(gl):
        lit_scene(gl, 3, (10, 6))
    a, b = render_softgl(phong_program(3), 128, 96), render_softgl(gouraud, 128, 96)
    assert (np.abs(a.astype(int) - b.astype(int)).max(axis=2) > 20).sum() > 200


def test_phong_hint_enum_and_extension_string():
    from softgl import gl
    gl.create_context(8, 8)
    gl.glShadeModel(gl.GL_PHONG_WIN)
    assert gl.glGetError() == gl.GL_NO_ERROR and gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_PHONG_WIN
    assert b"GL_WIN_phong_shading" in gl.glGetString(gl.GL_EXTENSIONS)
