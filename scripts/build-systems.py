"""Package each lab system systems/<name>.ssd into systems/<name>.ssp: the SSD as
SystemStructure.ssd plus every FMU its components name (`source="resources/X.fmu"`), taken
from target/fmus/ (build those first: scripts/build-fmus.sh).

usage: python3 scripts/build-systems.py [FMU_DIR]
"""

import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def main() -> None:
    root = pathlib.Path(__file__).resolve().parent.parent
    fmu_dir = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "target" / "fmus"
    for ssd in sorted((root / "systems").glob("*.ssd")):
        sources = sorted({c.get("source") for c in ET.parse(ssd).iter(f"{SSD}Component")})
        out = ssd.with_suffix(".ssp")
        tmp = out.with_suffix(".ssp.tmp")
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.write(ssd, "SystemStructure.ssd")
            for src in sources:
                if not src.startswith("resources/"):
                    sys.exit(f"error: {ssd.name}: source {src!r} is not under resources/")
                fmu = fmu_dir / src[len("resources/"):]
                if not fmu.is_file():
                    sys.exit(f"error: {ssd.name} needs {fmu}; run scripts/build-fmus.sh first")
                # stored: an FMU is already deflated, and a second deflate only costs
                # every `cosim run` an inflate
                z.write(fmu, src, compress_type=zipfile.ZIP_STORED)
        tmp.replace(out)
        print(out.relative_to(root))


if __name__ == "__main__":
    main()
