"""GLSL programs drawn by softgl and by Mesa llvmpipe running the same shaders, pixel by
pixel (the issue's proof: at least 99.5% of pixels within 2/255)."""
import pytest

from . import shader_programs as programs

PROGRAMS = ["gouraud", "phong", "toon"]


@pytest.mark.parametrize("name", PROGRAMS)
def test_program_matches_mesa(compare, name):
    compare(getattr(programs, name), 96, 72, name=f"glsl_{name}")
