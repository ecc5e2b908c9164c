"""Materials with a GLSL fragment shader (``Material(fragment_shader=...)``): the same pixels
as the built-in model they restate, uniforms by name, the varyings they declare, and errors
with the compiler's log."""
import numpy as np
import pytest

from softgl import render
from softgl.scene import Material, Mesh, PerspectiveCamera, PointLight, Scene

# GL's equation per pixel for light 0 with the scene's local viewer: Material(shading="phong")
PHONG = """
varying vec3 position;
varying vec3 normal;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - position);
    vec3 h = normalize(l + normalize(-position));
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                   + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
    gl_FragColor.a = 1.0;
}
"""
FLAT = "uniform vec3 base;\nvoid main() { gl_FragColor = vec4(base, 1.0); }\n"
UV = "varying vec2 uv;\nvarying vec4 color;\nvoid main() { gl_FragColor = vec4(uv, color.b, 1.0); }\n"
BASE = dict(diffuse=(0.8, 0.3, 0.2), specular=(0.9, 0.9, 0.9), shininess=40)


def _scene(mesh):
    s = Scene(background=(0.1, 0.1, 0.15, 1))
    s.add(mesh)
    s.add(PointLight((2, 3, 4), diffuse=(1, 1, 1), specular=(1, 1, 1)))
    s.add(PerspectiveCamera().look_at((0, 0, 4)))
    return s


def test_glsl_phong_material_draws_what_phong_shading_draws():
    """GL's lighting per pixel as a material's fragment shader and as shading="phong": the same
    colours, depths and ids."""
    ref = render(_scene(Mesh.sphere(1.0, 48, 24, material=Material(shading="phong", **BASE))), 160, 120)
    glsl = render(_scene(Mesh.sphere(1.0, 48, 24, material=Material(fragment_shader=PHONG, **BASE))), 160, 120)
    d = np.abs(ref.color[..., :3].astype(int) - glsl.color[..., :3].astype(int)).max(axis=2)
    assert (d <= 2).mean() >= 0.995 and d.max() <= 3
    assert np.ptp(ref.color[..., 0]) > 100                     # a lit sphere, not a flat picture
    assert np.array_equal(ref.ids, glsl.ids)
    assert np.allclose(ref.depth, glsl.depth, equal_nan=True)


def test_uniforms_by_name():
    out = render(_scene(Mesh.sphere(1.0, 24, 12, material=Material(fragment_shader=FLAT,
                                                                   uniforms={"base": (0.25, 0.5, 1.0)}))), 64, 48)
    centre = out.color[24, 32, :3]
    assert tuple(centre) == (64, 128, 255)
    with pytest.raises(ValueError, match="'base' has 2 values"):
        render(_scene(Mesh.sphere(1.0, 8, 4, material=Material(fragment_shader=FLAT, uniforms={"base": (1, 2)}))),
               16, 12)


def test_varyings_uv_and_colour():
    """A quad's texture coordinates and vertex colours reach the shader's ``uv`` and ``color``."""
    positions = np.array([[-1.0, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])
    mesh = Mesh(positions, np.array([[0, 1, 2], [0, 2, 3]]), texcoords=np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]]),
                colors=np.tile([0.0, 0.0, 0.5, 1.0], (4, 1)), material=Material(fragment_shader=UV))
    s = Scene(background=(0, 0, 0, 1))
    s.add(mesh)
    s.add(PerspectiveCamera().look_at((0, 0, 1.2)))
    img = render(s, 64, 64).color.astype(int)
    assert abs(img[32, 32, 0] - 128) <= 3 and abs(img[32, 32, 1] - 128) <= 3 and abs(img[32, 32, 2] - 128) <= 2
    assert img[32, 50, 0] > img[32, 14, 0] + 60                # u grows to the right
    assert img[14, 32, 1] > img[50, 32, 1] + 60                # v grows upwards (rows are top first)


def test_bad_shaders_are_value_errors_with_the_log():
    with pytest.raises(ValueError, match=r"0:1\(35\): error: `x' undeclared"):
        Material(fragment_shader="void main() { gl_FragColor = vec4(x); }")
    with pytest.raises(ValueError, match="must be GLSL source"):
        Material(fragment_shader=42)
    with pytest.raises(ValueError, match="uniform 'k' must be a finite number"):
        Material(fragment_shader=FLAT, uniforms={"k": float("nan")})
    with pytest.raises(ValueError, match="does not link"):       # reads a varying the vertex stage lacks
        render(_scene(Mesh.sphere(1.0, 8, 4, material=Material(
            fragment_shader="varying vec3 other;\nvoid main() { gl_FragColor = vec4(other, 1.0); }"))), 16, 12)


def lambert(position, normal, uv, color, lights):
    """A Python shading function: Lambert under the first light, from its packed row."""
    nx, ny, nz = normal
    length = (nx * nx + ny * ny + nz * nz) ** 0.5
    lx, ly, lz = lights[0, 12] - position[0], lights[0, 13] - position[1], lights[0, 14] - position[2]
    ll = (lx * lx + ly * ly + lz * lz) ** 0.5
    d = max((nx * lx + ny * ly + nz * lz) / (length * ll), 0.0)
    return 0.8 * d, 0.3 * d, 0.2 * d, 1.0


LAMBERT_GLSL = """
varying vec3 position;
varying vec3 normal;
void main() {
    float d = max(dot(normalize(normal), normalize(gl_LightSource[0].position.xyz - position)), 0.0);
    gl_FragColor = vec4(vec3(0.8, 0.3, 0.2) * d, 1.0);
}
"""


def test_a_python_shading_function_draws_what_the_same_glsl_draws():
    py = render(_scene(Mesh.sphere(1.0, 32, 16, material=Material(fragment_function=lambert))), 96, 72)
    glsl = render(_scene(Mesh.sphere(1.0, 32, 16, material=Material(fragment_shader=LAMBERT_GLSL))), 96, 72)
    d = np.abs(py.color[..., :3].astype(int) - glsl.color[..., :3].astype(int)).max(axis=2)
    assert d.max() <= 1 and np.ptp(py.color[..., 0]) > 100
    with pytest.raises(ValueError, match="must be a Python function"):
        Material(fragment_function="lambert")


def _raises_on_the_right(position, normal, uv, color, lights):
    if position[0] > 0.0:
        raise ValueError("boom")
    return 1.0, 1.0, 1.0, 1.0


def _three_values(position, normal, uv, color, lights):
    return 1.0, 1.0, 1.0


def test_a_users_mistakes_are_value_errors_that_say_what():
    flat = "uniform vec3 base;\nvoid main() { gl_FragColor = vec4(base, 1.0); }\n"
    with pytest.raises(ValueError, match="'bsae' is not declared by the fragment shader"):
        Material(fragment_shader=flat, uniforms={"bsae": (1, 0, 0)})
    with pytest.raises(ValueError, match="not both"):
        Material(fragment_shader=flat, fragment_function=lambert)
    with pytest.raises(ValueError, match="def or lambda"):
        Material(fragment_function=print)
    with pytest.raises(ValueError, match="expected 4, got 3"):
        render(_scene(Mesh.sphere(1.0, 8, 4, material=Material(fragment_function=_three_values))), 16, 12)
    with pytest.raises(ValueError, match=r"raised ValueError\('boom'\) while shading"):
        render(_scene(Mesh.sphere(1.0, 8, 4, material=Material(fragment_function=_raises_on_the_right))), 16, 12)
