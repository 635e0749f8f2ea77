from pathlib import Path

ROOT = Path(__file__).parent.parent


def test_ci_runs_the_readme_test_command():
    ci = [ln for ln in (ROOT / ".ci/run").read_text().splitlines() if ln.startswith("python3 -m venv")]
    readme = (ROOT / "README.md").read_text()
    assert len(ci) == 1 and ci[0] in readme.splitlines()
