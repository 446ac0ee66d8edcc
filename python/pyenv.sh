#!/bin/sh
# Makes the build's venv with the PyPI packages of a requirements file,
# unless the venv already holds exactly that list (compared by content, not
# by date, so that a rebase that rewrites the file does not reinstall).
# Quiet when there is nothing to do.
#
#   pyenv.sh VENV REQUIREMENTS
set -eu
venv=$1
req=$2
stamp=$venv/.skog-requirements
if [ -x "$venv/bin/python" ] && cmp -s "$req" "$stamp"; then exit 0; fi
echo "pyenv: creating $venv with the PyPI packages of $req" >&2
rm -rf "$venv"
python3 -m venv "$venv" || { echo "pyenv: python3 -m venv failed (Debian: python3-venv)" >&2; exit 1; }
"$venv/bin/pip" install --quiet --disable-pip-version-check -r "$req" \
  || { rm -rf "$venv"; echo "pyenv: pip could not install the packages of $req" >&2; exit 1; }
cp "$req" "$stamp"
