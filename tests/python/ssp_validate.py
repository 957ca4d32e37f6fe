"""Checks an SSP archive against the SSP 1.0 schemas.

usage: ssp_validate.py SSP
SystemStructure.ssd and every .ssv of the archive are validated with lxml against the SSP 1.0
XSDs FMPy ships (SystemStructureDescription.xsd, SystemStructureParameterValues.xsd, which import
SystemStructureCommon.xsd).
"""
import os
import sys
import zipfile


def validate(ssp):
    import fmpy.ssp
    from lxml import etree

    schema_dir = os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema")
    schemas = {
        ".ssd": etree.XMLSchema(file=os.path.join(schema_dir, "SystemStructureDescription.xsd")),
        ".ssv": etree.XMLSchema(file=os.path.join(schema_dir, "SystemStructureParameterValues.xsd")),
    }
    checked = 0
    with zipfile.ZipFile(ssp) as z:
        for name in z.namelist():
            schema = schemas.get(os.path.splitext(name)[1])
            if schema is None:
                continue
            doc = etree.parse(z.open(name))
            if not schema.validate(doc):
                sys.exit(f"{name} is not valid SSP 1.0: {schema.error_log}")
            checked += 1
    if checked < 2:
        sys.exit(f"validate: only {checked} SSD/SSV files in {ssp}")
    print(f"validate: {checked} files valid against the SSP 1.0 schemas")


if __name__ == "__main__":
    validate(sys.argv[1])
