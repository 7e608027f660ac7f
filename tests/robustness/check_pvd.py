"""XML check of a killed run's ParaView collection (tests/robustness/test_kill.c).

usage: check_pvd.py DIR -- parses DIR/fields.pvd and every .vtu it lists with
an XML parser; prints the number of datasets and exits 0, or exits 1 naming
the file that does not parse.
"""
import os
import sys
import xml.etree.ElementTree as ET


def main():
    folder = sys.argv[1]
    pvd = os.path.join(folder, "fields.pvd")
    try:
        root = ET.parse(pvd).getroot()
        sets = root.findall("./Collection/DataSet")
        for d in sets:
            vtu = ET.parse(os.path.join(folder, d.get("file"))).getroot()
            if vtu.tag != "VTKFile" or vtu.find("./UnstructuredGrid/Piece") is None:
                raise ValueError(d.get("file") + ": not an unstructured grid")
    except (ET.ParseError, OSError, ValueError) as e:
        print("invalid:", e)
        return 1
    print(len(sets))
    return 0


if __name__ == "__main__":
    sys.exit(main())
