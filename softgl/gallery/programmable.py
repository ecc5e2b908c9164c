"""Gallery figures for the programmable pipeline: the lighting chapter's models written as GLSL
vertex and fragment shaders, drawn through ``softgl.gl`` as a course lab draws them."""
from ..glsl import link_program
from . import Figure
from .lighting import _begin, _panels, _sphere

SECTION = "The programmable pipeline (GLSL)"

PER_VERTEX = """
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;
    gl_FrontColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                    + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
    gl_Position = ftransform();
}
"""
PASS_COLOUR = "void main() { gl_FragColor = gl_Color; }\n"

EYE_SPACE = """
varying vec3 normal;
varying vec3 position;
varying vec3 model;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    position = vec3(gl_ModelViewMatrix * gl_Vertex);
    model = gl_Vertex.xyz;
    gl_Position = ftransform();
}
"""
PHONG = """
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    vec3 r = reflect(-l, n);
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(r, normalize(-position)), 0.0), gl_FrontMaterial.shininess / 4.0) : 0.0;
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                   + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
}
"""
TOON = """
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    if (dot(n, normalize(-position)) < 0.3)
        discard;                               // the outline: the black background shows through
    float d = max(dot(n, normalize(gl_LightSource[0].position.xyz)), 0.0);
    float band = d > 0.8 ? 1.0 : (d > 0.4 ? 0.65 : 0.35);
    gl_FragColor = vec4(gl_FrontMaterial.diffuse.rgb * band, 1.0);
}
"""
GOOCH = """
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    float t = (dot(n, l) + 1.0) * 0.5;
    vec3 cool = vec3(0.05, 0.15, 0.55) + 0.25 * gl_FrontMaterial.diffuse.rgb;
    vec3 warm = vec3(0.6, 0.5, 0.05) + 0.5 * gl_FrontMaterial.diffuse.rgb;
    vec3 c = mix(cool, warm, t);
    float s = pow(max(dot(reflect(-l, n), normalize(-position)), 0.0), 40.0);
    if (dot(n, normalize(-position)) < 0.2)
        discard;                               // the silhouette, drawn black beneath
    gl_FragColor = vec4(min(c + s, 1.0), 1.0);
}
"""
BRICK = """
varying vec3 normal;
varying vec3 position;
varying vec3 model;
void main() {
    vec2 p = model.xy / vec2(0.3, 0.15);        // the Orange Book's bricks on the model's x, y
    if (fract(p.y * 0.5) > 0.5)
        p.x += 0.5;
    vec2 inside = step(fract(p), vec2(0.9, 0.82));
    vec3 c = mix(vec3(0.85, 0.84, 0.8), vec3(0.7, 0.22, 0.15), inside.x * inside.y);
    float d = max(dot(normalize(normal), normalize(gl_LightSource[0].position.xyz)), 0.0);
    gl_FragColor = vec4(c * (0.25 + 0.75 * d), 1.0);
}
"""
RINGS = """
varying vec3 normal;
varying vec3 position;
varying vec3 model;
void main() {
    float r = length(model.xz - vec2(0.2, 0.3)) * 9.0;
    float ring = fract(r);
    float w = fwidth(r);                        // from the 2x2 quad: antialiased rings
    float line = smoothstep(0.5 - w, 0.5, ring) - smoothstep(0.5, 0.5 + w, ring);
    float d = max(dot(normalize(normal), normalize(gl_LightSource[0].position.xyz)), 0.0);
    vec3 wood = mix(vec3(0.55, 0.35, 0.15), vec3(0.3, 0.16, 0.06), line);
    gl_FragColor = vec4(wood * (0.3 + 0.7 * d), 1.0);
}
"""


def _spheres(gl, programs, colour=(0.85, 0.45, 0.2, 1.0), coarse=False, light=(2.0, 2.0, 3.0, 0.0),
             outline=()):
    """One sphere per program (None: the fixed function) in side-by-side panels; the panels in
    ``outline`` first draw a black sphere a little larger without writing depth, which shows
    where the program discards."""
    _begin(gl, clear=(0.0, 0.0, 0.0) if not outline else (0.93, 0.93, 0.9))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, colour)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 60.0)
    for i in _panels(gl, len(programs)):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, light)
        gl.glTranslatef(0.0, 0.0, -4.0)
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        if i in outline:
            gl.glDisable(gl.GL_LIGHTING)
            gl.glDepthMask(gl.GL_FALSE)
            gl.glColor3f(0.0, 0.0, 0.0)
            _sphere(gl, 0.94, 48, 32)
            gl.glDepthMask(gl.GL_TRUE)
            gl.glEnable(gl.GL_LIGHTING)
        gl.glUseProgram(programs[i] or 0)
        _sphere(gl, 0.9, 16 if coarse else 48, 12 if coarse else 32)
    gl.glUseProgram(0)


def lighting_in_glsl(gl):
    """The fixed function, the same lighting per vertex in GLSL, and per fragment in GLSL, on a
    coarse sphere; then expressive models no fixed function has."""
    _spheres(gl, [None, link_program(gl, PER_VERTEX, PASS_COLOUR), link_program(gl, EYE_SPACE, PHONG)], coarse=True)


def expressive_in_glsl(gl):
    _spheres(gl, [link_program(gl, EYE_SPACE, TOON), link_program(gl, EYE_SPACE, GOOCH)], colour=(0.8, 0.5, 0.3, 1.0),
             light=(-3.0, 1.5, 1.0, 0.0), outline=(0, 1))


def procedural_in_glsl(gl):
    _spheres(gl, [link_program(gl, EYE_SPACE, BRICK), link_program(gl, EYE_SPACE, RINGS)])


FIGURES = [
    Figure("glsl_lighting", SECTION,
           "The same coarse sphere (16 x 12) lit by GL's fixed function (left), by that lighting equation written as "
           "a GLSL vertex shader (middle: gl_LightSource[0], gl_FrontLightProduct, the same per-vertex colours, so "
           "the same faceted highlight) and by a fragment shader evaluating Phong's model at every pixel from "
           "interpolated eye-space normals (right: a round highlight, though the geometry is as coarse).",
           lighting_in_glsl, 720, 240, labels=("fixed function", "GLSL per vertex", "GLSL per fragment")),
    Figure("glsl_expressive", SECTION,
           "Expressive shading in a fragment shader: toon shading with three bands, and Gooch's "
           "technical-illustration model, cool (blue) facing away from the light to warm (yellow) facing it, with "
           "a white highlight. Both discard the fragments where the surface turns away from the eye, and a black "
           "sphere drawn beneath, a little larger, shows through as the outline.",
           expressive_in_glsl, 480, 240, labels=("toon, discard outlines", "Gooch")),
    Figure("glsl_procedural", SECTION,
           "Procedural textures, computed per fragment with no image: the Orange Book's bricks (fract, step, mix "
           "on the model's x and y, seen through the sphere) and wood rings antialiased by fwidth, the "
           "derivative the 2x2 pixel quad gives.", procedural_in_glsl, 480, 240, labels=("bricks", "rings with fwidth")),
]
