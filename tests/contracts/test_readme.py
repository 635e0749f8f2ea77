from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_ci_runs_the_readme_test_command():
    ci = [ln for ln in (ROOT / ".ci/run").read_text().splitlines() if ln.startswith("python3 -m venv")]
    readme = (ROOT / "README.md").read_text()
    assert len(ci) == 1 and ci[0] in readme.splitlines()


def _layout_block() -> list[str]:
    text = (ROOT / "README.md").read_text()
    block = text.split("## Layout", 1)[1].split("```", 2)[1]
    return [ln for ln in block.splitlines() if ln.strip()]


def test_the_readme_layout_is_the_tree_as_it_is():
    """Every folder the README's layout names exists, and every wing of modelgen, solvers and tools is named."""
    named, parent = set(), None
    for ln in _layout_block():
        entry = ln.split()[0]
        if not ln.startswith(" "):
            parent = entry.split("<")[0].rstrip("/")
            named.add(parent)
        elif entry.endswith("/"):
            named.add(f"{parent}/{entry.rstrip('/')}")
    for folder in named:
        assert (ROOT / folder).is_dir(), f"the README's layout names {folder}/, which does not exist"
    wings = {f"{top}/{p.name}" for top in ("modelgen", "solvers", "tools") for p in (ROOT / top).iterdir()
             if p.is_dir() and (p / "__init__.py").is_file()}
    assert wings <= named, f"wings missing from the README's layout: {sorted(wings - named)}"


def test_the_readme_is_an_entry_page():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 160
