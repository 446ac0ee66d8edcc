#!/bin/sh
# The shipped tyre property files are exactly what tyres/make_tyres.py
# makes from its documented reconstruction, so they cannot drift by hand.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
python3 "$top/tyres/make_tyres.py" --check
