#!/usr/bin/env python3
"""fault_trees.xml validated against the Open-PSA MEF schema (SCRAM's share/input.rng).

Usage: fault_trees_schema.py OUT_DIR [SCHEMA]

The schema is not part of the repository. Without SCHEMA (CMake passes none when
ISBS_MEF_SCHEMA is not set and the schema is not found beside the checkout), or
without xmllint, the check cannot run: it prints why and exits 77, which CTest
reports as skipped. A SCHEMA that was given but does not exist is a failure (1).
The structure of the file is checked without a schema by fault_trees_match_summary.py.
"""
import os
import shutil
import subprocess
import sys

SKIP = 77

if len(sys.argv) not in (2, 3):
    sys.exit(__doc__)
out = sys.argv[1]
schema = sys.argv[2] if len(sys.argv) == 3 else ""
if not schema:
    print("skipped: no Open-PSA MEF schema; configure with -DISBS_MEF_SCHEMA=PATH (SCRAM's share/input.rng) "
          "or put it at ../shared/reference/open-psa-mef-input.rng beside the checkout")
    sys.exit(SKIP)
if shutil.which("xmllint") is None:
    print("skipped: xmllint not found (Debian package libxml2-utils)")
    sys.exit(SKIP)
if not os.path.isfile(schema):
    print(f"FAIL: ISBS_MEF_SCHEMA {schema} is not a file")
    sys.exit(1)
result = subprocess.run(["xmllint", "--noout", "--relaxng", schema, f"{out}/fault_trees.xml"])
sys.exit(0 if result.returncode == 0 else 1)
