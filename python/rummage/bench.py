"""Suites from Python: the same runner, records and report as `rummage bench run` / `rummage bench report`."""
import json
import os

from . import _rummage
from .policy import Policy, register_policy, registered_name


def _policy_entry(p, index):
    if isinstance(p, str):
        return {"name": p}
    if isinstance(p, type) and issubclass(p, Policy):
        register_policy(p)
        return {"name": registered_name(p)}
    if isinstance(p, dict):
        entry = dict(p)
        name = entry.get("name")
        if isinstance(name, type) and issubclass(name, Policy):
            register_policy(name)
            entry["name"] = registered_name(name)
        return entry
    raise TypeError(f"policies[{index}]: expected a policy name, a rummage.Policy subclass or a dict "
                    f"{{name, label, params}}, not {type(p).__name__}")


def run(suite, out, policies=None, threads=0, progress=True, stop_after=0):
    """Runs a suite (task id, shipped name or file) into the results directory `out`, resuming what is there.

    policies (optional) replaces the suite's policies: names, rummage.Policy subclasses (registered on the way)
    or {"name", "label", "params"} dicts. The trials' domains, targets and seeds stay the suite's. A Python
    policy that raises ends its trial as policy_failure with the exception's text, never the run.
    Returns the run's summary (trials run, outcomes, the task id and suite hash).
    """
    if not isinstance(suite, (str, os.PathLike)):
        raise TypeError(f"suite must be a task id or path, not {type(suite).__name__}")
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"out must be a directory path, not {type(out).__name__}")
    for name, value in (("threads", threads), ("stop_after", stop_after)):
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise ValueError(f"{name} must be a non-negative int, not {value!r}")
    policies_json = None
    if policies is not None:
        if isinstance(policies, (str, bytes)) or not hasattr(policies, "__iter__"):
            raise TypeError("policies must be a list")
        policies_json = json.dumps([_policy_entry(p, i) for i, p in enumerate(policies)])
    return _rummage._run_suite(os.fspath(suite), os.fspath(out), policies_json, threads, bool(progress), stop_after)


def report(out, plots=True):
    """Writes out/report.md and out/summary.json from the records in `out`, and returns the summary."""
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"out must be a directory path, not {type(out).__name__}")
    return _rummage._report(os.fspath(out), bool(plots))
