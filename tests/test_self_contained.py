"""The repository is self-contained: no tracked file points at the folder of notes the project
started from (its scenario page, notes, paper copy) instead of the project's own docs/scenario.md,
nor at the tracker's issues (a clone has neither: say what is meant, or point at a doc).
fmi-shell's module folder `fmi-shell/src/shared/` is a real folder of this repository and is not
such a reference.
"""
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]

# Written in pieces so that this file does not match itself.
_S = "shared" + "/"
OUTSIDE = re.compile("|".join(re.escape(p) for p in (
    "../" + _S, "/work/" + _S, _S + "scenario.md", _S + "notes", _S + "paper", _S + "design.md")))


# A numbered issue or "the"/"this" one: work items of a tracker that a clone does not have.
ISSUE = re.compile(r"\b[Ii]ssue #?[0-9]+|\b[Tt]h(?:e|is) issue\b")


def outside_references(text: str) -> list[str]:
    return [m.group(0) for m in OUTSIDE.finditer(text)] + [m.group(0) for m in ISSUE.finditer(text)]


def tracked_files() -> list[pathlib.Path]:
    out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True).stdout
    return [ROOT / p for p in out.decode().split("\0") if p]


def test_no_tracked_file_points_outside_the_repository():
    files = tracked_files()
    assert len(files) > 100, "git ls-files found (almost) nothing"
    hits = []
    for path in files:
        if not path.is_file():
            continue  # deleted in the working tree, not yet committed
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # binary
        for n, line in enumerate(text.splitlines(), 1):
            if outside_references(line):
                hits.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not hits, "references to files or issues outside the repository (use docs/scenario.md, or say what is meant):\n" + "\n".join(hits)


def test_the_check_sees_such_a_reference_and_spares_the_module_folder():
    assert outside_references("Every default follows `" + _S + "scenario.md`.")
    assert outside_references("see ../" + _S + "x")
    assert not outside_references("the guard in `fmi-shell/src/" + _S + "guard.rs`")
    assert not outside_references("every default follows docs/scenario.md")
    assert outside_references("the properties " + "iss" + "ue 16 asks of law 1")
    assert outside_references("(see the " + "issue)")
    assert not outside_references("a known tissue 3 model; issues of rounding")
