"""GLSL programs drawn by softgl and by Mesa llvmpipe running the same shaders, pixel by
pixel (the issue's proof: at least 99.5% of pixels within 2/255)."""
import numpy as np
import pytest

from . import shader_programs as programs
from ..conftest import assert_images_match, render_softgl

PROGRAMS = ["gouraud", "phong", "toon", "blinn_phong", "cook_torrance", "gooch", "brick", "normal_map",
            "multitexture", "cube_reflection", "shadow_map", "blur", "derivatives", "frag_depth", "facing_and_coord",
            "fixed_function_in_glsl", "attribute_arrays", "points_and_lines", "two_sided_colour", "array_types",
            "clip_vertex", "deferred_shading", "mrt_order_and_none", "mrt_fragcolor_fixed_function_and_blending",
            "fragment_only", "vertex_only"]


@pytest.mark.parametrize("name", PROGRAMS)
def test_program_matches_mesa(compare, name):
    compare(getattr(programs, name), 96, 72, name=f"glsl_{name}")


@pytest.mark.parametrize("group", sorted(programs.FUNCTION_GROUPS))
def test_builtin_functions_match_mesa(compare, group):
    """Every built-in function of GLSL 1.20 section 8 over a grid of inputs, as colours."""
    compare(programs.function_grid(group), 96, 72, name=f"glsl_functions_{group}")


def test_fixed_function_and_the_same_lighting_in_glsl_agree():
    """GL's lighting equation drawn by the fixed function and written as a vertex shader."""
    fixed = render_softgl(programs.fixed_function, 96, 72)
    glsl = render_softgl(programs.fixed_function_in_glsl, 96, 72)
    assert_images_match("glsl_vs_fixed_function", fixed, glsl)
    assert np.ptp(fixed[..., 0]) > 50         # a lit sphere, not an empty picture
