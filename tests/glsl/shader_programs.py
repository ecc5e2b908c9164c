"""GLSL programs drawn by softgl and by Mesa in the tests (tests/glsl/test_programs.py).

Each is a function ``draw(GL)`` that compiles its shaders through ``GL`` (softgl.gl or
PyOpenGL on OSMesa) and draws; it raises if a shader fails to compile or link, with the log.
"""
import math

from softgl.glsl import link_program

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
    prog = link_program(GL, vs, fs)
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

BLINN_FS = """
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - position);
    vec3 h = normalize(l + normalize(-position));
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), 4.0 * gl_FrontMaterial.shininess) : 0.0;
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                   + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
}
"""

COOK_TORRANCE_FS = """
varying vec3 normal;
varying vec3 position;
uniform float roughness;
uniform float F0;
const float PI = 3.14159265;
float beckmann(float nh, float m) {
    float m2 = m * m;
    float nh2 = max(nh * nh, 1e-4);
    return exp((nh2 - 1.0) / (m2 * nh2)) / (PI * m2 * nh2 * nh2);
}
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - position);
    vec3 v = normalize(-position);
    vec3 h = normalize(l + v);
    float nl = max(dot(n, l), 0.0);
    float nv = max(dot(n, v), 1e-4);
    float nh = max(dot(n, h), 0.0);
    float vh = max(dot(v, h), 1e-4);
    float G = min(1.0, min(2.0 * nh * nv / vh, 2.0 * nh * nl / vh));
    float F = F0 + (1.0 - F0) * pow(1.0 - vh, 5.0);
    float spec = nl > 0.0 ? beckmann(nh, roughness) * G * F / (4.0 * nv * nl) : 0.0;
    vec3 c = gl_FrontMaterial.diffuse.rgb * nl + vec3(spec) * nl;
    gl_FragColor = vec4(c + gl_FrontLightModelProduct.sceneColor.rgb, 1.0);
}
"""

GOOCH_VS = """
uniform vec3 LightPosition;
varying float NdotL;
varying vec3 ReflectVec;
varying vec3 ViewVec;
void main() {
    vec3 ecPos = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 tnorm = normalize(gl_NormalMatrix * gl_Normal);
    vec3 lightVec = normalize(LightPosition - ecPos);
    ReflectVec = normalize(reflect(-lightVec, tnorm));
    ViewVec = normalize(-ecPos);
    NdotL = (dot(lightVec, tnorm) + 1.0) * 0.5;
    gl_Position = ftransform();
}
"""
GOOCH_FS = """
uniform vec3 SurfaceColor;
uniform vec3 WarmColor;
uniform vec3 CoolColor;
uniform float DiffuseWarm;
uniform float DiffuseCool;
varying float NdotL;
varying vec3 ReflectVec;
varying vec3 ViewVec;
void main() {
    vec3 kcool = min(CoolColor + DiffuseCool * SurfaceColor, 1.0);
    vec3 kwarm = min(WarmColor + DiffuseWarm * SurfaceColor, 1.0);
    vec3 kfinal = mix(kcool, kwarm, NdotL);
    float spec = max(dot(normalize(ReflectVec), normalize(ViewVec)), 0.0);
    spec = pow(spec, 32.0);
    gl_FragColor = vec4(min(kfinal + spec, 1.0), 1.0);
}
"""

BRICK_VS = """
uniform vec3 LightPosition;
const float SpecularContribution = 0.3;
const float DiffuseContribution = 1.0 - SpecularContribution;
varying float LightIntensity;
varying vec2 MCposition;
void main() {
    vec3 ecPosition = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 tnorm = normalize(gl_NormalMatrix * gl_Normal);
    vec3 lightVec = normalize(LightPosition - ecPosition);
    vec3 reflectVec = reflect(-lightVec, tnorm);
    vec3 viewVec = normalize(-ecPosition);
    float diffuse = max(dot(lightVec, tnorm), 0.0);
    float spec = 0.0;
    if (diffuse > 0.0) {
        spec = max(dot(reflectVec, viewVec), 0.0);
        spec = pow(spec, 16.0);
    }
    LightIntensity = DiffuseContribution * diffuse + SpecularContribution * spec;
    MCposition = gl_Vertex.xy;
    gl_Position = ftransform();
}
"""
BRICK_FS = """
uniform vec3 BrickColor, MortarColor;
uniform vec2 BrickSize;
uniform vec2 BrickPct;
varying vec2 MCposition;
varying float LightIntensity;
void main() {
    vec3 color;
    vec2 position, useBrick;
    position = MCposition / BrickSize;
    if (fract(position.y * 0.5) > 0.5)
        position.x += 0.5;
    position = fract(position);
    useBrick = step(position, BrickPct);
    color = mix(MortarColor, BrickColor, useBrick.x * useBrick.y);
    color *= LightIntensity;
    gl_FragColor = vec4(color, 1.0);
}
"""


def _uniforms(GL, prog, **values):
    for name, v in values.items():
        loc = GL.glGetUniformLocation(prog, name)
        v = v if isinstance(v, (tuple, list)) else (v,)
        getattr(GL, f"glUniform{len(v)}f")(loc, *v)


def blinn_phong(GL):
    lit_scene(GL)
    build(GL, PHONG_VS, BLINN_FS)
    sphere(GL)
    GL.glUseProgram(0)


def cook_torrance(GL):
    lit_scene(GL)
    prog = build(GL, PHONG_VS, COOK_TORRANCE_FS)
    _uniforms(GL, prog, roughness=0.35, F0=0.2)
    sphere(GL)
    GL.glUseProgram(0)


