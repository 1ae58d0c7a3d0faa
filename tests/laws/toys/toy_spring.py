"""A toy contact law: a linear spring on the outer-layer overlap, K times its stiffness."""

from numba import njit
from pydantic import Field

from pcdem_cli.schema import Positive, StrictModel

NAME = "toy_spring"
SUMMARY = "a linear spring on the overlap (a test's toy)"
PASTE_LAYER = False


class Params(StrictModel):
    stiffness_N_per_m: Positive = Field(100.0, description="k, times K")


PARAMS = ("k",)
SCALED_BY_K = ("k",)
HISTORY = ("state",)
COEFFICIENTS = {"k_N_per_m": "k"}


def pack(contact):
    return [contact.scaling_K * contact.toy_spring.stiffness_N_per_m]


def step_limits(params, volume_m3):
    return params[0], 0.0


@njit(cache=True)
def reach(t_i, t_j, params):
    return 0.0


@njit(cache=True)
def force(c, params, hist):
    if c.u <= 0.0:
        hist[0] = 0.0
        return 0.0, 0.0, 0.0, 0.0
    hist[0] = 1.0
    return params[0] * c.u, 0.0, 0.0, 0.0
