#!/usr/bin/env bash
# Prints the Cortex-M7 size table of docs/targets.md (markdown), measured: the core
# archive and the test image for each optimisation level, and the image's text split by
# where it comes from (linker map). Semihosting prints on stderr. Builds into build/cortex-m7/size-<type>.
# usage: toolchains/cortex-m7/size-table.sh [BUILD_TYPE ...]   (default: MinSizeRel RelWithDebInfo Release)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
types=("$@")
[ ${#types[@]} -gt 0 ] || types=(MinSizeRel RelWithDebInfo Release)
declare -A flag=([MinSizeRel]="-Os" [RelWithDebInfo]="-O2 -g" [Release]="-O3" [Debug]="-O0 -g")
rows=()
splits=()
for t in "${types[@]}"; do
  dir="build/cortex-m7/size-$t"
  cmake -S toolchains/cortex-m7 -B "$dir" --toolchain "$root/toolchains/cortex-m7.cmake" \
        -DCMAKE_BUILD_TYPE="$t" >/dev/null
  cmake --build "$dir" -j "${BOOMRT_JOBS:-$(nproc)}" >/dev/null
  read -r at ad ab _ < <(arm-none-eabi-size -t "$dir"/core/libboomrt_core_*.a | awk '/\(TOTALS\)/ {print $1, $2, $3}')
  read -r it id ib _ < <(arm-none-eabi-size "$dir/boomrt-m7-image.elf" | awk 'NR == 2 {print $1, $2, $3}')
  stack="$(qemu-system-arm -M mps2-an500 -nographic -monitor none -serial null \
           -semihosting-config enable=on,target=native -kernel "$dir/boomrt-m7-image.elf" 2>&1 |
           sed -n 's/.*stack used \[bytes\]: \([0-9]*\).*/\1/p')"
  rows+=("| $t (${flag[$t]:-?}) | $at | $ad | $ab | $it | $id | $ib | ${stack:-?} |")
  split="$(python3 - "$dir/boomrt-m7-image.map" <<'PY'
import collections, re, sys
text = open(sys.argv[1]).read()
text = text[text.index("Linker script and memory map"):]
size = collections.Counter()
section = None
for line in text.splitlines():
    m = re.match(r"^ (\.[^\s]+)\s*$", line)
    if m:
        section = m.group(1)
        continue
    m = re.match(r"^ (\.[^\s]+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$", line)
    if not m:
        section = None
        continue
    sec = m.group(1) or section
    section = None
    if not sec or not sec.startswith((".text", ".rodata", ".isr_vector")):
        continue
    src = m.group(4)
    lib = re.match(r".*/(lib[^/]*?)\.a\(", src)
    name = lib.group(1) if lib else re.sub(r".*/", "", src).replace(".cpp.obj", ".cpp")
    size[name] += int(m.group(3), 16)
print(", ".join(f"{k} {v}" for k, v in size.most_common()))
PY
)"
  splits+=("- $t: $split")
done
echo "| build type | core archive text | data | bss | image text | data | bss | image stack used |"
echo "|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "Image text (code + read-only data) by origin, bytes:"
echo
printf '%s\n' "${splits[@]}"