def gooch(GL):
    lit_scene(GL)
    prog = build(GL, GOOCH_VS, GOOCH_FS)
    _uniforms(GL, prog, LightPosition=(2.0, 3.0, 4.0), SurfaceColor=(0.75, 0.75, 0.75), WarmColor=(0.6, 0.6, 0.0),
              CoolColor=(0.0, 0.0, 0.6), DiffuseWarm=0.45, DiffuseCool=0.45)
    sphere(GL)
    GL.glUseProgram(0)


def brick(GL):
    lit_scene(GL)
    prog = build(GL, BRICK_VS, BRICK_FS)
    _uniforms(GL, prog, LightPosition=(0.0, 0.0, 4.0), BrickColor=(1.0, 0.3, 0.2), MortarColor=(0.85, 0.86, 0.84),
              BrickSize=(0.3, 0.15), BrickPct=(0.9, 0.85))
    GL.glRotatef(-30, 0, 1, 0)
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(0, 0, 1)
    for x, y in ((-1.1, -0.8), (1.1, -0.8), (1.1, 0.8), (-1.1, 0.8)):
        GL.glVertex3f(x, y, 0.0)
    GL.glEnd()
    GL.glUseProgram(0)

NORMAL_MAP_VS = """
attribute vec3 tangent;
varying vec3 light_ts;
varying vec3 view_ts;
varying vec2 uv;
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 t = normalize(gl_NormalMatrix * tangent);
    vec3 b = cross(n, t);
    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 l = gl_LightSource[0].position.xyz - p;
    light_ts = vec3(dot(l, t), dot(l, b), dot(l, n));
    view_ts = vec3(dot(-p, t), dot(-p, b), dot(-p, n));
    uv = gl_MultiTexCoord0.st;
    gl_Position = ftransform();
}
"""
NORMAL_MAP_FS = """
uniform sampler2D normal_map;
varying vec3 light_ts;
varying vec3 view_ts;
varying vec2 uv;
void main() {
    vec3 n = normalize(texture2D(normal_map, uv).xyz * 2.0 - 1.0);
    vec3 l = normalize(light_ts);
    vec3 h = normalize(l + normalize(view_ts));
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(n, h), 0.0), 40.0);
    gl_FragColor = vec4(vec3(0.7, 0.5, 0.3) * d + vec3(0.4) * s + 0.05, 1.0);
}
"""

