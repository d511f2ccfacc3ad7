"""The files the package runs: the FMUs and SSP systems bundled in its wheel, or a checkout's.

`scripts/wheel.sh` copies `target/fmu/*.fmu` and `target/fmu/*.ssp` (what `cargo fmu build`
packs) into the package as `flexlink_piezo/fmus/`, and the version of the workspace (the root
Cargo.toml's) into `flexlink_piezo/VERSION`; both are read here with `importlib.resources`, so
an installed package needs no checkout.

A default file (`default_fmu`, `default_ssp`, and so `run`, `run_system`, `sweep` and the
command line when given no file) is looked up in this order:

1. the environment variable, when set ($FLEXIBLE_LINK_PIEZO_FMU, $FLEXIBLE_LINK_SYSTEM_SSP);
2. the file bundled in the installed package;
3. `target/fmu/NAME` under the working directory: a checkout where `cargo fmu build` has run,
   with the package's sources on PYTHONPATH (no wheel, so nothing bundled).

An explicit `fmu=` / `ssp=` argument is used as it is.
"""

from __future__ import annotations

import atexit
import contextlib
import functools
import os
import tomllib
from importlib import resources
from pathlib import Path
from typing import Literal, TypeAlias

#: The bundled files' folder inside the package.
BUNDLE_DIR = "fmus"
#: The plant FMU's file name.
PLANT_FMU = "FlexibleLinkPiezo.fmu"
#: The showcase system's file name.
SYSTEM_SSP = "FlexibleLinkSystem.ssp"
#: The environment variable naming the default plant FMU.
FMU_VARIABLE = "FLEXIBLE_LINK_PIEZO_FMU"
#: The environment variable naming the default system archive.
SSP_VARIABLE = "FLEXIBLE_LINK_SYSTEM_SSP"
#: What `cargo fmu build` writes the FMUs to, relative to a checkout's root.
CHECKOUT_DIR = Path("target") / "fmu"
#: Where a default file was found: see the module's docstring.
Origin: TypeAlias = Literal["environment", "bundled", "checkout"]

# Keeps the files `importlib.resources.as_file` extracts (only when the package is imported
# from a zip archive; an installed wheel's files are already on disk) until the process ends.
_FILES = contextlib.ExitStack()
atexit.register(_FILES.close)
_PACKAGE = __package__ or "flexlink_piezo"


def _bundle():
    return resources.files(_PACKAGE).joinpath(BUNDLE_DIR)


def bundled_files() -> dict[str, Path]:
    """{file name: path} of every FMU and SSP archive bundled in the package ({} when it runs
    from a checkout's sources)."""
    return dict(_bundled_files())


# Once per process: an installed package's files do not change under it, and from a zip
# archive each lookup would extract the files again.
@functools.cache
def _bundled_files() -> dict[str, Path]:
    folder = _bundle()
    if not folder.is_dir():
        return {}
    out = {}
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if entry.is_file() and entry.name.endswith((".fmu", ".ssp")):
            out[entry.name] = Path(_FILES.enter_context(resources.as_file(entry)))
    return out


def bundled(name: str) -> Path | None:
    """The bundled file `name` (e.g. "FlexibleLinkPiezo.fmu"), or None when the package has none."""
    return bundled_files().get(name)


def locate(name: str, variable: str) -> tuple[Path, Origin]:
    """The default file `name` and where it was found, in the module docstring's order
    ($`variable`, bundled, the working directory's target/fmu). The checkout path is returned
    even when it does not exist, so that the caller's error names where it looked."""
    given = os.environ.get(variable)
    if given:
        return Path(given), "environment"
    path = bundled(name)
    if path is not None:
        return path, "bundled"
    return CHECKOUT_DIR / name, "checkout"


def missing_file_message(path: Path, origin: Origin | None) -> str:
    """The error for a default or given file that is not there, saying how to get one."""
    if origin == "checkout":
        return (f"no file at {path}: this flexlink_piezo bundles no FMUs (it runs from a "
                f"checkout's sources); install its wheel (scripts/wheel.sh) or run "
                f"`cargo fmu build` in the checkout")
    return f"no file at {path}"


def version() -> str:
    """The package's version: its bundled VERSION, else (running from a checkout's sources)
    the workspace version of the checkout's root Cargo.toml, else "unknown"."""
    stamp = resources.files(_PACKAGE).joinpath("VERSION")
    if stamp.is_file():
        return stamp.read_text(encoding="utf-8").strip()
    cargo = Path(__file__).resolve().parents[2] / "Cargo.toml"
    try:
        with cargo.open("rb") as f:
            return tomllib.load(f)["package"]["version"]
    except (OSError, KeyError, tomllib.TOMLDecodeError):
        return "unknown"
