#!/usr/bin/env bash
# Makes `import remps` work for Debian's /usr/bin/python3 with this build's
# package (BUILD/python): writes remps-build.pth, naming that directory, into
# the interpreter's site directory for local packages
# (/usr/local/lib/python3.11/dist-packages), the way an editable install does.
# Without permission to write there it says how to use PYTHONPATH instead.
# Usage: register.sh BUILD_DIR
set -euo pipefail
package_dir="$(cd "${1:?usage: register.sh BUILD_DIR}" && pwd)/python"
if [ ! -f "$package_dir/remps/__init__.py" ]; then
  echo "register: no remps package in $package_dir (build first)" >&2
  exit 1
fi
site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
if mkdir -p "$site" 2>/dev/null && echo "$package_dir" > "$site/remps-build.pth" 2>/dev/null; then
  echo "python: /usr/bin/python3 imports remps from $package_dir ($site/remps-build.pth)"
else
  echo "python: cannot write $site; use PYTHONPATH=$package_dir /usr/bin/python3"
fi