MULTITEXTURE_FS = """
uniform sampler2D base;
uniform sampler2D detail;
void main() {
    vec4 a = texture2D(base, gl_TexCoord[0].st);
    vec4 b = texture2D(detail, gl_TexCoord[0].st * 3.0);
    gl_FragColor = a * b * 1.5 + vec4(0.05);
}
"""
TEXCOORD_VS = """
void main() {
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""

CUBE_VS = """
varying vec3 r;
void main() {
    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    r = reflect(normalize(p), n);
    gl_Position = ftransform();
}
"""
CUBE_FS = """
uniform samplerCube env;
varying vec3 r;
void main() { gl_FragColor = textureCube(env, r); }
"""


def _texture(GL, unit, image, target=None, mipmap=False, wrap=None):
    import numpy as np
    target = target or GL.GL_TEXTURE_2D
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    name = GL.glGenTextures(1)
    GL.glBindTexture(target, name)
    img = np.ascontiguousarray(image, np.uint8)
    GL.glTexParameteri(target, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR if mipmap else GL.GL_LINEAR)
    GL.glTexParameteri(target, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    if wrap is not None:
        GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_S, wrap)
        GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_T, wrap)
    if mipmap:
        GL.glTexParameteri(target, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    GL.glTexImage2D(target, 0, GL.GL_RGBA, img.shape[1], img.shape[0], 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    return name


def _bumps(n=32):
    """A normal map of round bumps, RGBA8."""
    import numpy as np
    y, x = np.mgrid[0:n, 0:n] / n
    hx, hy = np.cos(2 * np.pi * 4 * x) * 0.6, np.cos(2 * np.pi * 4 * y) * 0.6
    nrm = np.stack([-hx, -hy, np.ones_like(x)], -1)
    nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
    rgba = np.concatenate([(nrm * 0.5 + 0.5) * 255, np.full((n, n, 1), 255)], -1)
    return np.round(rgba).astype(np.uint8)


def _checker(n=16, a=(230, 200, 60, 255), b=(40, 90, 160, 255)):
    import numpy as np
    y, x = np.mgrid[0:n, 0:n]
    return np.where(((x // 4 + y // 4) % 2)[..., None] == 0, a, b).astype(np.uint8)


def _gradient(n=16):
    import numpy as np
    y, x = np.mgrid[0:n, 0:n] / (n - 1)
    return np.round(np.stack([x, y, 1 - x, np.ones_like(x)], -1) * 255).astype(np.uint8)


def _plane(GL, tangent_loc=None, size=1.0):
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(0, 0, 1)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        if tangent_loc is not None:
            GL.glVertexAttrib3f(tangent_loc, 1.0, 0.0, 0.0)
        GL.glTexCoord2f(s, t)
        GL.glVertex3f((2 * s - 1) * size, (2 * t - 1) * size * 0.75, 0.0)
    GL.glEnd()


def normal_map(GL):
    lit_scene(GL)
    _texture(GL, 0, _bumps(), wrap=GL.GL_REPEAT)
    prog = build(GL, NORMAL_MAP_VS, NORMAL_MAP_FS)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "normal_map"), 0)
    GL.glRotatef(-35, 1, 0, 0)
    _plane(GL, GL.glGetAttribLocation(prog, "tangent"))
    GL.glUseProgram(0)


def multitexture(GL):
    lit_scene(GL)
    _texture(GL, 0, _gradient())
    _texture(GL, 1, _checker(), mipmap=True, wrap=GL.GL_REPEAT)
    prog = build(GL, TEXCOORD_VS, MULTITEXTURE_FS)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "base"), 0)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "detail"), 1)
    GL.glRotatef(-50, 1, 0, 0)
    _plane(GL, size=1.2)
    GL.glUseProgram(0)


def cube_reflection(GL):
    import numpy as np
    lit_scene(GL)
    GL.glActiveTexture(GL.GL_TEXTURE2)
    name = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, name)
    colours = [(220, 60, 60), (60, 220, 60), (60, 60, 220), (220, 220, 60), (60, 220, 220), (220, 60, 220)]
    for face, rgb in enumerate(colours):
        img = np.zeros((8, 8, 4), np.uint8)
        img[...] = (*rgb, 255)
        img[::2, ::2, :3] //= 2          # a pattern on each face
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA,
                        GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    prog = build(GL, CUBE_VS, CUBE_FS)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "env"), 2)
    sphere(GL, 24, 32)
    GL.glUseProgram(0)

SHADOW_VS = """
varying vec4 shadow_coord;
varying float light;
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);
    light = max(dot(n, normalize(gl_LightSource[0].position.xyz - p)), 0.0);
    shadow_coord = gl_TextureMatrix[1] * gl_Vertex;
    gl_Position = ftransform();
}
"""
SHADOW_FS = """
uniform sampler2DShadow shadow_map;
varying vec4 shadow_coord;
varying float light;
void main() {
    float lit = shadow2DProj(shadow_map, shadow_coord).r;
    gl_FragColor = vec4(vec3(0.15) + vec3(0.8, 0.75, 0.6) * light * lit, 1.0);
}
"""


def _box(GL, x0, y0, z0, x1, y1, z1):
    faces = (((0, 0, 1), [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]),
             ((0, 0, -1), [(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)]),
             ((1, 0, 0), [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)]),
             ((-1, 0, 0), [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)]),
             ((0, 1, 0), [(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)]))
    GL.glBegin(GL.GL_QUADS)
    for n, corners in faces:
        GL.glNormal3f(*n)
        for v in corners:
            GL.glVertex3f(*v)
    GL.glEnd()


def _shadow_scene(GL):
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(0, 1, 0)
    for x, z in ((-2, -2), (-2, 2), (2, 2), (2, -2)):
        GL.glVertex3f(x, 0.0, z)
    GL.glEnd()
    _box(GL, -0.4, 0.0, -0.4, 0.4, 0.8, 0.4)


def _light_view(GL):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 12.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -5.0)
    GL.glRotatef(60, 1, 0, 0)
    GL.glRotatef(30, 0, 1, 0)


def shadow_map(GL, width=96, height=72):
    import numpy as np
    size = 128
    GL.glActiveTexture(GL.GL_TEXTURE1)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_DEPTH_COMPONENT24, size, size, 0, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT,
                    None)
    for pname, value in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST), (GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST),
                         (GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE), (GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE),
                         (GL.GL_TEXTURE_COMPARE_MODE, GL.GL_COMPARE_R_TO_TEXTURE),
                         (GL.GL_TEXTURE_COMPARE_FUNC, GL.GL_LEQUAL), (GL.GL_DEPTH_TEXTURE_MODE, GL.GL_LUMINANCE)):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, value)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_TEXTURE_2D, tex, 0)
    GL.glDrawBuffer(GL.GL_NONE)
    GL.glReadBuffer(GL.GL_NONE)
    GL.glViewport(0, 0, size, size)
    GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
    GL.glPolygonOffset(2.0, 4.0)
    _light_view(GL)
    _shadow_scene(GL)
    GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
    # the texture matrix of unit 1 takes object (= world) coordinates to the shadow map's
    proj = np.array(GL.glGetFloatv(GL.GL_PROJECTION_MATRIX), np.float64).reshape(4, 4)
    view = np.array(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glViewport(0, 0, width, height)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glTranslatef(0.5, 0.5, 0.5)
    GL.glScalef(0.5, 0.5, 0.5)
    GL.glMultMatrixf(proj)
    GL.glMultMatrixf(view)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 12.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, -0.3, -4.0)
    GL.glRotatef(25, 1, 0, 0)
    GL.glRotatef(-20, 0, 1, 0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.0, 5.0, 3.0, 1.0))
    prog = build(GL, SHADOW_VS, SHADOW_FS)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "shadow_map"), 1)
    _shadow_scene(GL)
    GL.glUseProgram(0)


BLUR_FS = """
uniform sampler2D source;
uniform vec2 offset;
void main() {
    vec2 uv = gl_TexCoord[0].st;
    vec4 c = texture2D(source, uv) * 0.4;
    c += (texture2D(source, uv + offset) + texture2D(source, uv - offset)) * 0.2;
    c += (texture2D(source, uv + 2.0 * offset) + texture2D(source, uv - 2.0 * offset)) * 0.1;
    gl_FragColor = c;
}
"""


def _colour_target(GL, width, height):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D, tex, 0)
    return fbo, tex


def _flat_view(GL, grey=0.0):
    """Clear the colour buffer to ``grey`` and draw in normalised device coordinates."""
    GL.glClearColor(grey, grey, grey, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _screen_quad(GL):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        GL.glTexCoord2f(s, t)
        GL.glVertex2f(2 * s - 1, 2 * t - 1)
    GL.glEnd()


def blur(GL, width=96, height=72):
    # the scene, drawn into the first object
    fbo_a, tex_a = _colour_target(GL, width, height)
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, width, 0, height, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.8, 0.2)
    GL.glVertex2f(10, 8)
    GL.glColor3f(0.2, 0.9, 0.4)
    GL.glVertex2f(80, 20)
    GL.glColor3f(0.9, 0.2, 0.6)
    GL.glVertex2f(40, 64)
    GL.glEnd()
    # the horizontal pass into the second, the vertical one into the window
    fbo_b, tex_b = _colour_target(GL, width, height)
    prog = build(GL, TEXCOORD_VS, BLUR_FS)
    GL.glUniform1i(GL.glGetUniformLocation(prog, "source"), 0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex_a)
    GL.glUniform2f(GL.glGetUniformLocation(prog, "offset"), 1.0 / width, 0.0)
    _screen_quad(GL)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex_b)
    GL.glUniform2f(GL.glGetUniformLocation(prog, "offset"), 0.0, 1.0 / height)
    _screen_quad(GL)
    GL.glUseProgram(0)

# Every built-in function of GLSL 1.20 section 8 on a grid of inputs, three per program, read
# back as colours: x runs 0..1 across the window, y 0..1 up it (scales avoid the exact ties
# where float32 and float64 could step apart)
FUNCTION_GROUPS = {
    "angle": ("radians(x * 57.0)", "degrees(y) / 57.5", "sin(x * 6.1) * 0.5 + 0.5"),
    "trig": ("cos(y * 6.3) * 0.5 + 0.5", "tan(x * 1.3 - 0.65) * 0.5 + 0.5", "asin(x * 1.98 - 0.99) / 3.2 + 0.5"),
    "inverse_trig": ("acos(y * 1.98 - 0.99) / 3.2", "atan(y * 2.0 - 0.97, x * 2.0 - 1.03) / 6.4 + 0.5",
                     "atan(x * 4.1 - 2.0) / 3.2 + 0.5"),
    "exponential": ("pow(x + 0.01, y * 3.7 + 0.3)", "(exp(x) - 1.0) / 1.72", "log(y + 0.1) / 2.5 + 0.92"),
    "exponential2": ("(exp2(x * 1.3) - 1.0) / 1.47", "log2(y * 3.1 + 0.9) / 2.0",
                     "sqrt(x) * inversesqrt(y + 0.3) * 0.5"),
    "common": ("abs(x - 0.51) * 1.9", "sign(y - 0.503) * 0.5 + 0.5", "floor(x * 5.13) / 5.0"),
    "common2": ("ceil(y * 4.13) / 5.0", "fract(x * 3.31)", "mod(y * 3.07, 0.71) / 0.71"),
    "common3": ("min(x, y)", "max(x * 0.9, y * 0.8)", "clamp(x * 2.03 - 0.5, 0.2, 0.8)"),
    "common4": ("mix(x, y, 0.3)", "step(0.413, x)", "smoothstep(0.21, 0.79, y)"),
    "vector_forms": ("mix(vec2(x, y), vec2(y, x), vec2(0.25, 0.75)).x", "clamp(vec2(x, y) * 1.3, vec2(0.1), "
                     "vec2(0.9, 0.7)).y", "max(vec3(x, y, 0.2), 0.35).z"),
    "geometric": ("length(vec2(x, y)) / 1.42", "distance(vec3(x, y, 0.2), vec3(0.5, 0.41, 0.0))",
                  "dot(vec3(x, y, 1.0), vec3(0.3, 0.4, 0.1))"),
    "geometric2": ("cross(vec3(x, 0.3, y), vec3(0.2, y, 0.7)).x * 0.5 + 0.5",
                   "normalize(vec3(x - 0.49, y - 0.52, 0.3)).x * 0.5 + 0.5",
                   "faceforward(vec2(0.6, 0.3), vec2(x - 0.47, y - 0.53), vec2(0.5, -0.2)).x * 0.5 + 0.5"),
    "geometric3": ("reflect(normalize(vec3(x - 0.5, -1.0, y)), vec3(0.0, 1.0, 0.0)).y",
                   "refract(normalize(vec3(x - 0.48, -1.0, 0.2)), vec3(0.0, 1.0, 0.0), 0.66 + y * 0.6).x + 0.5",
                   "length(refract(vec2(1.0, 0.0), vec2(0.0, 1.0), y * 2.0))"),
    "matrix": ("(mat2(x, y, 0.3, 0.6) * vec2(0.5, 0.7)).x", "matrixCompMult(mat3(x), mat3(y))[0][0]",
               "(vec3(x, y, 1.0) * mat3(0.1, 0.2, 0.3, 0.4, 0.1, 0.2, 0.3, 0.2, 0.1)).z"),
    "matrix120": ("transpose(mat2x3(x, y, 0.1, 0.2, 0.3, 0.4))[2][0]",
                  "outerProduct(vec2(x, y), vec3(0.5, 0.8, 0.3))[1][1]",
                  "(mat3x2(0.2, 0.3, 0.4, 0.5, 0.6, 0.7) * vec3(x, y, 0.5)).y * 0.8"),
    "relational": ("float(any(lessThan(vec2(x, y), vec2(0.3, 0.61))))",
                   "float(all(greaterThanEqual(vec3(x, y, 0.5), vec3(0.21, 0.33, 0.5))))",
                   "float(any(not(equal(ivec2(int(x * 3.1), 1), ivec2(1, int(y * 2.2))))))"),
    "relational2": ("float(lessThanEqual(vec2(x, y), vec2(0.52)).y) * 0.5 + float(greaterThan(vec2(x), vec2(0.7)).x) "
                    "* 0.5", "float(notEqual(bvec2(x > 0.5, y > 0.5), bvec2(true)).x)", "noise1(x) + 0.5"),
}


def function_grid(group):
    r, g, b = FUNCTION_GROUPS[group]
    version = "#version 120\n" if group == "matrix120" else ""
    fs = (f"{version}void main() {{\n    float x = (gl_FragCoord.x - 0.5) / 95.0;\n"
          f"    float y = (gl_FragCoord.y - 0.5) / 71.0;\n"
          f"    gl_FragColor = vec4({r}, {g}, {b}, 1.0);\n}}\n")

    def draw(GL):
        GL.glClearColor(0, 0, 0, 1)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        build(GL, None, fs)
        _screen_quad(GL)
        GL.glUseProgram(0)
    draw.__name__ = f"functions_{group}"
    return draw


DERIVATIVE_VS = """
varying vec2 p;
void main() { p = gl_Vertex.xy; gl_Position = ftransform(); }
"""
DERIVATIVE_FS = """
varying vec2 p;
void main() {
    float q = p.x * p.x * 3.0 + p.y * 0.5;
    gl_FragColor = vec4(dFdx(q) * 2.5 + 0.5, dFdy(q) * 2.5 + 0.5, fwidth(p.x * p.y) * 8.0, 1.0);
}
"""


def derivatives(GL):
    lit_scene(GL)
    build(GL, DERIVATIVE_VS, DERIVATIVE_FS)
    GL.glRotatef(-40, 1, 0, 0)
    GL.glRotatef(20, 0, 0, 1)
    _plane(GL, size=1.1)
    GL.glUseProgram(0)


FRAG_DEPTH_FS = """
uniform int which;
void main() {
    if (which == 0) {
        gl_FragColor = vec4(0.1, 0.8, 0.2, 1.0);
        gl_FragDepth = (gl_FragCoord.x - 0.5) / 96.0;
    } else {
        gl_FragColor = vec4(0.2, 0.3, 0.9, 1.0);
        gl_FragDepth = 1.0 - (gl_FragCoord.y - 0.5) / 72.0;
    }
}
"""


def frag_depth(GL):
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    prog = build(GL, TEXCOORD_VS, FRAG_DEPTH_FS)
    for which in (0, 1):
        GL.glUniform1i(GL.glGetUniformLocation(prog, "which"), which)
        _screen_quad(GL)
    GL.glUseProgram(0)


FACING_FS = """
void main() {
    gl_FragColor = gl_FrontFacing ? vec4(fract(gl_FragCoord.xy / 16.0), 0.3, 1.0) : vec4(0.1, 0.2, 0.9, 1.0);
}
"""


def facing_and_coord(GL):
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    build(GL, TEXCOORD_VS, FACING_FS)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    for v in ((-0.9, -0.9), (0.0, -0.9), (-0.45, 0.8), (0.1, -0.9), (0.5, 0.8), (0.9, -0.9)):
        GL.glVertex2f(*v)
    GL.glEnd()
    GL.glUseProgram(0)


# GL's lighting equation for light 0 (positional, no attenuation, no spot) and the front
# material, with GL's infinite-viewer half vector: the fixed function written in GLSL
FIXED_FUNCTION_VS = """
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 l = normalize(gl_LightSource[0].position.xyz - p);
    float d = dot(n, l);
    vec4 c = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient;
    if (d > 0.0) {
        vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
        c += gl_FrontLightProduct[0].diffuse * d;
        float nh = max(dot(n, h), 0.0);
        c += gl_FrontLightProduct[0].specular * pow(nh, gl_FrontMaterial.shininess);
    }
    c.a = gl_FrontMaterial.diffuse.a;
    gl_FrontColor = c;
    gl_Position = ftransform();
}
"""


def fixed_function_in_glsl(GL):
    lit_scene(GL)
    build(GL, FIXED_FUNCTION_VS, PASS_FS)
    sphere(GL)
    GL.glUseProgram(0)


def fixed_function(GL):
    """:func:`fixed_function_in_glsl` drawn by GL's fixed function."""
    lit_scene(GL)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    sphere(GL)
    GL.glDisable(GL.GL_LIGHTING)


