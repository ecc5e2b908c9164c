"""The optional denoiser: Intel Open Image Denoise over a few-sample path render, guided by the
albedo and normals the tracer records, brings it closer to a converged render; bad input and
a missing binding are clear errors."""
import subprocess
import sys

import numpy as np
import pytest

from softgl.path import Tracer, render_path
from softgl.path.denoise import denoise
from softgl.path.scenes import GREEN, RED, cornell_box
from softgl.scene import render

from ..conftest import REPO


def test_the_guides_are_what_the_camera_sees_first():
    guides = {}
    Tracer(cornell_box()).render(32, 32, spp=4, max_depth=1, seed=0, guides=guides)
    albedo, normal = guides["albedo"], guides["normal"]
    assert np.allclose(albedo[16, 1], RED) and np.allclose(albedo[16, 30], GREEN)       # the side walls
    assert np.allclose(normal[30, 8], (0.0, 1.0, 0.0), atol=1e-6)                     # the floor, facing up
    assert np.allclose(normal[30, 24], (-np.sin(np.radians(18)), 0.0, np.cos(np.radians(18))), atol=1e-6)  # a block


def test_denoising_brings_a_few_samples_near_the_converged_image():
    scene = cornell_box()
    w = h = 48
    reference = render_path(scene, w, h, spp=1024, max_depth=4, seed=7)
    noisy = render_path(scene, w, h, spp=4, max_depth=4, seed=1)
    filtered = render_path(scene, w, h, spp=4, max_depth=4, seed=1, denoise=True)
    err = {name: np.abs(np.clip(img, 0, 1) - np.clip(reference, 0, 1)).mean() * 255
           for name, img in (("noisy", noisy), ("denoised", filtered))}
    assert err["denoised"] < 0.4 * err["noisy"], err
    # the walls' edges stay sharp: the red wall's column next to the back wall keeps its colour
    assert filtered[24, 2, 0] > 2 * filtered[24, 2, 1]
    result = render(scene, w, h, integrator="path", spp=4, max_depth=4, seed=1, denoise=True)
    assert np.allclose(result.radiance, filtered.astype(np.float32))


def test_bad_input_is_a_value_error():
    img = np.ones((8, 8, 3))
    with pytest.raises(ValueError, match="albedo guide must have the radiance's shape"):
        denoise(img, albedo=np.ones((8, 4, 3)))
    with pytest.raises(ValueError, match="normal guide only with an albedo"):
        denoise(img, normal=np.ones((8, 8, 3)))
    with pytest.raises(ValueError, match="finite, non-negative"):
        denoise(-img)
    with pytest.raises(ValueError, match="the albedo guide must be finite"):
        denoise(img, albedo=np.full((8, 8, 3), np.nan))
    with pytest.raises(ValueError, match="takes \\(H, W, 3\\) radiance"):
        denoise(np.ones((8, 8)))
    with pytest.raises(ValueError, match="needs integrator='path'"):
        render(cornell_box(), 8, 8, denoise=True)


def test_without_the_binding_it_says_what_to_install(tmp_path):
    """pyoidn hidden from a child process: the render and the CLI name the extra to install."""
    code = ("import sys; sys.modules['pyoidn'] = None\n"
            "from softgl.path import render_path\nfrom softgl.path.scenes import cornell_box\n"
            "try:\n    render_path(cornell_box(), 8, 8, spp=1, denoise=True)\n"
            "except RuntimeError as e:\n    print(e)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=REPO)
    assert "pip install 'softgl[denoise]'" in r.stdout, r.stderr
    cli = subprocess.run([sys.executable, "-m", "softgl", "render", str(REPO / "softgl" / "data" / "gear.stl"),
                          "-o", str(tmp_path / "g.png"), "--denoise"], capture_output=True, text=True, timeout=300)
    assert cli.returncode == 2 and "--denoise filters the path tracer's image" in cli.stderr
