"""Search policies written in Python: subclass rummage.Policy, register it, run it in suites like a built-in one."""
from dataclasses import dataclass

from . import _rummage


@dataclass(frozen=True)
class Param:
    """A typed, ranged policy parameter, as C++ policies declare theirs (suites set and sweep them)."""

    name: str
    type: str  # "int", "float" or "bool"
    default: float
    min: float = None  # inclusive bounds, required for "int" and "float" (a bool's are 0 and 1)
    max: float = None
    doc: str = ""

    def checked(self, owner):
        """This parameter with its bounds filled in, or ValueError naming what is wrong."""
        where = f"{owner}.params[{self.name!r}]"
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"{owner}.params: a parameter needs a non-empty str name, not {self.name!r}")
        if self.type == "bool":
            if self.default not in (0, 1, True, False):
                raise ValueError(f"{where}: a bool's default must be True or False, not {self.default!r}")
            return Param(self.name, "bool", float(bool(self.default)), 0.0, 1.0, self.doc)
        if self.type not in ("int", "float"):
            raise ValueError(f"{where}: type must be 'int', 'float' or 'bool', not {self.type!r}")
        for field in ("default", "min", "max"):
            value = getattr(self, field)
            if not isinstance(value, (int, float)) or isinstance(value, bool) or value != value:
                raise ValueError(f"{where}: {field} must be a number, not {value!r}")
            if self.type == "int" and value != int(value):
                raise ValueError(f"{where}: an int's {field} must be whole, not {value!r}")
        if not self.min <= self.default <= self.max:
            raise ValueError(f"{where}: the default {self.default} is outside [{self.min}, {self.max}]")
        return Param(self.name, self.type, float(self.default), float(self.min), float(self.max), self.doc)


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
    params = []
    for p in cls.params:
        if not isinstance(p, Param):
            raise TypeError(f"{cls.__qualname__}.params must hold rummage.Param, not {p!r}")
        params.append(p.checked(cls.__qualname__))
    samples = cls.posterior_samples
    if not isinstance(samples, int) or isinstance(samples, bool):
        raise TypeError(f"{cls.__qualname__}.posterior_samples must be an int, not {samples!r}")
    description = cls.description or (cls.__doc__ or "").strip().split("\n")[0]
    return name, description, params, samples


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