ATTRIBUTE_VS = """
uniform float tween;
attribute vec3 position;
attribute vec3 tweened;
attribute vec3 color;
varying vec4 base_color;
void main() {
    gl_Position = gl_ModelViewProjectionMatrix * mix(vec4(position, 1.0), vec4(tweened, 1.0), tween);
    base_color = vec4(color, 1.0);
}
"""
ATTRIBUTE_FS = "varying vec4 base_color;\nvoid main() { gl_FragColor = base_color; }\n"
# (position, tweened, colour) per vertex, interleaved, as in Mike Fletcher's PyOpenGL shader tutorials
TUTORIAL_VERTICES = [
    [0, 1, 0, 1, 3, 0, 0, 1, 0], [-1, -1, 0, -3, -1, 0, 1, 1, 0], [1, -1, 0, 1, -1, 0, 0, 1, 1],
    [2, -1, 0, 2, -1, 0, 1, 0, 0], [4, -1, 0, 4, -1, 0, 0, 1, 0], [4, 1, 0, 4, 9, 0, 0, 0, 1],
    [2, -1, 0, 2, -1, 0, 1, 0, 0], [4, 1, 0, 1, 3, 0, 0, 0, 1], [2, 1, 0, 1, -1, 0, 0, 1, 1]]


def attribute_arrays(GL):
    """Generic attributes from an interleaved buffer object (glVertexAttribPointer offsets)."""
    import ctypes
    import numpy as np
    GL.glClearColor(0.1, 0.1, 0.1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-5, 5, -3, 4, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    prog = build(GL, ATTRIBUTE_VS, ATTRIBUTE_FS)
    data = np.array(TUTORIAL_VERTICES, np.float32)
    buf = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buf)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, data.nbytes, data, GL.GL_STATIC_DRAW)
    GL.glUniform1f(GL.glGetUniformLocation(prog, "tween"), 0.35)
    for name, offset in (("position", 0), ("tweened", 12), ("color", 24)):
        loc = GL.glGetAttribLocation(prog, name)
        GL.glEnableVertexAttribArray(loc)
        GL.glVertexAttribPointer(loc, 3, GL.GL_FLOAT, GL.GL_FALSE, 36, ctypes.c_void_p(offset))
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 9)
    for name in ("position", "tweened", "color"):
        GL.glDisableVertexAttribArray(GL.glGetAttribLocation(prog, name))
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glUseProgram(0)


