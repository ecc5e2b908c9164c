"""Benchmark: a 1M-triangle sphere lit per fragment by a Phong program in GLSL, at 1920x1080.

A scene file for ``softgl bench`` (``python benchmarks/run.py --frames 6 --scene-file
benchmarks/bench_glsl_phong.py``): the same GL program, shaders included, drawn by softgl
and by Mesa llvmpipe in the same run. The program is compiled on the first frame (so the
first frame's time includes the shader compile) and reused after.
"""
import numpy as np

WIDTH, HEIGHT = 1920, 1080
NU, NV = 1000, 500          # 2 * NU * NV = 1,000,000 triangles

VERTEX = """
varying vec3 normal;
varying vec3 position;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    position = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = ftransform();
}
"""
FRAGMENT = """
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - position);
    vec3 r = reflect(-l, n);
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(r, normalize(-position)), 0.0), gl_FrontMaterial.shininess) : 0.0;
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                   + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
}
"""


def _sphere():
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, NU + 1), np.linspace(0, np.pi, NV + 1), indexing="ij")
    nrm = np.stack([np.sin(v) * np.cos(u), np.cos(v), np.sin(v) * np.sin(u)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(NU), np.arange(NV), indexing="ij")
    a = i * (NV + 1) + j
    b, c, d = a + (NV + 1), a + (NV + 2), a + 1
    idx = np.stack([a, b, c, a, c, d], -1).reshape(-1).astype(np.uint32)
    return np.ascontiguousarray(nrm, np.float32), idx


NRM, IDX = _sphere()
_PROGRAM = {}


def _program(gl):
    if gl.__name__ not in _PROGRAM:
        prog = gl.glCreateProgram()
        for src, kind in ((VERTEX, gl.GL_VERTEX_SHADER), (FRAGMENT, gl.GL_FRAGMENT_SHADER)):
            sh = gl.glCreateShader(kind)
            gl.glShaderSource(sh, src)
            gl.glCompileShader(sh)
            gl.glAttachShader(prog, sh)
        gl.glLinkProgram(prog)
        if not gl.glGetProgramiv(prog, gl.GL_LINK_STATUS):
            raise RuntimeError(gl.glGetProgramInfoLog(prog))
        _PROGRAM[gl.__name__] = prog
    return _PROGRAM[gl.__name__]


def draw(gl):
    gl.glClearColor(0.05, 0.05, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -0.45, 0.45, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (3.0, 4.0, 5.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.4, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)
    gl.glTranslatef(0, 0, -3.0)
    gl.glUseProgram(_program(gl))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, NRM)
    gl.glNormalPointer(gl.GL_FLOAT, 0, NRM)
    gl.glDrawElements(gl.GL_TRIANGLES, len(IDX), gl.GL_UNSIGNED_INT, IDX)
    gl.glUseProgram(0)
