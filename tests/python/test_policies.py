"""Python policies in suites: registration, typed parameters, exceptions, and the sim-geom port against C++."""
import json

import pytest

import rummage
from conftest import SHELF, run_with_policy
from fullest_first import FullestFirst
from sim_geom import SimGeom


def records(out):
    with open(out / "trials.jsonl") as f:
        return [json.loads(line) for line in f]


def comparable(record):
    """A record without what names the policy or measures time."""
    record = dict(record)
    for key in ("policy", "policy_label", "timing"):
        record.pop(key, None)
    return record


def test_the_sim_geom_port_records_equal_the_cpp_policy(tmp_path):
    n = 24
    rummage.bench.run(SHELF, tmp_path / "cpp", policies=["sim-geom"], stop_after=n, progress=False)
    rummage.bench.run(SHELF, tmp_path / "py", policies=[SimGeom], stop_after=n, progress=False, threads=2)
    cpp, py = records(tmp_path / "cpp"), records(tmp_path / "py")
    assert len(cpp) == len(py) == n
    cpp.sort(key=lambda r: r["trial"])
    py.sort(key=lambda r: r["trial"])
    assert {r["policy"] for r in py} == {"py-sim-geom"}
    for a, b in zip(cpp, py):
        assert comparable(a) == comparable(b), a["trial"]
    assert sum(r["status"] == "found" for r in py) == n


class Exploding(rummage.Policy):
    name = "exploding"
    params = [rummage.Param("after", "int", 2, 0, 100, "decisions before it raises")]

    def __init__(self, after):
        self.after, self.calls = after, 0

    def choose(self, ctx):
        self.calls += 1
        if self.calls > self.after:
            raise ZeroDivisionError(f"boom after {self.after}")
        for c in range(ctx.num_containers):
            if ctx.removable_objects(c):
                return rummage.Decision.remove(ctx.removable_objects(c)[0])
        return rummage.Decision.give_up("nothing")


class WrongReturn(rummage.Policy):
    name = "wrong-return"

    def choose(self, ctx):
        return 42


def test_a_python_exception_ends_its_trial_as_policy_failure_not_the_run(tmp_path):
    summary = rummage.bench.run(SHELF, tmp_path, policies=[{"name": Exploding, "params": {"after": 0}}, WrongReturn,
                                                           "sim-geom"], stop_after=6, progress=False, threads=2)
    assert summary["ran"] == 6
    by_policy = {}
    for r in records(tmp_path):
        by_policy.setdefault(r["policy"], []).append(r)
    assert all(r["status"] == "policy_failure" for r in by_policy["exploding"])
    assert all("ZeroDivisionError: boom after 0" in r["status_detail"] for r in by_policy["exploding"])
    assert all("choose() returned int, not a rummage.Decision" in r["status_detail"] for r in by_policy["wrong-return"])
    assert all(r["status"] == "found" for r in by_policy["sim-geom"])


class OwnBelief(rummage.Policy):
    """Beliefs of its own: P(target in c) 0.5 everywhere, P(the one target) all on the container it digs in (from
    p alone it would be 0.1 everywhere); with bad=True one value too many."""
    name = "own-belief"
    params = [rummage.Param("bad", "bool", False, doc="give one probability too many")]

    def __init__(self, bad):
        self.bad = bad

    def choose(self, ctx):
        n = ctx.num_containers + (1 if self.bad else 0)
        for c in range(ctx.num_containers):
            if ctx.removable_objects(c):
                return rummage.Decision.remove(ctx.removable_objects(c)[0], p_target=[0.5] * n,
                                               p_the_one=[1.0 if i == c else 0.0 for i in range(n)])
        return rummage.Decision.give_up("nothing")


def test_a_policys_own_one_target_belief_is_recorded_and_a_malformed_one_fails_its_trial(tmp_path):
    rummage.bench.run(SHELF, tmp_path / "good", policies=[OwnBelief], stop_after=2, progress=False)
    for r in records(tmp_path / "good"):
        assert r["status"] == "found"
        assert r["calibration"]["p"] and all(p == 0.5 for p in r["calibration"]["p"])
        p_one = r["calibration"]["p_one"]
        assert all(sum(p_one[d:d + 10]) == 1.0 and max(p_one[d:d + 10]) == 1.0 for d in range(0, len(p_one), 10))
    rummage.bench.run(SHELF, tmp_path / "bad", policies=[{"name": OwnBelief, "params": {"bad": True}}], stop_after=2,
                      progress=False)
    for r in records(tmp_path / "bad"):
        assert r["status"] == "policy_failure"
        assert "has 11 values in p_target for 10 containers" in r["status_detail"]


def test_parameters_are_typed_and_ranged_like_cpp_ones(tmp_path):
    rummage.register_policy(Exploding)
    listed = {p["name"]: p for p in rummage.policies()}
    assert listed["exploding"]["params"][0]["type"] == "int" and listed["exploding"]["origin"].startswith("python:")
    with pytest.raises(rummage.InputError, match=r"policies\[0\]\.params\.after"):
        rummage.bench.run(SHELF, tmp_path, policies=[{"name": "exploding", "params": {"after": 101}}], stop_after=1)
    with pytest.raises(rummage.InputError, match=r"policies\[0\]\.params\.aftr"):
        rummage.bench.run(SHELF, tmp_path, policies=[{"name": "exploding", "params": {"aftr": 1}}], stop_after=1)
    with pytest.raises(rummage.InputError, match="unknown policy 'nope'"):
        rummage.bench.run(SHELF, tmp_path, policies=["nope"], stop_after=1)
    assert not (tmp_path / "trials.jsonl").exists()