POINTS_VS = """
uniform float scale;
void main() {
    gl_FrontColor = gl_Color;
    gl_PointSize = scale * (1.0 + gl_Vertex.x * 0.5 + 0.5);
    gl_Position = ftransform();
}
"""
POINTS_FS = """#version 120
void main() {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
    gl_FragColor = vec4(gl_Color.rgb * (1.0 - dot(d, d) * 2.0), 1.0);
}
"""


def points_and_lines(GL):
    """Points sized by gl_PointSize, round through gl_PointCoord, and lines, with a program."""
    _flat_view(GL, 0.1)
    GL.glEnable(GL.GL_VERTEX_PROGRAM_POINT_SIZE)
    GL.glEnable(GL.GL_POINT_SPRITE)
    prog = build(GL, POINTS_VS, POINTS_FS)
    GL.glUniform1f(GL.glGetUniformLocation(prog, "scale"), 9.0)
    GL.glBegin(GL.GL_POINTS)
    for k in range(5):
        GL.glColor3f(0.3 + 0.15 * k, 0.9 - 0.15 * k, 0.5)
        GL.glVertex2f(-0.8 + 0.4 * k + 0.013, 0.45 + 0.011 * k)
    GL.glEnd()
    GL.glDisable(GL.GL_POINT_SPRITE)
    GL.glDisable(GL.GL_VERTEX_PROGRAM_POINT_SIZE)
    build(GL, TEXCOORD_VS, PASS_FS)
    # legacy points (no sprite): whole-pixel squares of glPointSize at llvmpipe's snapped centres
    for k in range(5):
        GL.glPointSize(1.0 + 1.5 * k)
        GL.glBegin(GL.GL_POINTS)
        GL.glColor3f(0.9, 0.3 + 0.1 * k, 0.2)
        GL.glVertex2f(-0.8 + 0.4 * k + 0.021 * k, 0.05 + 0.013 * k)
        GL.glEnd()
    GL.glPointSize(1.0)
    GL.glLineWidth(3.0)
    GL.glBegin(GL.GL_LINES)
    GL.glColor3f(1.0, 0.5, 0.2)
    GL.glVertex2f(-0.9, -0.1)
    GL.glColor3f(0.2, 0.5, 1.0)
    GL.glVertex2f(0.9, -0.3)
    GL.glColor3f(0.9, 0.9, 0.3)
    GL.glVertex2f(-0.5, -0.9)
    GL.glVertex2f(-0.3, 0.1)
    GL.glEnd()
    GL.glLineWidth(1.0)
    GL.glUseProgram(0)


