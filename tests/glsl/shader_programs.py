"""GLSL programs drawn by softgl and by Mesa in the tests (tests/glsl/test_programs.py).

Each is a function ``draw(GL)`` that compiles its shaders through ``GL`` (softgl.gl or
PyOpenGL on OSMesa) and draws; it raises if a shader fails to compile or link, with the log.
"""
import math

GOURAUD_VS = """
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    float d = max(dot(n, l), 0.0);
    gl_FrontColor = gl_FrontLightProduct[0].ambient + gl_FrontLightProduct[0].diffuse * d
                    + gl_FrontLightModelProduct.sceneColor;
    gl_Position = ftransform();
}
"""
PASS_FS = "void main() { gl_FragColor = gl_Color; }\n"

PHONG_VS = """
varying vec3 normal;
varying vec3 position;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    position = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
"""
PHONG_FS = """
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - position);
    vec3 v = normalize(-position);
    vec3 r = reflect(-l, n);
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(r, v), 0.0), gl_FrontMaterial.shininess) : 0.0;
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                   + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
}
"""
TOON_FS = """
varying vec3 normal;
varying vec3 position;
uniform vec3 base;
uniform float bands[3];
void main() {
    vec3 n = normalize(normal);
    vec3 v = normalize(-position);
    if (abs(dot(n, v)) < 0.3) discard;
    float d = max(dot(n, normalize(gl_LightSource[0].position.xyz - position)), 0.0);
    float k = 0.2;
    for (int i = 0; i < 3; i++) {
        if (d > bands[i]) { k = bands[i] + 0.1; break; }
    }
    gl_FragColor = vec4(base * k, 1.0);
}
"""


def build(GL, vs, fs):
    """A linked program of the two sources (either may be None), made current."""
    prog = GL.glCreateProgram()
    for src, kind in ((vs, GL.GL_VERTEX_SHADER), (fs, GL.GL_FRAGMENT_SHADER)):
        if src is None:
            continue
        sh = GL.glCreateShader(kind)
        GL.glShaderSource(sh, src)
        GL.glCompileShader(sh)
        if not GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS):
            raise RuntimeError(GL.glGetShaderInfoLog(sh))
        GL.glAttachShader(prog, sh)
    GL.glLinkProgram(prog)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        raise RuntimeError(GL.glGetProgramInfoLog(prog))
    GL.glUseProgram(prog)
    return prog


def sphere(GL, stacks=16, slices=24, radius=0.8):
    for i in range(stacks):
        t0, t1 = math.pi * i / stacks, math.pi * (i + 1) / stacks
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            for t in (t0, t1):
                n = (math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p))
                GL.glNormal3f(*n)
                GL.glTexCoord2f(j / slices, t / math.pi)
                GL.glVertex3f(*(radius * c for c in n))
        GL.glEnd()


def lit_scene(GL):
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 32.0)
    GL.glTranslatef(0.0, 0.0, -3.0)
    GL.glRotatef(20, 1, 0, 0)


def gouraud(GL):
    lit_scene(GL)
    build(GL, GOURAUD_VS, PASS_FS)
    sphere(GL)
    GL.glUseProgram(0)


def phong(GL):
    lit_scene(GL)
    build(GL, PHONG_VS, PHONG_FS)
    sphere(GL)
    GL.glUseProgram(0)


def toon(GL):
    lit_scene(GL)
    prog = build(GL, PHONG_VS, TOON_FS)
    GL.glUniform3f(GL.glGetUniformLocation(prog, "base"), 0.9, 0.5, 0.2)
    GL.glUniform1fv(GL.glGetUniformLocation(prog, "bands"), 3, [0.9, 0.5, 0.2])
    sphere(GL)
    GL.glUseProgram(0)