def test_a_taken_name_is_refused():
    class Clash(rummage.Policy):
        name = "sim-geom"

        def choose(self, ctx):
            return rummage.Decision.give_up("x")

    with pytest.raises(rummage.InputError, match="duplicate policy name"):
        rummage.register_policy(Clash)
    with pytest.raises(TypeError):
        rummage.register_policy(object)


def test_the_small_example_policy_finds_targets(tmp_path):
    rummage.bench.run(SHELF, tmp_path, policies=[FullestFirst], stop_after=6, progress=False)
    assert all(r["status"] == "found" for r in records(tmp_path))


def test_a_cpp_policy_drives_the_environment_as_runepisode_does(tmp_path):
    rummage.bench.run(SHELF, tmp_path, policies=["sim-geom"], stop_after=4, progress=False)
    for record in sorted(records(tmp_path), key=lambda r: r["trial"]):
        env = rummage.make(SHELF, trial=record["trial"])  # one policy: trial index = (domain, target) index
        env.reset()
        removed = []
        _, info = run_with_policy(env, on_decision=lambda d: removed.append(
            env.context.belief.find(d.action.object).container if d.action.kind == rummage.Action.Kind.REMOVE
            else None))
        assert None not in removed  # sim-geom only takes objects out
        assert info["status"] == record["status"]
        assert removed == [r["container"] for r in record["removals"]]
        env.close()


POLICY_MODULE = '''
import rummage

class FirstRemovable(rummage.Policy):
    name = "first-removable"
    params = [rummage.Param("explode_on", "int", -1, -1, 1000, "the trial domain whose first decision raises")]

    def __init__(self, explode_on):
        self.explode_on = explode_on

    def choose(self, ctx):
        if self.explode_on >= 0:
            raise KeyError("exploded")
        for c in range(ctx.num_containers):
            if ctx.removable_objects(c):
                return rummage.Decision.remove(ctx.removable_objects(c)[0])
        return rummage.Decision.give_up("nothing")

class Broken(rummage.Policy):
    name = "broken"
    def choose(self, ctx):
        raise RuntimeError("broken policy")
'''


def test_the_cli_runs_python_policies_on_threads(rummage_bin, tmp_path):
    import subprocess

    (tmp_path / "my_policies.py").write_text(POLICY_MODULE)
    done = subprocess.run([rummage_bin, "bench", "run", SHELF, "-o", "out", "--python-policy", "my_policies:FirstRemovable",
                           "--python-policy", "my_policies:Broken", "--policy", "sim-geom", "--stop-after", "12",
                           "--threads", "2", "--no-progress"], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    by_policy = {}
    for r in records(tmp_path / "out"):
        by_policy.setdefault(r["policy"], []).append(r)
    assert set(by_policy) == {"sim-geom", "first-removable", "broken"}
    assert all(r["status"] == "found" for r in by_policy["sim-geom"])
    assert all(r["status"] in ("found", "budget") for r in by_policy["first-removable"])
    assert all(r["status"] == "policy_failure" and "RuntimeError: broken policy" in r["status_detail"]
               for r in by_policy["broken"])
    context = json.load(open(tmp_path / "out" / "context.json"))
    assert [p["name"] for p in context["suite"]["policies"]] == ["sim-geom", "first-removable", "broken"]


@pytest.mark.parametrize("spec,fragment", [
    ("my_policies", "expected module:Class"),
    ("my_policies:Missing", "AttributeError"),
    ("no_such_module:X", "ModuleNotFoundError"),
    ("json:JSONDecoder", "must be a subclass of rummage.Policy"),
])
def test_bad_python_policies_are_refused_on_one_line(rummage_bin, tmp_path, spec, fragment):
    import subprocess

    (tmp_path / "my_policies.py").write_text(POLICY_MODULE)
    done = subprocess.run([rummage_bin, "bench", "run", SHELF, "-o", "out", "--python-policy", spec],
                          cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "--python-policy" in done.stderr and fragment in done.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("param,fragment", [
    (rummage.Param("k", "int", 5), "min must be a number"),
    (rummage.Param("k", "int", 5, 0, 3), "the default 5 is outside"),
    (rummage.Param("k", "int", 1, 0.5, 3), "must be whole"),
    (rummage.Param("k", "text", 1, 0, 3), "type must be 'int', 'float' or 'bool'"),
    (rummage.Param("k", "bool", 2), "a bool's default"),
])
def test_bad_parameter_declarations_are_refused_naming_the_parameter(param, fragment):
    class Declared(rummage.Policy):
        name = "declared-" + fragment[:5].replace(" ", "-")
        params = [param]

        def choose(self, ctx):
            return rummage.Decision.give_up("x")

    with pytest.raises(ValueError, match=fragment):
        rummage.register_policy(Declared)


class Unmakeable(rummage.Policy):
    name = "unmakeable"
    made = 0

    def __init__(self):
        Unmakeable.made += 1
        if Unmakeable.made > 1:  # the suite's check at load succeeds, the trials' do not
            raise OSError("no more")

    def choose(self, ctx):
        return rummage.Decision.give_up("x")


def test_a_policy_that_cannot_be_made_in_a_trial_fails_that_trial_not_the_run(tmp_path):
    summary = rummage.bench.run(SHELF, tmp_path, policies=[Unmakeable, "sim-geom"], stop_after=4, progress=False)
    assert summary["ran"] == 4
    statuses = {(r["policy"], r["status"]) for r in records(tmp_path)}
    assert statuses == {("unmakeable", "policy_failure"), ("sim-geom", "found")}
    assert all("OSError: no more" in r["status_detail"] for r in records(tmp_path) if r["policy"] == "unmakeable")