TWO_SIDE_VS = """
void main() {
    gl_FrontColor = vec4(0.9, 0.6, 0.2, 1.0) * (0.5 + 0.5 * gl_Vertex.y);
    gl_BackColor = vec4(0.2, 0.5, 0.9, 1.0);
    gl_Position = ftransform();
}
"""


def two_sided_colour(GL):
    """GL_VERTEX_PROGRAM_TWO_SIDE: back faces get gl_BackColor as gl_Color."""
    _flat_view(GL, 0.0)
    GL.glEnable(GL.GL_VERTEX_PROGRAM_TWO_SIDE)
    build(GL, TWO_SIDE_VS, PASS_FS)
    GL.glBegin(GL.GL_TRIANGLES)
    for v in ((-0.9, -0.9), (0.0, -0.9), (-0.45, 0.8), (0.1, -0.9), (0.5, 0.8), (0.9, -0.9)):
        GL.glVertex2f(*v)
    GL.glEnd()
    GL.glDisable(GL.GL_VERTEX_PROGRAM_TWO_SIDE)
    GL.glUseProgram(0)


ARRAY_TYPES_FS = """#version 120
uniform vec2[2] offsets;
struct Band { float edge; vec3 colour; };
void main() {
    float[3] w = float[3](0.2, 0.5, 0.3);
    Band[2] bands;
    bands[0] = Band(0.4, vec3(0.9, 0.3, 0.2));
    bands[1] = Band(0.7, vec3(0.2, 0.6, 0.9));
    float x = (gl_FragCoord.x - 0.5) / 95.0 + offsets[1].x;
    vec3 c = vec3(w[0] + w.length() * 0.1);
    for (int i = 0; i < 2; i++)
        if (x > bands[i].edge) c = bands[i].colour * w[i + 1] * 2.0;
    gl_FragColor = vec4(c, 1.0);
}
"""


def array_types(GL):
    """GLSL 1.20's array types (``float[3] w``), array constructors, .length(), arrays of structs."""
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    prog = build(GL, None, ARRAY_TYPES_FS)
    GL.glUniform2fv(GL.glGetUniformLocation(prog, "offsets"), 2, [0.0, 0.0, 0.05, 0.0])
    _screen_quad(GL)
    GL.glUseProgram(0)


