"""Search policies written in Python: subclass rummage.Policy, register it, run it in suites like a built-in one."""
from dataclasses import dataclass

from . import _rummage


@dataclass(frozen=True)
class Param:
    """A typed, ranged policy parameter, as C++ policies declare theirs (suites set and sweep them)."""

    name: str
    type: str  # "int", "float" or "bool"
    default: float
    min: float = 0.0
    max: float = 0.0
    doc: str = ""


class Policy:
    """A search policy. The runner makes one per trial: cls(**params), then reset(ctx) once and choose(ctx) until
    the trial ends, all on one thread. ctx (rummage.SearchContext) is valid during the call only.

    Class attributes: name (the registered name; default: the class name), description, params (a list of Param),
    posterior_samples (posterior samples per container estimate, as the C++ policies' "samples").
    """

    name = None
    description = ""
    params = []
    posterior_samples = 300

    def __init__(self, **params):
        self.parameters = params

    def reset(self, ctx):
        pass

    def choose(self, ctx):
        raise NotImplementedError(f"{type(self).__name__} must define choose(ctx) -> rummage.Decision")


def registered_name(cls):
    return cls.name or cls.__name__


def describe(cls):
    """(name, description, params, posterior_samples) of a Policy subclass, checked; what registration needs."""
    if not (isinstance(cls, type) and issubclass(cls, Policy)):
        raise TypeError(f"a policy must be a subclass of rummage.Policy, not {cls!r}")
    name = registered_name(cls)
    if not isinstance(name, str) or not name:
        raise ValueError(f"{cls.__qualname__}.name must be a non-empty str")
    for p in cls.params:
        if not isinstance(p, Param):
            raise TypeError(f"{cls.__qualname__}.params must hold rummage.Param, not {p!r}")
    samples = cls.posterior_samples
    if not isinstance(samples, int) or isinstance(samples, bool):
        raise TypeError(f"{cls.__qualname__}.posterior_samples must be an int, not {samples!r}")
    description = cls.description or (cls.__doc__ or "").strip().split("\n")[0]
    return name, description, list(cls.params), samples


def register_policy(cls):
    """Registers a Policy subclass under cls.name (usable as a decorator). A name taken by another policy is
    refused (rummage.InputError); registering the same class again does nothing."""
    name, description, params, samples = describe(cls)
    if _registered.get(name) is cls:
        return cls
    _rummage._register_python_policy(cls, name, description, params, samples)
    _registered[name] = cls
    return cls


_registered = {}
