"""The verdicts of scripts/prerequisites.sh on file trees built here, without root or uninstalling.

PREREQ_ROOT points the script's file checks (libclang, the DejaVu font) at a temporary tree;
LIBCLANG_PATH, LD_LIBRARY_PATH and LIBRARY_PATH are cleared unless a case sets them, and
llvm-config is hidden from PATH, so the machine's own packages cannot decide a case. Each case
runs `bash scripts/prerequisites.sh --dry-run` and reads its `NAME: found …` / `NAME: missing, …`
lines.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "prerequisites.sh"


def _tool_dir(tmp_path, python=None):
    """A PATH directory with bash, cargo and cc (links to the real ones) and the given python3."""
    bin_dir = tmp_path / "bin"
    shutil.rmtree(bin_dir, ignore_errors=True)
    bin_dir.mkdir()
    for tool in ("bash", "cargo", "cc"):
        real = shutil.which(tool)
        if real:
            (bin_dir / tool).symlink_to(real)
    if python is not None:
        (bin_dir / "python3").symlink_to(python)
    return bin_dir


def verdicts(tmp_path, root, groups=(), env_extra=None, python=None):
    """Runs the dry run on `root` and returns {NAME: line}."""
    env = {
        "PATH": str(_tool_dir(tmp_path, python)),
        "HOME": str(tmp_path),
        "PREREQ_ROOT": str(root),
    }
    env.update(env_extra or {})
    out = subprocess.run(
        [shutil.which("bash"), str(SCRIPT), "--dry-run", *groups],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    lines = {}
    for line in out.splitlines():
        name, _, rest = line.partition(": ")
        lines[name] = rest
    return lines


def touch(path):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"")
    return path


def test_only_libclang_cpp_is_missing(tmp_path):
    """The C++ interface library is not what bindgen loads: the old glob took it for libclang."""
    root = tmp_path / "root"
    touch(root / "usr/lib/llvm-14/lib/libclang-cpp.so.14")
    touch(root / "usr/lib/x86_64-linux-gnu/libclang-cpp.so.14")
    v = verdicts(tmp_path, root)
    assert v["libclang"] == "missing, would install libclang-dev"


@pytest.mark.parametrize(
    "relative",
    [
        "usr/lib/llvm-14/lib/libclang-14.so.1",
        "usr/lib/x86_64-linux-gnu/libclang-14.so.1",
        "usr/lib/llvm-16/lib/libclang.so",
        "usr/lib64/libclang.so.17",
    ],
)
def test_a_versioned_libclang_is_found(tmp_path, relative):
    root = tmp_path / "root"
    touch(root / "usr/lib/llvm-14/lib/libclang-cpp.so.14")
    lib = touch(root / relative)
    v = verdicts(tmp_path, root)
    assert v["libclang"] == f"found {lib}"


def test_libclang_path_is_searched_alone(tmp_path):
    """LIBCLANG_PATH, as clang-sys reads it: a directory with the library, or the file itself."""
    root = tmp_path / "root"
    root.mkdir()
    lib = touch(tmp_path / "custom" / "libclang.so.18")
    assert verdicts(tmp_path, root, env_extra={"LIBCLANG_PATH": str(lib.parent)})[
        "libclang"
    ] == f"found {lib}"
    assert verdicts(tmp_path, root, env_extra={"LIBCLANG_PATH": str(lib)})[
        "libclang"
    ] == f"found {lib}"
    # Set, it is the only place looked at: a system libclang does not count then.
    touch(root / "usr/lib/llvm-14/lib/libclang-14.so.1")
    empty = tmp_path / "empty"
    empty.mkdir()
    assert verdicts(tmp_path, root, env_extra={"LIBCLANG_PATH": str(empty)})[
        "libclang"
    ] == "missing, would install libclang-dev"


def test_the_font(tmp_path):
    root = tmp_path / "root"
    root.mkdir()
    assert verdicts(tmp_path, root)["font"] == "missing, would install fonts-dejavu-core"
    font = touch(root / "usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
    assert verdicts(tmp_path, root)["font"] == f"found {font}"


def test_venv_and_ensurepip(tmp_path):
    """python3 that cannot import venv and ensurepip (Debian without python3-venv) is missing."""
    root = tmp_path / "root"
    root.mkdir()
    broken = tmp_path / "python-without-venv"
    # A stand-in whose imports fail as those of Debian's python3 without python3-venv do.
    broken.write_text(
        "#!/bin/sh\n"
        'echo "ModuleNotFoundError: No module named \'ensurepip\'" >&2\n'
        "exit 1\n"
    )
    broken.chmod(0o755)
    v = verdicts(tmp_path, root, groups=["python"], python=broken)
    assert v["python3-venv"] == "missing, would install python3-venv"
    # scripts/wheel.sh's group asks for the same (its build venv).
    v = verdicts(tmp_path, root, groups=["wheel"], python=broken)
    assert v["python3-venv"] == "missing, would install python3-venv"

    real = Path(sys.executable)
    tmp2 = tmp_path / "second"
    tmp2.mkdir()
    # The venv check runs the interpreter itself, so it must be one that has venv+ensurepip.
    subprocess.run([str(real), "-c", "import venv, ensurepip"], check=True)
    v = verdicts(tmp2, root, groups=["python"], python=real)
    assert v["python3-venv"].startswith("found ")


def test_dry_run_changes_nothing_and_names_every_prerequisite(tmp_path):
    root = tmp_path / "root"
    root.mkdir()
    v = verdicts(tmp_path, root, groups=["python", "valgrind"])
    # No python3 and no valgrind on this PATH; cargo and cc are the machine's.
    assert list(v) == ["cargo", "cc", "libclang", "font", "python3", "valgrind"]
    assert v["python3"] == "missing, would install python3"
    assert v["valgrind"] == "missing, would install valgrind"
    assert v["cc"].startswith("found ")
    assert not any(root.iterdir())