CLIP_VERTEX_VS = """
void main() {
    gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""


def clip_vertex(GL):
    """User clip planes against gl_ClipVertex."""
    lit_scene(GL)
    GL.glClipPlane(GL.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.1))
    GL.glEnable(GL.GL_CLIP_PLANE0)
    build(GL, CLIP_VERTEX_VS, PASS_FS)
    GL.glColor3f(0.8, 0.6, 0.2)
    sphere(GL)
    GL.glUseProgram(0)
    GL.glDisable(GL.GL_CLIP_PLANE0)


# Multiple render targets: a deferred-shading lab. The first pass writes a G-buffer of three
# colour attachments at once (albedo, the eye-space normal, the eye-space position), the
# second lights each pixel from it; the window then shows the result beside the three buffers
GBUFFER_VS = """
varying vec3 normal;
varying vec3 position;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    position = (gl_ModelViewMatrix * gl_Vertex).xyz;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
"""
GBUFFER_FS = """
varying vec3 normal;
varying vec3 position;
void main() {
    gl_FragData[0] = vec4(gl_Color.rgb, 1.0);
    gl_FragData[1] = vec4(normalize(normal) * 0.5 + 0.5, 1.0);
    gl_FragData[2] = vec4(position * vec3(0.5, 0.5, 0.25) + vec3(0.5, 0.5, 1.0), 1.0);
}
"""
DEFERRED_FS = """
uniform sampler2D albedo, normals, positions;
void main() {
    vec2 uv = gl_TexCoord[0].st;
    vec3 a = texture2D(albedo, uv).rgb;
    vec3 n = normalize(texture2D(normals, uv).xyz * 2.0 - 1.0);
    vec3 p = (texture2D(positions, uv).xyz - vec3(0.5, 0.5, 1.0)) / vec3(0.5, 0.5, 0.25);
    vec3 l = normalize(vec3(1.5, 2.0, 1.0) - p);
    vec3 h = normalize(l + normalize(-p));
    float lit = texture2D(normals, uv).a;
    vec3 c = a * (0.15 + max(dot(n, l), 0.0)) + vec3(0.6) * pow(max(dot(n, h), 0.0), 24.0);
    gl_FragColor = vec4(mix(vec3(0.1, 0.1, 0.2), c, lit), 1.0);
}
"""


def _targets(GL, width, height, count):
    """A framebuffer object of ``count`` RGBA8 colour textures and a depth renderbuffer."""
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    textures = []
    for k in range(count):
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
        for pname, value in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST), (GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST),
                             (GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE), (GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, value)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0 + k, GL.GL_TEXTURE_2D, tex, 0)
        textures.append(tex)
    depth = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, width, height)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    return fbo, textures


def _gbuffer_scene(GL):
    """A sphere, a box and a floor in colours of their own."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.1, -2.4)
    GL.glRotatef(25, 1, 0, 0)
    GL.glColor3f(0.9, 0.4, 0.2)
    sphere(GL, radius=0.6)
    GL.glColor3f(0.3, 0.8, 0.4)
    GL.glPushMatrix()
    GL.glTranslatef(0.9, 0.0, 0.2)
    GL.glRotatef(30, 0, 1, 0)
    _box(GL, -0.25, -0.6, -0.25, 0.25, 0.1, 0.25)
    GL.glPopMatrix()
    GL.glColor3f(0.6, 0.6, 0.7)
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(0, 1, 0)
    for x, z in ((-1.6, -1.4), (-1.6, 1.0), (1.6, 1.0), (1.6, -1.4)):
        GL.glVertex3f(x, -0.6, z)
    GL.glEnd()


def _panel(GL, x, y, w, h):
    GL.glViewport(x, y, w, h)
    _screen_quad(GL)


