#!/usr/bin/env bash
# Makes `import remps` work for Debian's /usr/bin/python3 with this build's
# package (BUILD/python): writes remps-build.pth into the interpreter's site
# directory for local packages (/usr/local/lib/python3.11/dist-packages), the
# way an editable install does. The line adds the build's directory only while
# no remps package is installed (the .deb's, in /usr/lib/python3/dist-packages),
# so a build never shadows an installed remps. Without permission to write
# there it says how to use PYTHONPATH instead.
# Usage: register.sh BUILD_DIR
set -euo pipefail
package_dir="$(cd "${1:?usage: register.sh BUILD_DIR}" && pwd)/python"
if [ ! -f "$package_dir/remps/__init__.py" ]; then
  echo "register: no remps package in $package_dir (build first)" >&2
  exit 1
fi
site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
installed=/usr/lib/python3/dist-packages/remps/__init__.py
line="import os, sys; os.path.isfile('$installed') or sys.path.append('$package_dir')"
if mkdir -p "$site" 2>/dev/null && echo "$line" > "$site/remps-build.pth" 2>/dev/null; then
  echo "python: /usr/bin/python3 imports remps from $package_dir ($site/remps-build.pth)," \
    "unless a remps package is installed"
else
  echo "python: cannot write $site; use PYTHONPATH=$package_dir /usr/bin/python3"
fi
