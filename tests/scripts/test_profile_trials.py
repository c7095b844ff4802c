"""scripts/profile_trials.py sorts perf samples into stages by the frames on their stacks."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = importlib.util.spec_from_file_location("profile_trials", os.path.join(HERE, "..", "..", "scripts", "profile_trials.py"))
profile = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(profile)


def sample(*frames):
    """A perf script sample, leaf first, as `-F ip,sym` prints it."""
    return [f"  {0x1000 + i:x} {frame}" for i, frame in enumerate(frames)] + [""]


TRIAL = ["rummage::RunEpisode(...)", "rummage::RunTrial(...)", "start_thread"]
PLAN = ["rummage::ArmManipulator::PlanRemoval(...)", "rummage::ArmRemover::CachedPlanFor(int) const"]


def test_the_most_specific_stage_wins_and_every_sample_counts_once():
    lines = []
    lines += sample("mj_kinematics", "rummage::SolveIk(...)", "rummage::ArmManipulator::GraspIk(...)", *PLAN,
                    "rummage::ArmRemover::Remove(int)", *TRIAL)
    lines += sample("mj_kinematics", "rummage::SolveIk(...)", "rummage::ArmManipulator::GraspIk(...)", *PLAN,
                    "rummage::MujocoWorld::ActionCost(...) const", "rummage::SimGeom::Choose(...)", *TRIAL)
    lines += sample("mj_step", "rummage::ArmRemover::Execute(...)", *TRIAL)
    lines += sample("ompl::geometric::RRTConnect::solve", "rummage::ArmManipulator::Paths(...)", *PLAN, *TRIAL)
    lines += sample("octomap::computeRayKeys", "rummage::SearchBelief::Apply(...)", *TRIAL)
    lines += sample("rummage::GreedyContainerPolicy::Choose(rummage::SearchContext&)", *TRIAL)
    lines += sample("memcpy", *TRIAL)
    lines += sample("mj_compile", "main")
    lines += sample("[unknown]")
    stacks = profile.read_stacks(lines)
    assert len(stacks) == 9
    rows = dict(profile.aggregate(stacks))
    assert rows == {
        "arm planning: grasp IK": 1,
        "arm planning for cost queries": 1,
        "arm execution (physics)": 1,
        "arm planning: OMPL paths": 1,
        "belief updates": 1,
        "policy decisions": 1,
        "other trial work": 1,
        profile.NOT_ATTRIBUTED: 2,
    }
    # Listed in the rules' order, the unattributed last.
    names = [name for name, _ in profile.aggregate(stacks)]
    assert names[0] == "arm planning for cost queries"
    assert names[-1] == profile.NOT_ATTRIBUTED


def test_the_table_turns_shares_into_seconds_per_trial():
    text = profile.table([("arm execution (physics)", 3), ("world creation", 1)], wall_s=8.0, trials=2)
    assert "| arm execution (physics) | 75.0 % | 3.000 |" in text
    assert "| world creation | 25.0 % | 1.000 |" in text
    assert text.splitlines()[-1].endswith("| 100 % | 4.000 |")


def test_a_stack_with_frames_but_no_blank_line_at_the_end_is_still_read():
    stacks = profile.read_stacks(["  1 a", "  2 b"])
    assert stacks == [["a", "b"]]


def test_bad_arguments_exit_with_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("sys.argv", ["profile_trials.py", "suite.json", "--trials", "0"])
    with pytest.raises(SystemExit) as exit:
        profile.main()
    assert "--trials must be at least 1" in str(exit.value)
    monkeypatch.setattr("sys.argv", ["profile_trials.py", "suite.json", "--rummage", str(tmp_path / "none")])
    monkeypatch.setattr(profile.shutil, "which", lambda name: "/usr/bin/perf")
    with pytest.raises(SystemExit) as exit:
        profile.main()
    assert "no rummage program there" in str(exit.value)
