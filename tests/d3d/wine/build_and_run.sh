#!/usr/bin/env bash
# Regenerate the DirectX 6 reference data in ref/ from a real DX6 implementation (Wine).
#
# Installs nothing. Needs (Debian): wine wine64 gcc-mingw-w64-x86-64 xvfb libgl1-mesa-dri,
# and python3 with numpy. Builds scenes.c with mingw, runs it under Wine inside its own
# Xvfb, converts the raw .bin files into ref/<scene>_{stencil,depth,color}.npy (shape
# (48, 64), dtypes uint8 / uint32 / uint32) and copies hresults.txt and info.txt here.
#
# Lock layout seen under Wine 8.0 (Debian 8.0~repack-4, wined3d on Mesa llvmpipe): a
# D24S8 Z surface locks as GL-ordered 32-bit words, depth in the high 24 bits and the
# stencil in the low 8 (clear z 0.25, stencil 0x5A -> 0x4000005A), although the format's
# masks say Z 0x00FFFFFF, stencil 0xFF000000. scenes.c detects the layout with that
# probe at run time (info.txt says which it saw) and decodes accordingly.
#
# Environment: WINEPREFIX (default /tmp/d3d6-ref-wineprefix), DISPLAY_NUM (default 97),
# PYTHON (default python3), KEEP_TMP=1 to keep the scratch folder.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
prefix="${WINEPREFIX:-/tmp/d3d6-ref-wineprefix}"
dnum="${DISPLAY_NUM:-97}"
py="${PYTHON:-python3}"

for tool in x86_64-w64-mingw32-gcc wine Xvfb "$py"; do
    command -v "$tool" >/dev/null || { echo "missing: $tool (see the header of $0)" >&2; exit 1; }
done

tmp="$(mktemp -d /tmp/d3d6-ref.XXXXXX)"
xvfb_pid=""
cleanup() {
    [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
    [ "${KEEP_TMP:-0}" = 1 ] || rm -rf "$tmp"
}
trap cleanup EXIT

libs="-lddraw -luser32 -lgdi32"
if echo 'int main(void){return 0;}' | x86_64-w64-mingw32-gcc -x c - -o "$tmp/t.exe" -ldxguid 2>/dev/null; then
    libs="-lddraw -ldxguid -luser32 -lgdi32"
fi
x86_64-w64-mingw32-gcc -O1 -Wall "$here/scenes.c" -o "$tmp/scenes.exe" $libs
mkdir -p "$tmp/out"

Xvfb ":$dnum" -screen 0 640x480x24 -nolisten tcp >"$tmp/xvfb.log" 2>&1 &
xvfb_pid=$!
sleep 2

wine --version | tee "$tmp/wine-version.txt"
outwin="Z:$(echo "$tmp/out" | sed 's#/#\\#g')"
WINEPREFIX="$prefix" WINEDEBUG=-all DISPLAY=":$dnum" timeout 600 \
    wine "$tmp/scenes.exe" "$outwin" >"$tmp/run.log" 2>&1 || {
    echo "scenes.exe failed; its output:" >&2; cat "$tmp/run.log" >&2; exit 1; }
grep -q '^done' "$tmp/run.log" || { echo "scenes.exe did not finish:" >&2; cat "$tmp/run.log" >&2; exit 1; }

mkdir -p "$here/ref"
"$py" - "$tmp/out" "$here/ref" <<'EOF'
import sys, pathlib, numpy as np
src, dst = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
kinds = {"stencil": np.uint8, "depth": np.uint32, "color": np.uint32}
n = 0
for f in sorted(src.glob("*.bin")):
    scene, kind = f.stem.rsplit("_", 1)
    a = np.fromfile(f, dtype=np.dtype(kinds[kind]).newbyteorder("<")).reshape(48, 64)
    np.save(dst / f"{scene}_{kind}.npy", a.astype(kinds[kind]))
    n += 1
print(f"wrote {n} arrays to {dst}")
EOF
cp "$tmp/out/hresults.txt" "$tmp/out/info.txt" "$here/"
echo "hresults.txt and info.txt copied to $here"
