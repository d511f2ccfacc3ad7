"""`python -m flexlink_piezo info`: the package's version, its bundled files and the defaults.

For each bundled FMU: its FMI version, GUID and model identifiers, read from its
modelDescription.xml; for each SSP archive: the same of every FMU inside it, by component.
"""

from __future__ import annotations

import io
import os
import zipfile
from pathlib import Path
from typing import IO

from lxml import etree

from .bundle import (FMU_VARIABLE, PLANT_FMU, SSP_VARIABLE, SYSTEM_SSP, bundled_files, locate,
                     version)

_SSD = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}


def fmu_identity(fmu: str | os.PathLike[str] | IO[bytes]) -> dict[str, str]:
    """{"fmiVersion", "guid", "modelName", "identifiers"} of a packed FMU (a path or an open
    binary file), from its modelDescription.xml; "identifiers" lists the model identifier of
    each interface it offers ("CoSimulation: X", "ModelExchange: Y")."""
    with zipfile.ZipFile(fmu) as z:
        root = etree.fromstring(z.read("modelDescription.xml"))
    interfaces = [f"{kind}: {node.get('modelIdentifier')}"
                  for kind in ("CoSimulation", "ModelExchange")
                  for node in root.iterfind(kind)]
    return {
        "fmiVersion": root.get("fmiVersion", "?"),
        "guid": root.get("guid", "?"),
        "modelName": root.get("modelName", "?"),
        "identifiers": ", ".join(interfaces) or "no interface",
    }


def system_components(ssp: str | os.PathLike[str]) -> list[tuple[str, str, dict[str, str]]]:
    """(component name, FMU path in the archive, `fmu_identity` of it) of each component of an
    SSP archive's SystemStructure.ssd."""
    out = []
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        for comp in root.iterfind(".//ssd:Component", _SSD):
            source = comp.get("source")
            out.append((comp.get("name"), source, fmu_identity(io.BytesIO(z.read(source)))))
    return out


def _identity_line(ident: dict[str, str]) -> str:
    return f"FMI {ident['fmiVersion']}, GUID {ident['guid']} ({ident['identifiers']})"


def report() -> str:
    """The text `python -m flexlink_piezo info` prints."""
    package = Path(__file__).resolve().parent
    lines = [f"flexlink_piezo {version()} at {package}"]
    files = bundled_files()
    if files:
        lines.append(f"bundled files in {next(iter(files.values())).parent}:")
    else:
        lines.append("bundled files: none (the package runs from a checkout's sources; its "
                     "defaults are the checkout's target/fmu)")
    for name, path in files.items():
        size = f"{path.stat().st_size / 1024:.0f} KiB"
        if name.endswith(".fmu"):
            lines.append(f"  {name}: {_identity_line(fmu_identity(path))}, {size}")
        else:
            lines.append(f"  {name}: an SSP system, {size}, components:")
            for comp, source, ident in system_components(path):
                lines.append(f"    {comp} = {source}: {_identity_line(ident)}")
    lines.append("defaults (environment variable, else bundled, else ./target/fmu):")
    for name, variable in ((PLANT_FMU, FMU_VARIABLE), (SYSTEM_SSP, SSP_VARIABLE)):
        path, origin = locate(name, variable)
        state = "" if path.is_file() else ", missing"
        lines.append(f"  {name}: {path} ({origin}{state})")
    return "\n".join(lines)
