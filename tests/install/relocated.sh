#!/usr/bin/env bash
# The installed tree on its own: copied to another folder, run from an empty
# directory with no GOPLA_* variable set, then (where mount namespaces are
# allowed) with the checkout and the build tree hidden behind empty folders.
#   relocated.sh PREFIX SOURCE_DIR BUILD_DIR PYTHON
# Checks: no file of the install names the checkout or the build tree;
# `gopla demo` renders and places; `gopla place --pipeline gopla-offline`
# finds the pipeline by name; `import gopla` from the install places from
# arrays. Exit 0 when all hold.
set -euo pipefail
prefix=$1 source_dir=$2 build_dir=$3 python=$4
for v in $(env | grep -o '^GOPLA_[A-Z_]*' || true); do unset "$v"; done

moved=$(mktemp -d "${TMPDIR:-/tmp}/gopla-relocated.XXXXXX")
trap 'rm -rf "$moved"' EXIT
cp -a "$prefix" "$moved/gopla"
root=$moved/gopla

# 1. Nothing compiled or written in names where gopla was built.
for dir in "$source_dir" "$build_dir"; do
  if found=$(grep -rlF --binary-files=text "$dir" "$root"); then
    echo "relocated: these installed files name $dir:"; echo "$found"; exit 1
  fi
done

# 2. The command, its pipelines by name, the Python package: from an empty folder.
cat > "$moved/check.sh" <<'CHECK'
set -euo pipefail
root=$1 python=$2 work=$3
cd "$work"
"$root/bin/gopla" -q demo --out "$work/demo" > /dev/null
"$root/bin/gopla" -q place --pipeline gopla-offline --scene "$work/demo/scene" --object mug \
  --instruction "put the mug in front of the keyboard" --out "$work/place.json"
grep -q '"status": "placed"' "$work/place.json"
site=$(ls -d "$root"/lib/python3/dist-packages)
PYTHONPATH=$site "$python" - "$root" "$work/demo/scene" <<'PY'
import sys
import gopla
root, scene = sys.argv[1], sys.argv[2]
assert gopla.__file__.startswith(root), gopla.__file__
assert gopla.data_directory().startswith(root), gopla.data_directory()
f = gopla.read_frame(scene)
r = gopla.Placer("gopla-offline").place(rgb=f["rgb"], depth=f["depth"], K=f["K"], labels=f["labels"],
                                        classes=f["classes"], support=f["support"], object="mug",
                                        instruction="put the mug in front of the keyboard")
assert r.placed, r.status
print("relocated python: placed at", r.pose.position)
PY
CHECK
mkdir -p "$moved/work"
bash "$moved/check.sh" "$root" "$python" "$moved/work"
echo "relocated: the moved install runs"

# 3. Again with the checkout and the build tree out of sight (root, or a user
# namespace where the kernel allows one).
# The build tree first: it may lie inside the checkout.
hide="mount -t tmpfs none '$build_dir' && mount -t tmpfs none '$source_dir'"
if unshare -m true 2>/dev/null; then as=(unshare -m); elif unshare -rm true 2>/dev/null; then as=(unshare -rm)
else echo "relocated: SKIPPED the hidden-source run (no mount namespace here)"; exit 0; fi
mkdir -p "$moved/work2"
"${as[@]}" bash -c "$hide && test ! -e '$source_dir/CMakeLists.txt' && bash '$moved/check.sh' '$root' '$python' '$moved/work2'"
echo "relocated: the moved install runs with $source_dir and $build_dir hidden"
