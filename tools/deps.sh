#!/usr/bin/env bash
# Installs the Debian packages sphrock needs, and nothing when they are all present.
#   bash tools/deps.sh [GROUP ...]      groups: base (the default), workflow, compare, pysph
#   base      the build, the tests and the reports (make build, make test, make verify)
#   workflow  Snakemake 7 for workflow/Snakefile (make sweep; its ctest test `workflow`)
#   compare   DOLFINx 0.5, Gmsh and LAMMPS (PERI) for make compare (reports/compare.py,
#             fem_elastic.py, peri_fracture.py; its ctest test `reports_compare_selftest`)
#   pysph     PySPH 1.0b1 for reports/bench_pysph.py only (`--pysph` is the same group)
# Idempotent: `dpkg-query` decides what is missing; `apt-get update` runs at most once, and only then.
# Without root: a missing base package prints the exact apt-get line and exits 1; a missing
# package of another group is reported as skipped (exit 0), and what needs it skips itself.
set -euo pipefail
declare -A GROUP=(
  [base]="cmake g++ make ninja-build pkg-config
          libeigen3-dev libboost-dev libgsl-dev libcgal-dev libgmp-dev libmpfr-dev
          libgtest-dev libgmock-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev libnanoflann-dev zlib1g-dev
          python3 python3-meshio python3-matplotlib python3-numpy"
  [workflow]="snakemake"
  [compare]="python3-dolfinx python3-gmsh python3-mpi4py python3-petsc4py lammps"
  [pysph]="python3-pysph"
)
groups=("$@")
[ ${#groups[@]} -eq 0 ] && groups=(base)
PKGS=()
for g in "${groups[@]}"; do
  [ "$g" = "--pysph" ] && g=pysph
  if [ -z "${GROUP[$g]+x}" ]; then
    echo "sphrock: tools/deps.sh: unknown group '$g' (groups: ${!GROUP[*]})" >&2
    exit 2
  fi
  read -rd "" -a pk <<<"${GROUP[$g]}" || true  # every line of the group
  PKGS+=("${pk[@]}")
done
# One dpkg-query for all packages (fast when everything is present).
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${PKGS[@]}" 2>/dev/null |
  awk '$NF == "installed" && $(NF-1) == "ok" {print $1}' | sed 's/:.*//' || true)
missing=()
for p in "${PKGS[@]}"; do
  grep -qx "$p" <<<"$installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  read -rd "" -a base <<<"${GROUP[base]}" || true
  base_missing=()
  for p in "${missing[@]}"; do
    for b in "${base[@]}"; do [ "$p" = "$b" ] && base_missing+=("$p"); done
  done
  if [ ${#base_missing[@]} -gt 0 ]; then
    echo "sphrock: missing Debian packages. As root run:" >&2
    echo "  apt-get update && $line" >&2
    exit 1
  fi
  echo "sphrock: skipped (not root): ${missing[*]}; as root run: apt-get update && $line" >&2
  exit 0
fi
echo "sphrock: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
$line