def deferred_shading(GL, width=96, height=72):
    size_w, size_h = width // 2, height // 2
    fbo, (albedo, normals, positions) = _targets(GL, size_w, size_h, 3)
    GL.glDrawBuffers(3, [GL.GL_COLOR_ATTACHMENT0, GL.GL_COLOR_ATTACHMENT1, GL.GL_COLOR_ATTACHMENT2])
    GL.glViewport(0, 0, size_w, size_h)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)       # clears all three
    GL.glEnable(GL.GL_DEPTH_TEST)
    build(GL, GBUFFER_VS, GBUFFER_FS)
    _gbuffer_scene(GL)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glClearColor(0.2, 0.2, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    prog = build(GL, TEXCOORD_VS, DEFERRED_FS)
    for unit, (name, tex) in enumerate((("albedo", albedo), ("normals", normals), ("positions", positions))):
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glUniform1i(GL.glGetUniformLocation(prog, name), unit)
    _panel(GL, 0, size_h, size_w, size_h)           # lit, top left
    GL.glUseProgram(0)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    for tex, x, y in ((albedo, size_w, size_h), (normals, 0, 0), (positions, size_w, 0)):
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        _panel(GL, x, y, size_w, size_h)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glViewport(0, 0, width, height)


MRT_ORDER_FS = """
void main() {
    vec2 p = gl_FragCoord.xy / vec2(32.0, 72.0);
    gl_FragData[0] = vec4(p, 0.2, 1.0);
    gl_FragData[1] = vec4(1.0 - p.x, 0.3, p.y, 1.0);
    gl_FragData[2] = vec4(0.8, p.yx, 0.5);
}
"""
MRT_COLOR_FS = """
void main() { gl_FragColor = vec4(gl_Color.rgb * 0.8, 0.6); }
"""


def _show(GL, textures, width, height):
    """The textures side by side in the window, left to right."""
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glUseProgram(0)
    GL.glDisable(GL.GL_BLEND)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glClearColor(0.2, 0.2, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    w = width // len(textures)
    for k, tex in enumerate(textures):
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        _panel(GL, k * w, 0, w, height)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glViewport(0, 0, width, height)


def mrt_order_and_none(GL, width=96, height=72):
    """glDrawBuffers in another order, with a GL_NONE: gl_FragData[k] goes to the k-th name."""
    fbo, textures = _targets(GL, width // 3, height, 3)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)                  # attachment 0 only: the draw buffer
    GL.glDrawBuffers(3, [GL.GL_COLOR_ATTACHMENT2, GL.GL_NONE, GL.GL_COLOR_ATTACHMENT1])
    GL.glViewport(0, 0, width // 3, height)
    GL.glClearColor(0.0, 0.5, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)                  # attachments 2 and 1
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    build(GL, TEXCOORD_VS, MRT_ORDER_FS)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex2f(-0.9, -0.9); GL.glVertex2f(0.9, -0.6); GL.glVertex2f(-0.2, 0.9)
    GL.glEnd()
    _show(GL, textures, width, height)


def mrt_fragcolor_fixed_function_and_blending(GL, width=96, height=72):
    """gl_FragColor, the fixed function and glClear write every draw buffer; blending reads
    each buffer's own colour."""
    fbo, textures = _targets(GL, width // 2, height, 2)
    GL.glDrawBuffers(2, [GL.GL_COLOR_ATTACHMENT0, GL.GL_COLOR_ATTACHMENT1])
    GL.glViewport(0, 0, width // 2, height)
    GL.glClearColor(0.1, 0.2, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glDrawBuffer(GL.GL_COLOR_ATTACHMENT1)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glColor3f(0.9, 0.9, 0.1)
    GL.glRectf(-1, -1, 0, 1)                            # one buffer differs from the other
    GL.glDrawBuffers(2, [GL.GL_COLOR_ATTACHMENT0, GL.GL_COLOR_ATTACHMENT1])
    GL.glColor3f(0.8, 0.2, 0.3)
    GL.glRectf(-0.8, -0.8, 0.8, -0.2)                   # the fixed function, into both
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    build(GL, None, MRT_COLOR_FS)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.2, 1.0, 0.6); GL.glVertex2f(-0.9, 0.0)
    GL.glColor3f(1.0, 0.5, 0.1); GL.glVertex2f(0.9, 0.1)
    GL.glColor3f(0.6, 0.3, 1.0); GL.glVertex2f(0.1, 0.95)
    GL.glEnd()
    _show(GL, textures, width, height)


# A program with one shader: GL's fixed-function processing runs the other stage (GL 2.0
# section 2.15). A fragment shader alone reads what GL's lighting, texture coordinate
# generation and fog coordinate give; a vertex shader alone feeds GL's texturing and fog
FRAGMENT_ONLY_FS = """
void main() {
    float bands = floor(gl_Color.r * 4.0) / 4.0;
    vec2 st = gl_TexCoord[1].st;
    float ring = step(0.5, fract(st.s * 6.0)) * 0.25;
    gl_FragColor = vec4(bands + ring, gl_Color.g, gl_SecondaryColor.b + gl_FogFragCoord * 0.1, 1.0);
}
"""


def fragment_only(GL):
    """Two-sided lighting by two lights (one a spot), sphere-map texture coordinates on unit 1
    and the fog distance, all from GL's fixed-function vertex stage."""
    lit_scene(GL)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_LIGHT1)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-1.0, 0.5, 1.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPOT_DIRECTION, (0.5, -0.2, -1.0))
    GL.glLightf(GL.GL_LIGHT1, GL.GL_SPOT_CUTOFF, 30.0)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.2, 0.9, 0.4, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.1, 0.2, 0.9, 1.0))
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_SPHERE_MAP)
    GL.glTexGeni(GL.GL_T, GL.GL_TEXTURE_GEN_MODE, GL.GL_SPHERE_MAP)
    GL.glEnable(GL.GL_TEXTURE_GEN_S)
    GL.glEnable(GL.GL_TEXTURE_GEN_T)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    build(GL, None, FRAGMENT_ONLY_FS)
    sphere(GL)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glBegin(GL.GL_TRIANGLES)         # a back face: the back material
    GL.glNormal3f(0, 0, 1)
    GL.glVertex3f(-1.0, -0.8, 0.5); GL.glVertex3f(-0.6, -0.2, 0.5); GL.glVertex3f(-0.2, -0.8, 0.5)
    GL.glEnd()
    GL.glUseProgram(0)


VERTEX_ONLY_VS = """
void main() {
    vec4 p = gl_Vertex;
    p.z += 0.15 * sin(p.x * 4.0);
    gl_Position = gl_ModelViewProjectionMatrix * p;
    float d = max(dot(normalize(gl_NormalMatrix * gl_Normal), vec3(0.0, 0.0, 1.0)), 0.0);
    gl_FrontColor = vec4(vec3(0.3 + 0.7 * d), 1.0);
    gl_FrontSecondaryColor = vec4(0.0, 0.0, 0.3 * d * d, 0.0);
    gl_TexCoord[0] = gl_MultiTexCoord0 * 2.0;
    gl_TexCoord[1] = vec4(gl_Vertex.xy * 0.5 + 0.5, 0.0, 1.0);
    gl_FogFragCoord = length((gl_ModelViewMatrix * p).xyz) - 1.5;
}
"""


def vertex_only(GL):
    """A vertex shader's colours and coordinates through GL's texture environments on two
    units (MODULATE, then ADD), the colour sum and linear fog."""
    lit_scene(GL)
    _texture(GL, 0, _checker(), wrap=GL.GL_REPEAT)
    _texture(GL, 1, _gradient())
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glEnable(GL.GL_COLOR_SUM)
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
    GL.glFogf(GL.GL_FOG_START, 0.5)
    GL.glFogf(GL.GL_FOG_END, 2.5)
    GL.glFogfv(GL.GL_FOG_COLOR, (0.5, 0.1, 0.3, 1.0))
    build(GL, VERTEX_ONLY_VS, None)
    sphere(GL)
    GL.glUseProgram(0)
