"""Task ids and versions: known, unknown (with the closest ids), old, newer, malformed; the CLI takes ids."""
import json
import subprocess

import pytest

import rummage
from conftest import SHELF


def test_an_id_names_its_suite_file():
    assert rummage.suite_path(SHELF).endswith("benchmark/suites/paper-fig4-ci.json")
    info = rummage.suite_info(SHELF)
    assert info["id"] == SHELF and info["name"] == "paper-fig4-ci" and info["trials"] == 120


def test_an_unknown_id_is_refused_with_the_closest_ids():
    with pytest.raises(rummage.InputError, match=r"unknown task 'rummage/paper-fg4-v1' \(did you mean rummage/paper-fig4-v1"):
        rummage.make("rummage/paper-fg4-v1")
    with pytest.raises(rummage.InputError, match="did you mean rummage/paper-fig4-v1"):
        rummage.make("rummage/paper-fig4")  # no version


def test_another_version_names_the_current_one(tmp_path, monkeypatch):
    with pytest.raises(rummage.InputError, match="the newest version is 'rummage/paper-fig4-v1'"):
        rummage.make("rummage/paper-fig4-v2")
    # A data root whose suite has moved on to version 2: asking for version 1 names it.
    (tmp_path / "models").mkdir()
    (tmp_path / "benchmark" / "suites").mkdir(parents=True)
    suite = json.load(open(rummage.suite_path(SHELF)))
    suite["id"] = "rummage/paper-fig4-ci-v2"
    (tmp_path / "benchmark" / "suites" / "paper-fig4-ci.json").write_text(json.dumps(suite))
    monkeypatch.setenv("RUMMAGE_DATA_DIR", str(tmp_path))
    assert rummage.registry() == ["rummage/paper-fig4-ci-v2"]
    with pytest.raises(rummage.InputError, match="what the suite measures changed since, and its current version is "
                                                 "'rummage/paper-fig4-ci-v2'"):
        rummage.suite_path(SHELF)


def test_a_suite_file_with_a_malformed_id_is_refused_naming_the_field(tmp_path):
    suite = json.load(open(rummage.suite_path(SHELF)))
    suite["id"] = "Paper Fig4"
    suite["catalog"] = rummage.suite_path(SHELF).replace("benchmark/suites/paper-fig4-ci.json", "models/objects/catalog.json")
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(suite))
    with pytest.raises(rummage.InputError, match=r"bad.json: id: a task id is .* not 'Paper Fig4'"):
        rummage.make(str(path))


def test_the_cli_takes_an_id_wherever_it_takes_a_suite(rummage_bin, tmp_path):
    out = tmp_path / "run"
    done = subprocess.run([rummage_bin, "bench", "run", SHELF, "-o", str(out), "--stop-after", "2", "--threads", "1"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    context = json.load(open(out / "context.json"))
    assert context["task_id"] == SHELF
    bad = subprocess.run([rummage_bin, "bench", "run", "rummage/paper-fig5-v1", "-o", str(tmp_path / "x")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "did you mean rummage/paper-fig4-v1" in bad.stderr
    assert not (tmp_path / "x").exists()


def test_results_name_their_task_and_hashes_and_report_says_when_they_compare(rummage_bin, tmp_path):
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    rummage.bench.run(SHELF, a, policies=["sim-geom", "systematic"], stop_after=4, progress=False)
    rummage.bench.run(SHELF, b, policies=[{"name": "sim-geom", "label": "Sim+Geom"}], stop_after=2, progress=False)
    summary = rummage.bench.report(a, plots=False)
    assert summary["task_id"] == SHELF and summary["task_version"] == 1
    assert len(summary["trials_hash"]) == 16 and len(summary["world_hash"]) == 16
    assert rummage.bench.report(b, plots=False)["trials_hash"] == summary["trials_hash"]  # policies do not count
    same = subprocess.run([rummage_bin, "bench", "report", str(a), str(b), "--no-plots", "--json"],
                          capture_output=True, text=True)
    assert same.returncode == 0, same.stderr
    comparison = json.loads(same.stdout)
    assert comparison["comparable"]
    assert {(r["target"], r["policy_label"]) for r in comparison["rows"]} == {("cup", "sim-geom"), ("pot", "sim-geom")}
    # Another suite (the 1000-domain one) runs other trials: the report says so and exits 3.
    rummage.bench.run("rummage/paper-fig4-v1", c, policies=["sim-geom"], stop_after=1, progress=False)
    other = subprocess.run([rummage_bin, "bench", "report", str(a), str(c), "--no-plots"], capture_output=True, text=True)
    assert other.returncode == 3
    assert "not comparable" in other.stderr and "ran different trials" in other.stderr
    assert SHELF in other.stderr and "rummage/paper-fig4-v1" in other.stderr
