"""Property-based GL fuzzing against Mesa (issue 14, Proof): hypothesis draws GL call sequences
over the facade's entry points (tests/gl/fuzzing.py); on softgl and Mesa llvmpipe, glGetError
after every call, the glGet state after the sequence and the framebuffer must agree, and no
exception may leave softgl. A fixed, derandomized set here; tools/fuzz_gl.py --hypothesis runs
thousands."""
import pytest
from hypothesis import HealthCheck, given, settings

from . import fuzzing

EXAMPLES = 150


@pytest.fixture(scope="module")
def state_names():
    fuzzing.quiet()
    return fuzzing._state_names()


@settings(max_examples=EXAMPLES, derandomize=True, database=None, deadline=None,
          suppress_health_check=list(HealthCheck))
@given(calls=fuzzing.sequences())
def test_random_gl_sequences_agree_with_mesa(calls, mesa, state_names):
    diffs = fuzzing.compare(calls, mesa, state_names)
    assert not diffs, "\n".join(diffs[:10])


def test_the_snapshot_covers_the_state(state_names):
    # a snapshot of a handful of names would let state differences through unseen
    assert len(state_names) > 100


def test_the_comparison_sees_a_difference(mesa, state_names):
    # the fuzzer must be able to fail: one call whose error softgl cannot match on Mesa's side
    want = fuzzing.play(mesa, [("glEnable", (0x1234,))], state_names)
    got = fuzzing.play(mesa, [("glEnable", (fuzzing.E.GL_LIGHTING,))], state_names)
    assert want["codes"][0] != got["codes"][0]
    assert any(not fuzzing._same(got["state"][k], want["state"][k]) for k in want["state"])


