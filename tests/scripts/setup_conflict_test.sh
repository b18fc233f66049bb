#!/usr/bin/env bash
# scripts/setup.sh never removes a package of the user's: with apt's dry run planning a removal (as
# Debian's python3-paraview against python3-vtk9) or failing on a conflict, it exits 1 before any
# real `apt-get install`, with a message naming the package and the way to keep both; with a clean
# plan it installs. apt-get, dpkg-query and sudo are stand-ins on PATH that log their calls (the
# script's decisions are under test here, not apt).
set -uo pipefail
setup="$(cd "$(dirname "$0")/../.." && pwd)/scripts/setup.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin"
cat >"$work/bin/dpkg-query" <<'FAKE'
#!/bin/sh
echo "unknown ok not-installed"
FAKE
cat >"$work/bin/apt-get" <<'FAKE'
#!/bin/sh
echo "apt-get $*" >>"$LOG"
case "$*" in
  *-s*) case "$PLAN" in
          remove) echo "Remv python3-paraview [5.11.0+dfsg-1+b1]"; echo "Inst python3-vtk9 (9.1.0)";;
          conflict) echo "python3-paraview : Conflicts: python3-vtk9"; echo "E: Unable to correct problems"; exit 100;;
          clean) echo "Inst libvtk9-dev (9.1.0)";;
        esac;;
esac
exit 0
FAKE
printf '#!/bin/sh\n"$@"\n' >"$work/bin/sudo"
chmod +x "$work/bin/"*
fail=0
check() {  # PLAN EXPECTED_EXIT WANT_REAL_INSTALL TEXT...
  local plan=$1 want=$2 real=$3; shift 3
  : >"$work/log"
  out=$(PATH="$work/bin:$PATH" LOG="$work/log" PLAN=$plan bash "$setup" 2>&1); rc=$?
  [ "$rc" = "$want" ] || { echo "FAIL $plan: exit $rc, expected $want"; echo "$out"; fail=1; }
  if grep -q -- "install -y" "$work/log"; then got=yes; else got=no; fi
  [ "$got" = "$real" ] || { echo "FAIL $plan: real install called: $got, expected $real"; cat "$work/log"; fail=1; }
  for text in "$@"; do
    printf '%s' "$out" | grep -qF -- "$text" || { echo "FAIL $plan: output lacks '$text'"; echo "$out"; fail=1; }
  done
}
check remove 1 no "would remove: python3-paraview" "apt-get install --no-install-recommends paraview"
check conflict 1 no "apt cannot install them" "Conflicts: python3-vtk9" "--no-install-recommends paraview"
check clean 0 yes "setup: installing"
[ $fail = 0 ] && echo "setup_conflict_test: 3 cases passed"
exit $fail
